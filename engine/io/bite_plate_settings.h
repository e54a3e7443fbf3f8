// What a scenario says about an orthodontic bite plate (the `bite_plate` key, read by
// scenario_bite_plate.cpp, built by model_bite_plate.cpp; docs/scenarios.md): the method of
// individualized-masticatory-system-bite-plate.txt (its "Bite force analysis with orthodontic
// bite plate"): the mandible opened to the plate's thickness by the opening motion, a flat box
// fixed to the upper jaw that the lower incisors rest on.
#pragma once

#include <string>
#include <vector>

#include "engine/core/types.h"

namespace quern::io {

struct BitePlateSettings {
  enum class Orientation {
    kVertical,     // the plate's faces perpendicular to the model's vertical (the clench axis)
    kIncisorAxis,  // perpendicular to the mean long axis of the plate's lower teeth
  };
  bool present = false;
  // The plate's thickness, which is also the incisal opening the jaw is opened to (unit: m).
  double thickness_m = 3.5e-3;
  Orientation orientation = Orientation::kVertical;
  std::vector<std::string> teeth{"T31", "T32", "T41", "T42"};  // the lower teeth on the plate
  Vec3 p_left_condyle_W = Vec3::Zero();   // the hinge axis of the opening (unit: m)
  Vec3 p_right_condyle_W = Vec3::Zero();  // (unit: m)
  Vec3 p_incisor_W = Vec3::Zero();  // the point whose drop along the vertical is the opening (m)
  double margin_m = 1.0e-3;         // the plate reaches past the teeth on each side (unit: m)
  std::string file;                 // where it was written, for messages
  int line = -1;
};

// Where the model builder put the jaw and the plate (model_bite_plate.cpp), in W at the start.
struct BitePlatePlacement {
  double opening_rad = 0;          // the hinge rotation that opens the incisors
  Vec3 normal_W = Vec3::UnitZ();   // the plate's faces' normal, toward the upper jaw
  std::vector<std::string> teeth;  // as in the settings
  std::vector<Vec3> long_axes_W;   // each tooth's long axis, occlusal (long_axis.h)
  std::vector<double> gaps_m;      // each tooth's highest point below the plate (unit: m)
};

}  // namespace quern::io
