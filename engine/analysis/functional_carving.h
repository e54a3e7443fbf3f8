// A crown carved by the envelope its antagonists sweep along a motion: the functionally generated
// path (fe-kinetics-of-chewing-cycles.txt: "the movement space required for interference-free
// function should serve to develop algorithms that optimize computer-aided manufacturing of
// dental prostheses close to occlusion"; issue 12 section 5).
//
// The crown's vertices p_i are given in the frame S in which the crown stands still (the scan
// frame of the lower jaw's parts); the antagonist is a closed surface in W; the motion is a list
// of poses X_WS(t_k). At each sample the signed gap of vertex i to the antagonist is
//   g_ik = d(X_WS(t_k) p_i)        (contact_surface.h; < 0 inside)
// and vertex i must sink along the crown's occlusal axis a (unit, toward the antagonist, in S) by
//   r_i = max_k s*_ik,   s*_ik = min { s >= 0 : d(X_WS(t_k) (p_i - s a)) >= c },
// the depth below the envelope measured along a, plus the clearance c. s* is found by marching
// down the axis: d is 1-Lipschitz, so from a point with gap g < c the gap cannot reach c before
// a step of c - g (sphere tracing, Hart 1996), and the march (each step c - g plus half the
// tolerance, so that it ends) passes the first point where it does by half the tolerance at most.
// Against a flat antagonist face it lands there in one step; near a steep wall it takes a few (a
// node 0.05 mm from a wall, 0.3 mm below a face, needs the 0.3 mm, not a slope's estimate 0.05 mm /
// cos). The antagonist's own nodes (a cusp tip between the crown's vertices) count too: a node j at
// gap g_jk < c inside the crown's triangle T asks T's three vertices to sink by (c - g_jk) / |n_T .
// a|, the depth above T's plane along a. Triangles steeper than 60 degrees are left out: sinking a
// wall along the axis does not move it away from a node beside it (the node would drag the wall
// down without end), and walls do not stand in the way of closing. Vertices move independently, so
// a sunk vertex may let the antagonist between it and its neighbours: the carving is repeated
// (passes) on the carved crown until no vertex falls short of the clearance by more than the
// tolerance.
//
// Why along the occlusal axis and not along each contact normal: the crown's occlusal table is a
// height field over its footprint (engine/geometry/crown.h), and a common direction keeps it one:
// each vertex keeps its place in the projection on the footprint, so no occlusal triangle's
// projection turns over, and no two vertices cross; moving along diverging normals could fold
// the surface at a concave fossa. The carved vertex stays at least min_height above the crown's
// lowest point along a (its cervical base), so the side walls keep their orientation too. The
// result is checked anyway: closed, no triangle whose normal turned by more than 90 degrees.
#pragma once

#include <span>
#include <vector>

#include "engine/collision/contact_surface.h"
#include "engine/core/units.h"
#include "engine/geometry/tri_mesh.h"

namespace quern {

struct CarvingSettings {
  Vec3 axis_S = Vec3::UnitZ();  // the crown's occlusal direction, toward the antagonist (unit)
  double clearance_m = 20e-6;   // the gap left to the envelope (unit: m)
  double min_height_m = 1e-3;   // carved vertices stay this far above the base (unit: m)
  double tolerance_m = 1e-6;    // a pass stops the carving when no vertex needs more (unit: m)
  int max_passes = 6;
  // Also sink the triangles that the antagonist's nodes enter (off: the crown's vertices only).
  bool antagonist_nodes = true;
};

struct CarvingResult {
  TriMesh carved_S;
  std::vector<double> removed_m;  // per vertex, along the axis (unit: m)
  double volume_removed_m3 = 0;
  double max_removed_m = 0;
  int max_vertex = -1;       // where the most was removed (-1: nothing)
  int carved_vertices = 0;   // vertices moved at all
  int passes = 0;            // carving passes run
  double shortfall_m = 0;    // the largest (c - g) left after the last pass (0: none)
  int clamped_vertices = 0;  // vertices held at min_height (they may still fall short)
  // Validity of the carved mesh.
  bool closed_solid = false;
  int flipped_triangles = 0;  // normal turned by more than 90 degrees
};

struct Bound {
  Vec3 centre_S = Vec3::Zero();
  double radius_m = 0;
};
inline constexpr double kSteepestWall_rad = 60 * units::kDegree;
// Raises depth[v] for the crown's vertices under the antagonist's nodes inside the crown.
void antagonistNodeDepths(const TriMesh& crown_S, const ContactSurface& antagonist_W,
                          std::span<const Iso3> X_WS, std::span<const int> samples, const Bound& b,
                          const CarvingSettings& s, std::vector<double>& depth);

// How far a point p_W must sink along -a_W to clear the antagonist by c (s* above; unit: m).
inline constexpr int kMaxMarchSteps = 200;
double sinkingToClear(const ContactSurface& antagonist_W, const Vec3& p_W, const Vec3& a_W,
                      double reach_m, const CarvingSettings& settings);

// The vertices' needed sinking (r_i above, for the crown as it is now) over the samples.
std::vector<double> carvingDepths(const TriMesh& crown_S, const ContactSurface& antagonist_W,
                                  std::span<const Iso3> X_WS, const CarvingSettings& settings);

CarvingResult carveAlongMotion(const TriMesh& crown_S, const ContactSurface& antagonist_W,
                               std::span<const Iso3> X_WS, const CarvingSettings& settings = {});

}  // namespace quern
