// Reader of `bite_plate` (engine/io/scenario_readers.h; docs/scenarios.md).
#include "engine/geometry/tooth_numbering.h"
#include "engine/io/scenario_readers.h"

namespace quern::io {

void readBitePlate(YamlMap& root, Scenario& s) {
  auto b = root.map("bite_plate");
  if (!b) return;
  BitePlateSettings out = s.bite_plate;
  out.present = true;
  out.file = s.file;
  out.line = b->line();
  out.thickness_m =
      b->quantity("thickness", Dimension::kLength, out.thickness_m, Range::positive());
  const bool axis = out.orientation == BitePlateSettings::Orientation::kIncisorAxis;
  out.orientation = b->choice("orientation", {"vertical", "incisor_axis"},
                              axis ? "incisor_axis" : "vertical") == "vertical"
                        ? BitePlateSettings::Orientation::kVertical
                        : BitePlateSettings::Orientation::kIncisorAxis;
  if (b->has("teeth")) {
    out.teeth.clear();
    for (const std::string& t : b->stringList("teeth")) {
      const auto fdi = toothNumber("T" + t);
      if (!fdi || toothJaw(*fdi) != Jaw::kLower)
        throw b->error("teeth", "lower FDI tooth numbers: [31, 32, 41, 42]");
      out.teeth.push_back("T" + t);
    }
    if (out.teeth.empty()) throw b->error("teeth", "a plate needs at least one tooth");
  }
  // The hinge and the incisor point: required where the plate is first written.
  for (const char* key : {"left_condyle", "right_condyle", "incisor_point"})
    if (!s.bite_plate.present && !b->hasQuantity(key, Dimension::kLength))
      throw b->error(std::string(key) + "_mm", "missing (a point [x, y, z] in the model's frame)");
  out.p_left_condyle_W = b->vector("left_condyle", Dimension::kLength, out.p_left_condyle_W);
  out.p_right_condyle_W = b->vector("right_condyle", Dimension::kLength, out.p_right_condyle_W);
  out.p_incisor_W = b->vector("incisor_point", Dimension::kLength, out.p_incisor_W);
  out.margin_m = b->quantity("margin", Dimension::kLength, out.margin_m, Range::nonNegative());
  b->rejectUnknown();
  s.bite_plate = out;
}

}  // namespace quern::io
