// A closed solid bounded by a height field: a functional surface y = f(x, z) sampled on a regular
// grid over a parallelogram footprint, vertical side walls, and a back face y = g(x, z).
//
// Footprint: p(s, t) = origin + s edge_u + t edge_v in the (x, z) plane, s, t in [0, 1]; the
// functional grid has cells_u x cells_v cells, node (i, j) at p(i / cells_u, j / cells_v).
// The back face is meshed coarser: a ring of triangles joins its boundary (the functional grid's
// boundary spacing) to an interior grid of spacing about back_spacing. The walls are vertical
// columns under every boundary node, divided at about back_spacing in height, so every wall cell
// is a planar quadrilateral whatever the slope of the functional surface along the edge.
//
// Result: one closed, manifold, consistently and outward oriented mesh of genus 0
// (triangles = 2 vertices - 4). Vertices [0, (cells_u + 1)(cells_v + 1)) are the functional grid,
// node (i, j) at index i (cells_v + 1) + j, so callers can find the functional surface.
#pragma once

#include <Eigen/Core>
#include <functional>

#include "engine/geometry/tri_mesh.h"

namespace quern::generators {

struct HeightFieldSolidSpec {
  enum class Facing { kUp, kDown };  // the functional surface faces +y (back below) or -y

  Eigen::Vector2d origin_xz = Eigen::Vector2d::Zero();
  Eigen::Vector2d edge_u_xz = Eigen::Vector2d::UnitX();
  Eigen::Vector2d edge_v_xz = Eigen::Vector2d::UnitY();
  int cells_u = 1;
  int cells_v = 1;
  double back_spacing_m = 0.0;  // target edge of back face and walls; <= 0: the functional spacing
  Facing facing = Facing::kUp;
  std::function<double(double x, double z)> surface_y;  // the functional surface
  std::function<double(double x, double z)> back_y;     // strictly behind the surface everywhere
};

// Throws std::invalid_argument for a degenerate footprint or a back face not behind the surface.
TriMesh heightFieldSolid(const HeightFieldSolidSpec& spec);

inline std::size_t functionalVertexCount(const HeightFieldSolidSpec& spec) {
  return static_cast<std::size_t>(spec.cells_u + 1) * static_cast<std::size_t>(spec.cells_v + 1);
}

}  // namespace quern::generators
