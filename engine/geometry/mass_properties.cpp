#include "engine/geometry/mass_properties.h"

#include <Eigen/Eigenvalues>

namespace quern {

MassProperties massProperties(const TriMesh& mesh, double density) {
  // Accumulate volume integrals of 1, x, y, z, x^2, y^2, z^2, xy, yz, zx over signed tetrahedra.
  double v = 0.0;
  Vec3 first = Vec3::Zero();
  Vec3 squares = Vec3::Zero();
  Vec3 products = Vec3::Zero();  // xy, yz, zx
  for (std::size_t t = 0; t < mesh.triangleCount(); ++t) {
    const Vec3& a = mesh.corner(t, 0);
    const Vec3& b = mesh.corner(t, 1);
    const Vec3& c = mesh.corner(t, 2);
    const double det = a.dot(b.cross(c));  // 6 x signed tetra volume
    v += det / 6.0;
    first += det / 24.0 * (a + b + c);
    for (int i = 0; i < 3; ++i) {
      const int j = (i + 1) % 3;
      squares[i] +=
          det / 60.0 *
          (a[i] * a[i] + b[i] * b[i] + c[i] * c[i] + a[i] * b[i] + b[i] * c[i] + c[i] * a[i]);
      products[i] += det / 120.0 *
                     (2.0 * (a[i] * a[j] + b[i] * b[j] + c[i] * c[j]) + a[i] * b[j] + a[j] * b[i] +
                      b[i] * c[j] + b[j] * c[i] + c[i] * a[j] + c[j] * a[i]);
    }
  }
  MassProperties mp;
  mp.volume_m3 = v;
  mp.mass_kg = density * v;
  if (v == 0.0) return mp;
  mp.p_com_M = first / v;
  // Inertia about the origin, then shift to the centre of mass (parallel axis theorem).
  Mat3 I0;
  I0(0, 0) = squares[1] + squares[2];
  I0(1, 1) = squares[2] + squares[0];
  I0(2, 2) = squares[0] + squares[1];
  I0(0, 1) = I0(1, 0) = -products[0];
  I0(1, 2) = I0(2, 1) = -products[1];
  I0(2, 0) = I0(0, 2) = -products[2];
  I0 *= density;
  const Vec3& c = mp.p_com_M;
  mp.inertia_com = I0 - mp.mass_kg * (c.squaredNorm() * Mat3::Identity() - c * c.transpose());
  return mp;
}

MassProperties combine(const MassProperties& a, const MassProperties& b) {
  MassProperties r;
  r.mass_kg = a.mass_kg + b.mass_kg;
  r.volume_m3 = a.volume_m3 + b.volume_m3;
  if (r.mass_kg <= 0.0) return r;
  r.p_com_M = (a.mass_kg * a.p_com_M + b.mass_kg * b.p_com_M) / r.mass_kg;
  auto shifted = [&](const MassProperties& m) {
    const Vec3 d = m.p_com_M - r.p_com_M;
    return Mat3(m.inertia_com +
                m.mass_kg * (d.squaredNorm() * Mat3::Identity() - d * d.transpose()));
  };
  r.inertia_com = shifted(a) + shifted(b);
  return r;
}

PrincipalAxes principalAxes(const Mat3& inertia) {
  Eigen::SelfAdjointEigenSolver<Mat3> solver(inertia);
  PrincipalAxes pa;
  pa.moments = solver.eigenvalues();
  pa.R_FP = solver.eigenvectors();
  if (pa.R_FP.determinant() < 0.0) pa.R_FP.col(2) *= -1.0;  // keep it a rotation
  return pa;
}

}  // namespace quern
