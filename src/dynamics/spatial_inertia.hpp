#pragma once
// A body's spatial inertia about the inertial origin from its M_T, I_T and CoM, shared by the
// mass matrix and the articulated-body forward dynamics. Internal header.

#include "uvms/model/data.hpp"

namespace uvms::detail {

// a body's spatial inertia about the inertial origin, [[M_T, −M_T r̃], [r̃ M_T, I_T − r̃ M_T r̃]]
// (the CoM velocity is ṙ = v_O − r̃ ω), written block by block into I
[[gnu::always_inline]] inline void spatial_inertia(const BodyData& bd, Mat6& I) {
  // H = r̃ M_T column by column, and H r̃ row by row: (h r̃) = −(r × h)ᵀ for a row h
  Mat3 H;
  for (int c = 0; c < 3; ++c) H.col(c) = bd.r.cross(bd.M_T.col(c));
  Mat3 Q = bd.I_T;
  for (int c = 0; c < 3; ++c) Q.row(c) += bd.r.cross(Vec3(H.row(c).transpose())).transpose();
  I.topLeftCorner<3, 3>() = bd.M_T;
  I.topRightCorner<3, 3>() = H.transpose();
  I.bottomLeftCorner<3, 3>() = H;
  I.bottomRightCorner<3, 3>() = Q;
}

}  // namespace uvms::detail
