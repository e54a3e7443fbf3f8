// Parts from a mesh file: the components or triangles a part takes (by closedness, index, box,
// half-space, vertex list or named mesh group), labelled as given or, for teeth, by FDI number from
// their place in the arch. Open patches can be turned to face their antagonist.
#pragma once

#include <string>
#include <vector>

#include "engine/geometry/part.h"
#include "engine/io/scenario.h"

namespace quern::io {

// mesh_W: the file's mesh in metres; triangle_group: each triangle's group name (needed for a
// selection by group). Throws InputError naming the part when nothing is selected.
std::vector<Part> selectParts(const TriMesh& mesh_W, const PartSettings& settings,
                              const std::vector<std::string>& triangle_group = {});

// The mesh made of the given triangles of `mesh`, with only the vertices they use.
TriMesh subMesh(const TriMesh& mesh, const std::vector<int>& triangles);

}  // namespace quern::io
