// Reader of `edits` (engine/io/scenario_readers.h): a derived case's changes to its base's
// geometry, appended to the base's.
#include "engine/io/scenario_readers.h"

namespace quern::io {

namespace {

constexpr double kLongestMove_m = 0.1;

void readMove(YamlMap& move, EditSettings& edit) {
  edit.kind = EditSettings::Kind::kMove;
  edit.jaw = readJaw(move, "jaw", "lower");
  edit.region = move.requiredString("region");
  edit.translation_m = move.vector("translate", Dimension::kLength, Vec3::Zero());
  // A move longer than a mandible (about 100 mm) takes the region out of the jaw: a unit slip.
  if (edit.translation_m.norm() > kLongestMove_m)
    throw move.error(move.givenKey("translate", Dimension::kLength),
                     "a move of " + std::to_string(edit.translation_m.norm() * 1e3) +
                         " mm is longer than a jaw (at most 100 mm): is its unit right?");
  edit.rotation_rad = move.quantity("rotate", Dimension::kAngle, 0.0);
  edit.rotation_axis = move.vector("axis", Dimension::kDimensionless, Vec3::UnitZ());
  if (edit.rotation_axis.norm() == 0)
    throw move.error("axis", "the rotation axis must not be zero");
  edit.rotation_axis.normalize();
  edit.rotation_centre_m = move.vector("about", Dimension::kLength, Vec3::Zero());
}

void readRemove(YamlMap& remove, EditSettings& edit) {
  edit.kind = EditSettings::Kind::kRemove;
  edit.jaw = readJaw(remove, "jaw", "lower");
  edit.region = remove.requiredString("region");
}

void readAddPart(YamlMap& add, const Scenario& s, const std::string& dir, EditSettings& edit) {
  edit.kind = EditSettings::Kind::kAddPart;
  edit.part = readPart(add, s, dir);
  edit.jaw = edit.part->jaw;
  edit.region = edit.part->region;
}

void readCrown(YamlMap& crown, EditSettings& edit) {
  edit.kind = EditSettings::Kind::kCrown;
  edit.jaw = readJaw(crown, "jaw", "lower");
  edit.region = crown.requiredString("tooth");
  edit.crown_height_offset_m = crown.quantity("height_offset", Dimension::kLength, 0.0);
  // The offset counts from the original tooth's height or from the crown's first touch.
  edit.crown_from_touch = crown.choice("height_from", {"original", "touch"}, "original") == "touch";
  edit.crown_mirror = crown.choice("shape", {"generic", "mirror"}, "generic") == "mirror";
  edit.crown_fossa_depth_m = crown.quantity("fossa_depth", Dimension::kLength,
                                            edit.crown_fossa_depth_m, Range::nonNegative());
  edit.crown_inset_m =
      crown.quantity("inset", Dimension::kLength, edit.crown_inset_m, Range::nonNegative());
}

}  // namespace

void readEdits(YamlMap& root, Scenario& s, const std::string& dir) {
  for (YamlMap e : root.mapList("edits")) {
    EditSettings edit;
    edit.file = s.file;
    std::optional<YamlMap> item;
    if ((item = e.map("move"))) {
      readMove(*item, edit);
    } else if ((item = e.map("remove"))) {
      readRemove(*item, edit);
    } else if ((item = e.map("add_part"))) {
      readAddPart(*item, s, dir, edit);
    } else if ((item = e.map("crown"))) {
      readCrown(*item, edit);
    } else if ((item = e.map("implant"))) {
      // A crown on an implant: the same crown, fixed rigidly to the bone (never on a PDL).
      readCrown(*item, edit);
      edit.implant = true;
    } else {
      throw e.error("", "an edit is one of: move, remove, add_part, crown, implant");
    }
    edit.line = item->line();
    item->rejectUnknown();
    e.rejectUnknown();
    s.edits.push_back(edit);
  }
}

}  // namespace quern::io
