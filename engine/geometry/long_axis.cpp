#include "engine/geometry/long_axis.h"

#include <Eigen/Eigenvalues>
#include <stdexcept>

namespace quern {

Vec3 longAxis(const std::vector<Vec3>& points, const Vec3& toward) {
  if (points.size() < 2) throw std::invalid_argument("longAxis: needs at least two points");
  Vec3 mean = Vec3::Zero();
  for (const Vec3& p : points) mean += p;
  mean /= static_cast<double>(points.size());
  Mat3 covariance = Mat3::Zero();
  for (const Vec3& p : points) covariance += (p - mean) * (p - mean).transpose();
  const Eigen::SelfAdjointEigenSolver<Mat3> eigen(covariance);
  Vec3 axis = eigen.eigenvectors().col(2);  // eigenvalues ascend: the largest spread is last
  if (axis.dot(toward) < 0) axis = -axis;
  return axis;
}

Vec3 meanAxis(const std::vector<Vec3>& axes, const Vec3& toward) {
  Vec3 sum = Vec3::Zero();
  for (const Vec3& a : axes) sum += a.dot(toward) < 0 ? Vec3(-a) : a;
  return sum.normalized();
}

}  // namespace quern
