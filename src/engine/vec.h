#pragma once
// the small fixed-size types of the engine, from eigen.
#include <Eigen/Core>
#include <Eigen/Geometry>

namespace talus {
using Vec3 = Eigen::Vector3d;
using Quat = Eigen::Quaterniond;
using Mat3 = Eigen::Matrix3d;
}  // namespace talus
