// Inverse dynamics (eq. 13) by recursive Newton-Euler with the per-body Kirchhoff equations.
#include "uvms/dynamics/inverse_dynamics.hpp"

#include <cassert>

#include "uvms/hydrodynamics/external_forces.hpp"
#include "uvms/kinematics/kinematics.hpp"
#include "uvms/momentum/momentum.hpp"

namespace uvms {
namespace {

// the wrench, about the inertial origin, that makes body bd move as it does (design §3):
// F = M_T r̈ + ω × (M_T ṙ) − M_T (ω × ṙ), N = I_T ω̇ + ω × (I_T ω) + ṙ × (M_T ṙ) (Munk moment)
Vec6 body_wrench(const BodyData& bd) {
  const Vec3 h = bd.M_T * bd.v;
  const Vec3 F = bd.M_T * bd.a + bd.omega.cross(h) - bd.M_T * bd.omega.cross(bd.v);
  const Vec3 N = bd.I_T * bd.omega_dot + bd.omega.cross(bd.I_T * bd.omega) + bd.v.cross(h);
  Vec6 w;
  w << F, N + bd.r.cross(F);
  return w;
}

}  // namespace

void rnea_pass(const Model& model, Data& data, const Eigen::Ref<const Eigen::VectorXd>& zeta_dot,
               bool include_external) {
  assert(zeta_dot.size() == model.nv());
  // forward pass: accelerations of the vehicle, then of each link from its parent
  BodyData& base = data.bodies[0];
  {
    const Vec3 c = base.r - base.p;
    base.omega_dot = zeta_dot.segment<3>(3);
    base.a = zeta_dot.head<3>() + base.omega_dot.cross(c) + base.omega.cross(base.omega.cross(c));
  }
  for (int j = 0; j < model.njoints(); ++j) {
    const int i = model.joints[j].body;
    const BodyData& parent = data.bodies[model.bodies[i].parent];
    BodyData& bd = data.bodies[i];
    bd.omega_dot = parent.omega_dot + parent.omega.cross(bd.k) * bd.qd + bd.k * zeta_dot[6 + j];
    const Vec3 pp = bd.p - parent.r;  // joint point from the parent's CoM
    const Vec3 a_p =
        parent.a + parent.omega_dot.cross(pp) + parent.omega.cross(parent.omega.cross(pp));
    const Vec3 c = bd.r - bd.p;
    bd.a = a_p + bd.omega_dot.cross(c) + bd.omega.cross(bd.omega.cross(c));
  }
  for (int i = 0; i < model.nbodies(); ++i) {
    BodyData& bd = data.bodies[i];
    bd.f = body_wrench(bd);
    if (include_external) bd.f -= bd.f_ext;
  }
  // backward pass: each subtree's wrench goes to its parent; project on the joint axes
  for (int j = model.njoints() - 1; j >= 0; --j) {
    const int i = model.joints[j].body;
    BodyData& bd = data.bodies[i];
    data.tau[6 + j] = bd.S.dot(bd.f);
    data.bodies[model.bodies[i].parent].f += bd.f;
  }
  // vehicle rows: force, and moment about r_0
  data.tau.head<3>() = base.f.head<3>();
  data.tau.segment<3>(3) = base.f.tail<3>() - base.p.cross(base.f.head<3>());
}

const Eigen::VectorXd& inverse_dynamics(const Model& model, Data& data, const State& state,
                                        const Eigen::Ref<const Eigen::VectorXd>& zeta_dot) {
  forward_kinematics(model, data, state);
  forward_velocities(model, data, state);
  body_inertias(model, data);
  external_forces(model, data);
  rnea_pass(model, data, zeta_dot);
  return data.tau;
}

}  // namespace uvms
