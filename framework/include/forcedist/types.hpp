#pragma once
// Eigen aliases shared by every layer. Units are SI throughout: N, N·m, m, rad.
#include <Eigen/Core>
#include <Eigen/Geometry>

namespace forcedist {

using Eigen::Matrix3d;
using Eigen::MatrixXd;
using Eigen::Vector2d;
using Eigen::Vector3d;
using Eigen::VectorXd;
using Vector6d = Eigen::Matrix<double, 6, 1>;
using Matrix6d = Eigen::Matrix<double, 6, 6>;
using Matrix6Xd = Eigen::Matrix<double, 6, Eigen::Dynamic>;

}  // namespace forcedist
