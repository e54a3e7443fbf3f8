#include "engine/geometry/sphere_fit.h"

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>

#include "engine/core/tolerances.h"

namespace quern {

SphereFit fitSphere(const std::vector<Vec3>& points) {
  SphereFit fit;
  fit.points = points.size();
  if (points.size() < 4) return fit;
  // Centre the data for conditioning.
  Vec3 mean = Vec3::Zero();
  for (const Vec3& p : points) mean += p;
  mean /= static_cast<double>(points.size());
  // A planar, collinear or coincident set lies on infinitely many spheres (or none): no fit.
  // Its direction of least spread is the plane's normal; planar means every point is within the
  // reference length of that plane.
  Eigen::Matrix3d scatter = Eigen::Matrix3d::Zero();
  for (const Vec3& p : points) scatter += (p - mean) * (p - mean).transpose();
  const Vec3 normal = Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d>(scatter).eigenvectors().col(0);
  double out_of_plane = 0.0;
  for (const Vec3& p : points)
    out_of_plane = std::max(out_of_plane, std::abs((p - mean).dot(normal)));
  if (out_of_plane <= tol::kLength_m) return fit;

  Eigen::MatrixXd A(points.size(), 4);
  Eigen::VectorXd b(points.size());
  for (std::size_t i = 0; i < points.size(); ++i) {
    const Vec3 q = points[i] - mean;
    A.row(i) << 2.0 * q.x(), 2.0 * q.y(), 2.0 * q.z(), 1.0;
    b[i] = q.squaredNorm();
  }
  const Eigen::Vector4d x = A.colPivHouseholderQr().solve(b);
  Vec3 c = x.head<3>();
  double r2 = x[3] + c.squaredNorm();
  if (!(r2 > 0.0) || !std::isfinite(r2)) return fit;
  double r = std::sqrt(r2);

  // Gauss-Newton on r_i = |q_i - c| - r.
  for (int iter = 0; iter < 50; ++iter) {
    Eigen::Matrix4d JtJ = Eigen::Matrix4d::Zero();
    Eigen::Vector4d Jtr = Eigen::Vector4d::Zero();
    for (const Vec3& p : points) {
      const Vec3 d = p - mean - c;
      const double len = d.norm();
      if (len == 0.0) continue;
      Eigen::Vector4d J;
      J << -d / len, -1.0;
      const double res = len - r;
      JtJ += J * J.transpose();
      Jtr += J * res;
    }
    const Eigen::Vector4d step = JtJ.ldlt().solve(-Jtr);
    if (!step.allFinite()) break;
    c += step.head<3>();
    r += step[3];
    if (step.norm() <= 1e-12 * (1.0 + r)) break;
  }
  double sum = 0.0;
  for (const Vec3& p : points) {
    const double res = (p - mean - c).norm() - r;
    sum += res * res;
  }
  fit.centre = c + mean;
  fit.radius_m = std::abs(r);
  fit.rms_residual_m = std::sqrt(sum / static_cast<double>(points.size()));
  fit.valid = std::isfinite(fit.radius_m);
  return fit;
}

}  // namespace quern
