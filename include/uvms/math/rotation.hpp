#pragma once
/// \file
/// Rotation helpers for the roll-pitch-yaw convention of design §1:
/// ^I R = Rz(ψ_y) Ry(ψ_p) Rx(ψ_r), and eq. 14's S_ψ (with the paper's typesetting corrected).

#include "uvms/math/types.hpp"

namespace uvms {

/// r̃: the skew-symmetric matrix with r̃ a = r × a.
Mat3 skew(const Vec3& r);

/// Rz(yaw) Ry(pitch) Rx(roll) for rpy = [roll, pitch, yaw], rad.
Mat3 rpy_to_matrix(const Vec3& rpy);

/// Roll-pitch-yaw of a rotation matrix; pitch in [−π/2, π/2], roll and yaw in (−π, π].
Vec3 matrix_to_rpy(const Mat3& R);

/// S_ψ of eq. 14 (ω = S_ψ ψ̇) for the convention above:
/// [[cψp cψy, −sψy, 0], [cψp sψy, cψy, 0], [−sψp, 0, 1]].
Mat3 S_psi(const Vec3& rpy);

/// Wraps an angle to (−π, π].
double wrap_angle(double a);

}  // namespace uvms
