#include "tools/generators/heightfield_solid.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <stdexcept>

namespace quern::generators {

namespace {

// A closed loop of vertex indices around the footprint, counter-clockwise in (s, t), starting
// at the (s, t) = (0, 0) corner; corner[k] is the position in `index` of the k-th corner.
struct Loop {
  std::vector<int> index;
  std::array<std::size_t, 4> corner{};
};

// Joins loop A to loop B by a strip of triangles, side by side between matching corners (so no
// triangle spans a corner), taking the shorter diagonal at each step. Triangles (A_i, A_i+1, B_j)
// and (A_i, B_j+1, B_j) are oriented like the quad A_i, A_i+1, B_j+1, B_j. Any such monotone strip
// is valid here: on the walls A and B are vertical columns, on the back face B is inset from A.
void zipper(const Loop& a, const Loop& b, const std::vector<Vec3>& V, std::vector<Tri>& out) {
  const std::size_t m = a.index.size();
  const std::size_t n = b.index.size();
  auto ia = [&](std::size_t k) { return a.index[k % m]; };
  auto ib = [&](std::size_t k) { return b.index[k % n]; };
  for (int side = 0; side < 4; ++side) {
    std::size_t i = a.corner[side];
    std::size_t j = b.corner[side];
    const std::size_t i_end = side < 3 ? a.corner[side + 1] : m;
    const std::size_t j_end = side < 3 ? b.corner[side + 1] : n;
    while (i < i_end || j < j_end) {
      bool advance_a = j == j_end;
      if (i < i_end && j < j_end)
        advance_a =
            (V[ia(i + 1)] - V[ib(j)]).squaredNorm() <= (V[ia(i)] - V[ib(j + 1)]).squaredNorm();
      if (advance_a) {
        out.emplace_back(ia(i), ia(i + 1), ib(j));
        ++i;
      } else {
        out.emplace_back(ia(i), ib(j + 1), ib(j));
        ++j;
      }
    }
  }
}

// The boundary of the sub-grid i in [i0, i1], j in [j0, j1] of a grid whose node (i, j) has
// index first + i * stride_i + j * stride_j.
Loop gridLoop(int first, int stride_i, int stride_j, int i0, int i1, int j0, int j1) {
  Loop loop;
  auto add = [&](int i, int j) { loop.index.push_back(first + i * stride_i + j * stride_j); };
  loop.corner[0] = loop.index.size();
  for (int i = i0; i < i1; ++i) add(i, j0);
  loop.corner[1] = loop.index.size();
  for (int j = j0; j < j1; ++j) add(i1, j);
  loop.corner[2] = loop.index.size();
  for (int i = i1; i > i0; --i) add(i, j1);
  loop.corner[3] = loop.index.size();
  for (int j = j1; j > j0; --j) add(i0, j);
  return loop;
}

// Grid cells as two triangles each; `up` selects the winding that faces +y for a footprint map
// of positive orientation (s along x, t along z).
void gridTriangles(int first, int stride_i, int stride_j, int i0, int i1, int j0, int j1, bool up,
                   std::vector<Tri>& out) {
  for (int i = i0; i < i1; ++i) {
    for (int j = j0; j < j1; ++j) {
      const int n00 = first + i * stride_i + j * stride_j;
      const int n10 = n00 + stride_i;
      const int n01 = n00 + stride_j;
      const int n11 = n10 + stride_j;
      if (up) {
        out.emplace_back(n00, n11, n10);
        out.emplace_back(n00, n01, n11);
      } else {
        out.emplace_back(n00, n10, n11);
        out.emplace_back(n00, n11, n01);
      }
    }
  }
}

}  // namespace

TriMesh heightFieldSolid(const HeightFieldSolidSpec& spec) {
  if (spec.cells_u < 1 || spec.cells_v < 1)
    throw std::invalid_argument("heightFieldSolid: the grid needs at least one cell each way");
  if (!spec.surface_y || !spec.back_y)
    throw std::invalid_argument("heightFieldSolid: surface and back functions are required");
  const Eigen::Vector2d& eu = spec.edge_u_xz;
  const Eigen::Vector2d& ev = spec.edge_v_xz;
  // Orientation of the footprint map in (x, z): +1 when s, t turn like x, z.
  const double orientation = eu.x() * ev.y() - eu.y() * ev.x();
  if (!(std::abs(orientation) > 0.0))
    throw std::invalid_argument("heightFieldSolid: degenerate footprint");

  // Build with the functional surface on top; a downward-facing solid is built mirrored in y.
  const double sign = spec.facing == HeightFieldSolidSpec::Facing::kUp ? 1.0 : -1.0;
  auto top = [&](double x, double z) { return sign * spec.surface_y(x, z); };
  auto back = [&](double x, double z) { return sign * spec.back_y(x, z); };
  auto at = [&](double s, double t) -> Eigen::Vector2d { return spec.origin_xz + s * eu + t * ev; };

  const int nu = spec.cells_u;
  const int nv = spec.cells_v;
  const double lu = eu.norm();
  const double lv = ev.norm();
  const double fine = std::min(lu / nu, lv / nv);
  const double coarse = spec.back_spacing_m > 0.0 ? std::max(spec.back_spacing_m, fine) : fine;

  TriMesh mesh;
  std::vector<Vec3>& V = mesh.vertices;
  std::vector<Tri>& T = mesh.triangles;

  // 1. Functional grid.
  for (int i = 0; i <= nu; ++i)
    for (int j = 0; j <= nv; ++j) {
      const Eigen::Vector2d p = at(static_cast<double>(i) / nu, static_cast<double>(j) / nv);
      V.emplace_back(p.x(), top(p.x(), p.y()), p.y());
    }
  gridTriangles(0, nv + 1, 1, 0, nu, 0, nv, true, T);
  const Loop top_loop = gridLoop(0, nv + 1, 1, 0, nu, 0, nv);

  // 2. Walls: a column under each boundary node, levels 1..K (level K is the back's boundary).
  const std::size_t ring = top_loop.index.size();
  std::vector<Eigen::Vector2d> column_xz(ring);
  std::vector<double> column_top(ring), column_back(ring);
  double tallest = 0.0;
  for (std::size_t c = 0; c < ring; ++c) {
    const Vec3& p = V[top_loop.index[c]];
    column_xz[c] = Eigen::Vector2d(p.x(), p.z());
    column_top[c] = p.y();
    column_back[c] = back(p.x(), p.z());
    if (!(column_back[c] < column_top[c]))
      throw std::invalid_argument("heightFieldSolid: the back face is not behind the surface");
    tallest = std::max(tallest, column_top[c] - column_back[c]);
  }
  const int levels = std::max(1, static_cast<int>(std::ceil(tallest / coarse)));

  // Back face interior: a coarse grid inset by one coarse cell, or (for a footprint too small
  // to coarsen) the functional grid itself.
  const int nbu = std::max(1, static_cast<int>(std::lround(lu / coarse)));
  const int nbv = std::max(1, static_cast<int>(std::lround(lv / coarse)));
  const bool coarse_back = nbu >= 3 && nbv >= 3 && (nbu < nu || nbv < nv);

  Loop previous = top_loop;
  for (int k = 1; k <= levels; ++k) {
    Loop level;
    level.corner = top_loop.corner;
    const double f = static_cast<double>(k) / levels;
    const bool last = k == levels;
    if (last && !coarse_back) {
      // The back face is the functional grid again: its boundary closes the walls.
      const int first = static_cast<int>(V.size());
      for (int i = 0; i <= nu; ++i)
        for (int j = 0; j <= nv; ++j) {
          const Eigen::Vector2d p = at(static_cast<double>(i) / nu, static_cast<double>(j) / nv);
          V.emplace_back(p.x(), back(p.x(), p.y()), p.y());
        }
      gridTriangles(first, nv + 1, 1, 0, nu, 0, nv, false, T);
      level = gridLoop(first, nv + 1, 1, 0, nu, 0, nv);
    } else {
      for (std::size_t c = 0; c < ring; ++c) {
        level.index.push_back(static_cast<int>(V.size()));
        const double y = last ? column_back[c] : (1.0 - f) * column_top[c] + f * column_back[c];
        V.emplace_back(column_xz[c].x(), y, column_xz[c].y());
      }
    }
    // Columns match one to one: each wall quad is split along its shorter diagonal.
    zipper(previous, level, V, T);
    previous = std::move(level);
  }

  if (coarse_back) {
    const int first = static_cast<int>(V.size());
    for (int i = 1; i < nbu; ++i)
      for (int j = 1; j < nbv; ++j) {
        const Eigen::Vector2d p = at(static_cast<double>(i) / nbu, static_cast<double>(j) / nbv);
        V.emplace_back(p.x(), back(p.x(), p.y()), p.y());
      }
    // Inner grid node (i, j), i in [1, nbu-1], j in [1, nbv-1], at first + (i-1)(nbv-1) + (j-1).
    const int base = first - (nbv - 1) - 1;
    gridTriangles(base, nbv - 1, 1, 1, nbu - 1, 1, nbv - 1, false, T);
    const Loop inner = gridLoop(base, nbv - 1, 1, 1, nbu - 1, 1, nbv - 1);
    zipper(previous, inner, V, T);
  }

  if (sign < 0.0)
    for (Vec3& p : V) p.y() = -p.y();
  // Built for a positively oriented footprint with the surface on top; each mirror flips.
  if ((orientation < 0.0) != (sign < 0.0)) flipOrientation(mesh);
  return mesh;
}

}  // namespace quern::generators
