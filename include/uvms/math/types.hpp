#pragma once
/// \file
/// Fixed-size Eigen types used throughout (house style: fixed sizes for 3- and 6-vectors).

#include <Eigen/Core>
#include <Eigen/Geometry>  // cross products and quaternions everywhere

namespace uvms {

using Vec3 = Eigen::Vector3d;
using Mat3 = Eigen::Matrix3d;
using Vec6 = Eigen::Matrix<double, 6, 1>;
using Mat6 = Eigen::Matrix<double, 6, 6>;

}  // namespace uvms
