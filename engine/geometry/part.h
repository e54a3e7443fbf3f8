// A part: one mesh of a jaw, in a named region, in the world frame at the start of a run.
#pragma once

#include <limits>
#include <string>
#include <vector>

#include "engine/core/jaw.h"
#include "engine/geometry/tri_mesh.h"

namespace quern {

struct Part {
  std::string name;  // e.g. "lower_LDA"
  Jaw jaw = Jaw::kLower;
  std::string region;  // LDA, RDA, LJ, RJ, ...
  TriMesh mesh_W;      // metres, world frame
  bool closed = true;  // a closed solid (checked); false for a one-sided open patch
  double max_depth_m =
      std::numeric_limits<double>::infinity();  // open patch: layer depth behind it
};

// A named point a geometry source knows about (e.g. a joint-head centre), world frame, metres.
struct Landmark {
  std::string name;
  Vec3 p_W = Vec3::Zero();
};

struct PartSet {
  std::vector<Part> parts;
  std::vector<Landmark> landmarks;
  // From the frame of the template a generator scaled to the world frame: anatomy given on the
  // template (F1's muscle table on the generated human jaw) follows the subject. Identity for
  // meshes read as they are.
  Eigen::Affine3d template_to_W = Eigen::Affine3d::Identity();
};

}  // namespace quern
