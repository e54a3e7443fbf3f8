// VTK XML PolyData (.vtp) frames with a ParaView collection (.pvd) index. Each frame holds one
// piece per contact surface, in world coordinates, with per-node contact pressure, force and
// region id, and as field data the time (TimeValue, s) and the region names that region_id
// indexes (region_names). Binary data are appended raw and LZMA-compressed in VTK's block layout
// (io/vtk_compression.h), UInt64 headers. Coordinates, pressures and forces are Float32: seven
// significant digits, 8 nm at 100 mm, far below the 1 um within which mesh nodes are welded
// (tol::kWeld_m), and what ParaView draws with anyway; connectivity, offsets and region ids
// are Int32, the jaw UInt8.
// Both are written whole and renamed into place (engine/io/atomic_file.h): a reader never sees
// half a frame.
#pragma once

#include <string>
#include <vector>

#include "engine/geometry/tri_mesh.h"

namespace quern::io {

struct VtkPiece {
  const TriMesh* mesh = nullptr;  // vertices in the piece's own frame
  Iso3 X_W = Iso3::Identity();    // maps them to world
  // Point data; a shorter vector leaves the remaining nodes at zero. Each array's meaning is the
  // caller's (docs/outputs.md, "contacts/", for a run's frames).
  std::vector<double> pressure_MPa;
  std::vector<double> own_pressure_MPa;
  std::vector<Vec3> force_N;
  std::vector<int> point_label;  // label id of each node (region_id in the file)
  std::vector<int> cell_label;   // label id of each triangle
  int jaw = 0;                   // 0 upper, 1 lower
};

// The frame's field data: what ParaView's "Annotate Time" and a Python shell read.
struct VtkFrameInfo {
  double time_s = 0;                      // TimeValue (unit: s)
  std::vector<std::string> region_names;  // region_names[region_id]
};

void writeVtp(const std::string& path, const std::vector<VtkPiece>& pieces, double length_unit_m,
              const VtkFrameInfo& info = {});

struct PvdEntry {
  double time_s;
  std::string file;  // relative to the .pvd
};
void writePvd(const std::string& path, const std::vector<PvdEntry>& entries);

}  // namespace quern::io
