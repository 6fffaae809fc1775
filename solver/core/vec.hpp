#pragma once
// Small fixed-size vectors shared by every area of the solver.
#include <Eigen/Core>
#include <Eigen/Geometry>  // cross products

namespace cytosol {
using Vec3 = Eigen::Vector3d;
using Mat3 = Eigen::Matrix3d;
}  // namespace cytosol
