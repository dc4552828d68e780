// Kinematics of the tree (eq. 1-3, 6-7), everything in Σ_I. Every position is formed relative to
// the vehicle's frame origin r_0 first (p_rel, r_rel, b_rel) and every lever arm taken from those,
// so that the velocities and all the dynamics downstream do not depend on where the vehicle is;
// the absolute positions are accumulated alongside, from the parent's.
#include "uvms/kinematics/kinematics.hpp"

#include <Eigen/Geometry>
#include <algorithm>
#include <cassert>

#include "../math/lazy_cross.hpp"
#include "../model/argument_checks.hpp"
#include "poses_and_velocities.hpp"
#include "uvms/math/rotation.hpp"
#include "uvms/math/sincos.hpp"

namespace uvms {
namespace {

// the vehicle: frame origin at r_0, attitude from the unit quaternion
[[gnu::always_inline]] inline void base_pose(const Body& body, const State& state, BodyData& bd) {
  bd.R = state.q0.toRotationMatrix();
  bd.p_rel.setZero();
  bd.r_rel.noalias() = bd.R * body.com;
  bd.b_rel.noalias() = bd.R * body.cob;
  bd.p = state.r0;
  bd.r = state.r0 + bd.r_rel;
  bd.b = state.r0 + bd.b_rel;
}

// link j: joint frame fixed in the parent, link frame turned by φ about the axis; c, s are
// cos φ and sin φ, `kind` and `sign` the joint's axis_kind and axis_sign
[[gnu::always_inline]] inline void link_pose(const Joint& joint, const Body& body, int kind,
                                             double sign, double c, double s,
                                             const BodyData& parent, BodyData& bd) {
  const Mat3 R_joint = parent.R * joint.origin_R;
  // the absolute positions from the parent's, the relative ones likewise (each from data written
  // long before: a vector just stored in parts and read back whole stalls the store forwarding)
  const Vec3 dp = parent.R * joint.origin_xyz;
  bd.p_rel.noalias() = parent.p_rel + dp;
  bd.p.noalias() = parent.p + dp;
  if (kind == 3) {
    // Rodrigues: Rot(a, φ) = c E₃ + s ã + (1 − c) a aᵀ
    const Vec3& a = joint.axis;
    Mat3 turn = (1.0 - c) * a * a.transpose() + s * skew(a);
    turn.diagonal().array() += c;
    bd.k.noalias() = R_joint * a;
    bd.R.noalias() = R_joint * turn;
  } else {
    // about joint-frame axis `kind`: only the other two columns turn
    const double sk = sign * s;
    const int a = (kind + 1) % 3, b = (kind + 2) % 3;
    bd.k = sign * R_joint.col(kind);
    bd.R.col(kind) = R_joint.col(kind);
    bd.R.col(a) = c * R_joint.col(a) + sk * R_joint.col(b);
    bd.R.col(b) = c * R_joint.col(b) - sk * R_joint.col(a);
  }
  const Vec3 dr = bd.R * body.com, db = bd.R * body.cob;
  bd.r_rel.noalias() = parent.p_rel + dp + dr;
  bd.b_rel.noalias() = parent.p_rel + dp + db;
  bd.r.noalias() = parent.p + dp + dr;
  bd.b.noalias() = parent.p + dp + db;
  bd.S.head<3>() = detail::lazy_cross(Vec3(parent.p_rel + dp), bd.k);
  bd.S.tail<3>() = bd.k;
}

// the vehicle's velocities from ν_0 = [ṙ_0; ω_0]
[[gnu::always_inline]] inline void base_velocity(const Eigen::VectorXd& zeta, BodyData& bd) {
  bd.omega = zeta.segment<3>(3);
  bd.v_p = zeta.head<3>();
  bd.v = bd.v_p + detail::lazy_cross(bd.omega, bd.r_rel - bd.p_rel);
}

// eq. 6-7 for one link: the joint point moves with the parent, the CoM with the link
[[gnu::always_inline]] inline void link_velocity(double qd, const BodyData& parent, BodyData& bd) {
  bd.qd = qd;
  bd.omega = parent.omega + bd.k * qd;
  bd.v_p = parent.v + detail::lazy_cross(parent.omega, bd.p_rel - parent.r_rel);
  bd.v = bd.v_p + detail::lazy_cross(bd.omega, bd.r_rel - bd.p_rel);
}

// the joint angles' sines and cosines, eight at a time (one AVX-512 vector, two AVX ones)
void joint_sines_cosines(const Model& model, Data& data, const State& state) {
  using Angles = Eigen::Array<double, 8, 1>;
  const int nj = model.njoints();
  for (int j0 = 0; j0 < nj; j0 += 8) {
    Angles phi = Angles::Zero(), s, c;
    for (int k = 0; k < std::min(8, nj - j0); ++k) phi[k] = state.phi[j0 + k];
    sin_cos<8>(phi, s, c);
    data.sin_phi.segment<8>(j0) = s.matrix();
    data.cos_phi.segment<8>(j0) = c.matrix();
  }
}

// end-tips: the far end of each arm's last link
void tips(const Model& model, Data& data) {
  for (int a = 0; a < model.narms(); ++a) {
    const Arm& arm = model.arms[a];
    const int last = model.joints[arm.first_joint + arm.njoints - 1].body;
    const BodyData& bd = data.bodies[last];
    data.tip_position[a].noalias() = bd.p + bd.R * model.bodies[last].tip;
    data.tip_R[a] = bd.R;
  }
}

}  // namespace

void forward_kinematics(const Model& model, Data& data, const State& state) {
  detail::check_data("forward_kinematics", model, data);
  detail::check_size("forward_kinematics", "state.phi", state.phi.size(), "njoints",
                     model.njoints());
  base_pose(model.bodies[0], state, data.bodies[0]);
  joint_sines_cosines(model, data, state);
  // links, parents first
  for (int j = 0; j < model.njoints(); ++j) {
    const Joint& joint = model.joints[j];
    const Body& body = model.bodies[joint.body];
    link_pose(joint, body, data.axis_kind[j], data.axis_sign[j], data.cos_phi[j], data.sin_phi[j],
              data.bodies[body.parent], data.bodies[joint.body]);
  }
  tips(model, data);
}

void forward_velocities(const Model& model, Data& data, const State& state) {
  detail::check_data("forward_velocities", model, data);
  detail::check_size("forward_velocities", "state.zeta", state.zeta.size(), "nv", model.nv());
  base_velocity(state.zeta, data.bodies[0]);
  for (int j = 0; j < model.njoints(); ++j) {
    const int i = model.joints[j].body;
    link_velocity(state.zeta[6 + j], data.bodies[model.bodies[i].parent], data.bodies[i]);
  }
}

void detail::poses_and_velocities(const Model& model, Data& data, const State& state) {
  assert(data.bodies.size() == model.bodies.size());
  assert(state.phi.size() == model.njoints() && state.zeta.size() == model.nv());
  base_pose(model.bodies[0], state, data.bodies[0]);
  base_velocity(state.zeta, data.bodies[0]);
  joint_sines_cosines(model, data, state);
  for (int j = 0; j < model.njoints(); ++j) {
    const Joint& joint = model.joints[j];
    const Body& body = model.bodies[joint.body];
    const BodyData& parent = data.bodies[body.parent];
    BodyData& bd = data.bodies[joint.body];
    link_pose(joint, body, data.axis_kind[j], data.axis_sign[j], data.cos_phi[j], data.sin_phi[j],
              parent, bd);
    link_velocity(state.zeta[6 + j], parent, bd);
  }
  tips(model, data);
}

void arm_jacobians(const Model& model, const Data& data, int arm, Eigen::Ref<Mat6> A,
                   Eigen::Ref<Eigen::MatrixXd> B) {
  detail::check_data("arm_jacobians", model, data);
  detail::check_index("arm_jacobians", "arm", arm, "narms", model.narms());
  const Arm& a = model.arms[arm];
  detail::check_size("arm_jacobians", "B", B.rows(), "rows", 6, "a twist", "rows");
  detail::check_size("arm_jacobians", "B", B.cols(), "njoints", a.njoints, "the arm", "columns");
  const Vec3& p_e = data.tip_position[arm];
  A.setIdentity();
  A.topRightCorner<3, 3>() = -skew(p_e - data.bodies[0].p);
  for (int i = 0; i < a.njoints; ++i) {
    const BodyData& bd = data.bodies[model.joints[a.first_joint + i].body];
    B.col(i).head<3>() = bd.k.cross(p_e - bd.p);
    B.col(i).tail<3>() = bd.k;
  }
}

}  // namespace uvms
