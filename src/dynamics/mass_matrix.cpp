// Mass matrix by the composite-rigid-body algorithm, spatial inertias about the origin in Σ_I.
#include "uvms/dynamics/mass_matrix.hpp"

#include "../model/argument_checks.hpp"
#include "spatial_inertia.hpp"
#include "unchecked.hpp"
#include "uvms/math/rotation.hpp"

namespace uvms {
namespace {

// joint j's column and row of M from its body's complete composite inertia: F = I_c S is the
// subtree's momentum for a unit joint rate; M(j, a) = S_aᵀ F for the joints a on the path to the
// vehicle, and the vehicle rows S_0ᵀ F = [f; n − r_0 × f]
[[gnu::always_inline]] inline void mass_matrix_column(const Model& model, const Data& data, int j,
                                                      Eigen::MatrixXd& M) {
  const int i = model.joints[j].body;
  const BodyData& bd = data.bodies[i];
  const Vec6 F = bd.I_c * bd.S;
  M(6 + j, 6 + j) = bd.S.dot(F);
  for (int b = model.bodies[i].parent; b != 0; b = model.bodies[b].parent) {
    const int jb = b - 1;
    M(6 + jb, 6 + j) = M(6 + j, 6 + jb) = data.bodies[b].S.dot(F);
  }
  const Vec3 f = F.head<3>();
  const Vec3 n = F.tail<3>() - data.bodies[0].p.cross(f);
  M.col(6 + j).head<3>() = f;
  M.col(6 + j).segment<3>(3) = n;
  M.row(6 + j).head<3>() = f.transpose();
  M.row(6 + j).segment<3>(3) = n.transpose();
}

// the vehicle block S_0ᵀ I_c S_0 with S_0 = [[E₃, r̃_0], [0, E₃]] (the twist about the origin
// for ν_0) and I_c = [[A, Hᵀ], [H, Q]] the whole system's composite inertia:
// [[A, B], [Bᵀ, Q + H r̃_0 − r̃_0 B]] with B = A r̃_0 + Hᵀ
[[gnu::always_inline]] inline void mass_matrix_base_block(const Data& data, Eigen::MatrixXd& M) {
  const Mat6& Ic = data.bodies[0].I_c;
  const Mat3 r0x = skew(data.bodies[0].p);
  const Mat3 B = Ic.topLeftCorner<3, 3>() * r0x + Ic.topRightCorner<3, 3>();
  M.topLeftCorner<3, 3>() = Ic.topLeftCorner<3, 3>();
  M.block<3, 3>(0, 3) = B;
  M.block<3, 3>(3, 0) = B.transpose();
  M.block<3, 3>(3, 3) = Ic.bottomRightCorner<3, 3>() + Ic.bottomLeftCorner<3, 3>() * r0x - r0x * B;
}

}  // namespace

const Eigen::MatrixXd& mass_matrix(const Model& model, Data& data) {
  detail::check_data("mass_matrix", model, data);
  return detail::mass_matrix(model, data);
}

const Eigen::MatrixXd& detail::mass_matrix(const Model& model, Data& data) {
  // composite inertias: every inertia is about the same point, so subtrees just add; a joint's
  // column of M is ready once its subtree is summed
  for (int i = 0; i < model.nbodies(); ++i) {
    detail::spatial_inertia(data.bodies[i], data.bodies[i].I_c);
  }
  for (int j = model.njoints() - 1; j >= 0; --j) {
    mass_matrix_column(model, data, j, data.M);
    const int i = model.joints[j].body;
    data.bodies[model.bodies[i].parent].I_c += data.bodies[i].I_c;
  }
  mass_matrix_base_block(data, data.M);
  return data.M;
}

}  // namespace uvms
