// Workspace allocation: everything the algorithms write is sized here, once.
#include "uvms/model/data.hpp"

#include <cmath>

namespace uvms {

Data::Data(const Model& model)
    : bodies(model.bodies.size()),
      tip_position(model.arms.size(), Vec3::Zero()),
      tip_R(model.arms.size(), Mat3::Identity()),
      M(Eigen::MatrixXd::Zero(model.nv(), model.nv())),
      bias(Eigen::VectorXd::Zero(model.nv())),
      tau(Eigen::VectorXd::Zero(model.nv())),
      zeta_dot(Eigen::VectorXd::Zero(model.nv())),
      L(Eigen::MatrixXd::Zero(model.nv(), model.nv())),
      D(Eigen::MatrixXd::Zero(6, model.njoints())),
      scratch_a(Eigen::VectorXd::Zero(model.nv())),
      scratch_b(Eigen::VectorXd::Zero(model.nv())) {
  // the vehicle's six coordinates are a chain at the root; a joint hangs from its parent link's
  // joint, or from the last vehicle coordinate
  std::vector<int> dof_parent(model.nv());
  for (int k = 0; k < 6; ++k) dof_parent[k] = k - 1;
  for (int j = 0; j < model.njoints(); ++j) {
    const int parent_body = model.bodies[model.joints[j].body].parent;
    dof_parent[6 + j] = parent_body == 0 ? 5 : 6 + (parent_body - 1);
  }
  tree = TreeSparsity(dof_parent);
  // axes along a joint-frame axis get the cheap rotation
  axis_kind.assign(model.njoints(), 3);
  axis_sign.assign(model.njoints(), 1.0);
  for (int j = 0; j < model.njoints(); ++j) {
    const Vec3& a = model.joints[j].axis;
    for (int c = 0; c < 3; ++c) {
      if (std::abs(a[c]) == 1.0 && a.squaredNorm() == 1.0) {
        axis_kind[j] = c;
        axis_sign[j] = a[c];
      }
    }
  }
}

}  // namespace uvms
