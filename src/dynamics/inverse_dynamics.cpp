// Inverse dynamics (eq. 13) by recursive Newton-Euler with the per-body Kirchhoff equations.
#include "uvms/dynamics/inverse_dynamics.hpp"

#include "../math/lazy_cross.hpp"
#include "../model/argument_checks.hpp"
#include "unchecked.hpp"

namespace uvms {
namespace {

// The per-body steps, written and read in 3-vector halves throughout (a 6-vector stored in halves
// and reloaded whole stalls the store-to-load forwarding); always inlined, as GCC would leave
// them out of line and pass the 3-vectors back through memory.

// the vehicle's accelerations from ζ̇'s first six entries [r̈_0; ω̇_0] (zero if kAtRest)
template <bool kAtRest, class Derived>
[[gnu::always_inline]] inline void base_acceleration(const Eigen::MatrixBase<Derived>& zeta_dot,
                                                     BodyData& bd) {
  const Vec3 c = bd.r - bd.p;
  if constexpr (kAtRest) {
    bd.omega_dot.setZero();
    bd.a = bd.omega.cross(bd.omega.cross(c));
  } else {
    bd.omega_dot = zeta_dot.template segment<3>(3);
    bd.a = zeta_dot.template head<3>() + bd.omega_dot.cross(c) + bd.omega.cross(bd.omega.cross(c));
  }
}

// a link's accelerations from its parent's and its joint acceleration φ̈ (zero if kAtRest)
template <bool kAtRest>
[[gnu::always_inline]] inline void link_acceleration(double qdd, const BodyData& parent,
                                                     BodyData& bd) {
  bd.omega_dot = parent.omega_dot + bd.qd * detail::lazy_cross(parent.omega, bd.k);
  if constexpr (!kAtRest) bd.omega_dot += qdd * bd.k;
  const Vec3 pp = bd.p - parent.r;  // joint point from the parent's CoM
  const Vec3 a_p =
      parent.a + parent.omega_dot.cross(pp) + parent.omega.cross(parent.omega.cross(pp));
  const Vec3 c = bd.r - bd.p;
  bd.a = a_p + bd.omega_dot.cross(c) + bd.omega.cross(bd.omega.cross(c));
}

// bd.f: the wrench, about the inertial origin, that makes the body move as it does, minus the
// external forces if asked:
// F = M_T r̈ + ω × (M_T ṙ) − M_T (ω × ṙ), N = I_T ω̇ + ω × (I_T ω) + ṙ × (M_T ṙ) (Munk moment)
[[gnu::always_inline]] inline void body_wrench(BodyData& bd, bool include_external) {
  const Vec3 h = bd.M_T * bd.v;
  Vec3 F = bd.M_T * (bd.a - bd.omega.cross(bd.v)) + bd.omega.cross(h);
  Vec3 N = bd.I_T * bd.omega_dot + bd.omega.cross(bd.I_T * bd.omega) + bd.v.cross(h);
  N += bd.r.cross(F);
  if (include_external) {
    F -= bd.f_ext.head<3>();
    N -= bd.f_ext.tail<3>();
  }
  bd.f.head<3>() = F;
  bd.f.tail<3>() = N;
}

// adds the subtree's wrench to its parent's and returns its joint's row of u, Sᵀ f
[[gnu::always_inline]] inline double pass_to_parent(const BodyData& bd, BodyData& parent) {
  parent.f.head<3>() += bd.f.head<3>();
  parent.f.tail<3>() += bd.f.tail<3>();
  return bd.S.head<3>().dot(bd.f.head<3>()) + bd.S.tail<3>().dot(bd.f.tail<3>());
}

// the vehicle's rows of u: force, and moment about r_0
[[gnu::always_inline]] inline void base_rows(const BodyData& base, Eigen::VectorXd& tau) {
  const Vec3 f = base.f.head<3>();
  tau.head<3>() = f;
  tau.segment<3>(3) = base.f.tail<3>() - base.p.cross(f);
}

// the pass: forward, accelerations of the vehicle, then of each link from its parent, and the
// wrench that makes each body move so; backward, each subtree's wrench to its parent, projected
// on the joint axes into out
template <bool kAtRest>
void recursive_pass(const Model& model, Data& data,
                    const Eigen::Ref<const Eigen::VectorXd>& zeta_dot, bool include_external,
                    Eigen::VectorXd& out) {
  base_acceleration<kAtRest>(zeta_dot, data.bodies[0]);
  body_wrench(data.bodies[0], include_external);
  for (int j = 0; j < model.njoints(); ++j) {
    const int i = model.joints[j].body;
    link_acceleration<kAtRest>(kAtRest ? 0.0 : zeta_dot[6 + j], data.bodies[model.bodies[i].parent],
                               data.bodies[i]);
    body_wrench(data.bodies[i], include_external);
  }
  for (int j = model.njoints() - 1; j >= 0; --j) {
    const int i = model.joints[j].body;
    out[6 + j] = pass_to_parent(data.bodies[i], data.bodies[model.bodies[i].parent]);
  }
  base_rows(data.bodies[0], out);
}

}  // namespace

void rnea_pass(const Model& model, Data& data, const Eigen::Ref<const Eigen::VectorXd>& zeta_dot,
               bool include_external) {
  detail::check_data("rnea_pass", model, data);
  detail::check_size("rnea_pass", "zeta_dot", zeta_dot.size(), "nv", model.nv());
  recursive_pass<false>(model, data, zeta_dot, include_external, data.tau);
}

void bias_pass(const Model& model, Data& data) {
  detail::check_data("bias_pass", model, data);
  detail::bias_pass(model, data);
}

void detail::bias_pass(const Model& model, Data& data) {
  recursive_pass<true>(model, data, data.bias, true, data.bias);
}

const Eigen::VectorXd& inverse_dynamics(const Model& model, Data& data, const State& state,
                                        const Eigen::Ref<const Eigen::VectorXd>& zeta_dot) {
  detail::check_data_and_state("inverse_dynamics", model, data, state);
  detail::check_size("inverse_dynamics", "zeta_dot", zeta_dot.size(), "nv", model.nv());
  detail::body_stages(model, data, state);
  recursive_pass<false>(model, data, zeta_dot, true, data.tau);
  return data.tau;
}

}  // namespace uvms
