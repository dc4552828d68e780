// Mass matrix by the composite-rigid-body algorithm, spatial inertias about the origin in Σ_I.
#include "uvms/dynamics/mass_matrix.hpp"

namespace uvms {

const Eigen::MatrixXd& mass_matrix(const Model& model, Data& data) {
  // composite inertias: every inertia is about the same point, so subtrees just add
  for (int i = 0; i < model.nbodies(); ++i) data.bodies[i].I_c = data.bodies[i].I_O;
  for (int j = model.njoints() - 1; j >= 0; --j) {
    const int i = model.joints[j].body;
    data.bodies[model.bodies[i].parent].I_c += data.bodies[i].I_c;
  }

  // the vehicle's twist about the origin is S_0 ν_0 with S_0 = [[E₃, r̃_0], [0, E₃]];
  // S_0ᵀ [f; n] = [f; n − r_0 × f]
  const Vec3 r0 = data.bodies[0].p;
  auto base_project = [&r0](const Vec6& F) {
    Vec6 out;
    out << F.head<3>(), F.tail<3>() - r0.cross(F.head<3>());
    return out;
  };

  Eigen::MatrixXd& M = data.M;
  for (int j = 0; j < model.njoints(); ++j) {
    const int i = model.joints[j].body;
    const BodyData& bd = data.bodies[i];
    const Vec6 F = bd.I_c * bd.S;  // momentum of the subtree for a unit joint rate
    M(6 + j, 6 + j) = bd.S.dot(F);
    for (int b = model.bodies[i].parent; b != 0; b = model.bodies[b].parent) {
      const int jb = b - 1;
      M(6 + jb, 6 + j) = M(6 + j, 6 + jb) = data.bodies[b].S.dot(F);
    }
    const Vec6 Fb = base_project(F);
    M.block<6, 1>(0, 6 + j) = Fb;
    M.block<1, 6>(6 + j, 0) = Fb.transpose();
  }
  // vehicle block: S_0ᵀ I_c S_0
  const Mat6& Ic = data.bodies[0].I_c;
  Mat6 IS;
  IS.leftCols<3>() = Ic.leftCols<3>();
  for (int c = 0; c < 3; ++c) {
    IS.col(3 + c) = Ic.col(3 + c) - Ic.leftCols<3>() * Vec3::Unit(c).cross(r0);
  }
  for (int c = 0; c < 6; ++c) M.block<6, 1>(0, c) = base_project(IS.col(c));
  return M;
}

}  // namespace uvms
