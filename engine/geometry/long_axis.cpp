#include "engine/geometry/long_axis.h"

#include <Eigen/Eigenvalues>
#include <cmath>
#include <stdexcept>

namespace quern {

namespace {

// The principal axes of the points' covariance, by ascending spread.
Mat3 principalAxes(const std::vector<Vec3>& points) {
  if (points.size() < 2) throw std::invalid_argument("longAxis: needs at least two points");
  Vec3 mean = Vec3::Zero();
  for (const Vec3& p : points) mean += p;
  mean /= static_cast<double>(points.size());
  Mat3 covariance = Mat3::Zero();
  for (const Vec3& p : points) covariance += (p - mean) * (p - mean).transpose();
  return Eigen::SelfAdjointEigenSolver<Mat3>(covariance).eigenvectors();
}

}  // namespace

Vec3 longAxis(const std::vector<Vec3>& points, const Vec3& toward) {
  Vec3 axis = principalAxes(points).col(2);  // eigenvalues ascend: the largest spread is last
  if (axis.dot(toward) < 0) axis = -axis;
  return axis;
}

Vec3 principalAxisNearest(const std::vector<Vec3>& points, const Vec3& toward) {
  const Mat3 axes = principalAxes(points);
  int best = 2;
  for (int k = 1; k >= 0; --k)
    if (std::abs(axes.col(k).dot(toward)) > std::abs(axes.col(best).dot(toward))) best = k;
  Vec3 axis = axes.col(best);
  if (axis.dot(toward) < 0) axis = -axis;
  return axis;
}

Vec3 meanAxis(const std::vector<Vec3>& axes, const Vec3& toward) {
  Vec3 sum = Vec3::Zero();
  for (const Vec3& a : axes) sum += a.dot(toward) < 0 ? Vec3(-a) : a;
  return sum.normalized();
}

}  // namespace quern
