// Kinematics of the tree (eq. 1-3, 6-7), everything in Σ_I.
#include "uvms/kinematics/kinematics.hpp"

#include <Eigen/Geometry>
#include <cassert>

#include "uvms/math/rotation.hpp"

namespace uvms {

void forward_kinematics(const Model& model, Data& data, const State& state) {
  assert(data.bodies.size() == model.bodies.size());
  assert(state.phi.size() == model.njoints());

  // vehicle: frame origin at its centre of mass
  BodyData& base = data.bodies[0];
  base.R = state.q0.toRotationMatrix();
  base.p = state.r0;
  base.r = state.r0 + base.R * model.bodies[0].com;
  base.b = state.r0 + base.R * model.bodies[0].cob;

  // links, parents first: joint frame fixed in the parent, link frame turned by φ about the axis
  for (int j = 0; j < model.njoints(); ++j) {
    const Joint& joint = model.joints[j];
    const Body& body = model.bodies[joint.body];
    const BodyData& parent = data.bodies[body.parent];
    BodyData& bd = data.bodies[joint.body];
    const Mat3 R_joint = parent.R * joint.origin_R;
    bd.p.noalias() = parent.p + parent.R * joint.origin_xyz;
    bd.k.noalias() = R_joint * joint.axis;
    const int kind = data.axis_kind[j];
    if (kind == 3) {
      bd.R.noalias() = R_joint * Eigen::AngleAxisd(state.phi[j], joint.axis).toRotationMatrix();
    } else {
      // about joint-frame axis `kind`: only the other two columns turn
      const double c = std::cos(state.phi[j]), s = data.axis_sign[j] * std::sin(state.phi[j]);
      const int a = (kind + 1) % 3, b = (kind + 2) % 3;
      bd.R.col(kind) = R_joint.col(kind);
      bd.R.col(a) = c * R_joint.col(a) + s * R_joint.col(b);
      bd.R.col(b) = c * R_joint.col(b) - s * R_joint.col(a);
    }
    bd.r.noalias() = bd.p + bd.R * body.com;
    bd.b.noalias() = bd.p + bd.R * body.cob;
    bd.S.head<3>() = bd.p.cross(bd.k);
    bd.S.tail<3>() = bd.k;
  }

  // end-tips: the far end of each arm's last link
  for (int a = 0; a < model.narms(); ++a) {
    const Arm& arm = model.arms[a];
    const int last = model.joints[arm.first_joint + arm.njoints - 1].body;
    const BodyData& bd = data.bodies[last];
    data.tip_position[a].noalias() = bd.p + bd.R * model.bodies[last].tip;
    data.tip_R[a] = bd.R;
  }
}

void forward_velocities(const Model& model, Data& data, const State& state) {
  assert(state.zeta.size() == model.nv());
  BodyData& base = data.bodies[0];
  base.omega = state.zeta.segment<3>(3);
  base.v_p = state.zeta.head<3>();
  base.v = base.v_p + base.omega.cross(base.r - base.p);

  // eq. 6-7 recursively: the joint point moves with the parent, the CoM with the link
  for (int j = 0; j < model.njoints(); ++j) {
    const Joint& joint = model.joints[j];
    const BodyData& parent = data.bodies[model.bodies[joint.body].parent];
    BodyData& bd = data.bodies[joint.body];
    bd.qd = state.zeta[6 + j];
    bd.omega = parent.omega + bd.k * bd.qd;
    bd.v_p = parent.v + parent.omega.cross(bd.p - parent.r);
    bd.v = bd.v_p + bd.omega.cross(bd.r - bd.p);
  }
}

void arm_jacobians(const Model& model, const Data& data, int arm, Eigen::Ref<Mat6> A,
                   Eigen::Ref<Eigen::MatrixXd> B) {
  const Arm& a = model.arms[arm];
  assert(B.rows() == 6 && B.cols() == a.njoints);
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
