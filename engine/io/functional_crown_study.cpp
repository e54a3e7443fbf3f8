#include "engine/io/functional_crown_study.h"

#include <filesystem>

#include "engine/geometry/tooth_numbering.h"
#include "engine/io/scenario.h"
#include "engine/io/yaml_fields.h"

namespace quern::io {

namespace fs = std::filesystem;

bool isFunctionalCrownStudy(const std::string& path) {
  const YAML::Node root = loadYamlFile(path, "study file");
  return root.IsMap() && root["carve"];
}

FunctionalCrownStudy loadFunctionalCrownStudy(const std::string& path) {
  FunctionalCrownStudy s;
  s.file = fs::absolute(path).lexically_normal().string();
  const std::string dir = fs::path(s.file).parent_path().string();
  YamlMap root(loadYamlFile(s.file, "study file"), s.file);
  s.name = root.string("name").value_or(fs::path(s.file).stem().string());
  s.case_file = resolvePath(root.requiredString("case"), dir);
  if (!fs::exists(s.case_file)) throw root.error("case", "scenario not found: " + s.case_file);
  auto carve = root.map("carve");
  if (!carve) throw root.error("", "missing 'carve'");
  s.tooth = carve->requiredString("tooth");
  if (!toothNumber(s.tooth)) throw carve->error("tooth", "expected an FDI tooth (T##)");
  s.clearance_m =
      carve->quantity("clearance", Dimension::kLength, s.clearance_m, Range::nonNegative());
  s.min_height_m =
      carve->quantity("min_height", Dimension::kLength, s.min_height_m, Range::positive());
  s.tolerance_m =
      carve->quantity("tolerance", Dimension::kLength, s.tolerance_m, Range::positive());
  carve->rejectUnknown();
  auto clench = root.map("clench");
  if (!clench) throw root.error("", "missing 'clench'");
  s.clench_file = resolvePath(clench->requiredString("scenario"), dir);
  if (!fs::exists(s.clench_file))
    throw clench->error("scenario", "scenario not found: " + s.clench_file);
  s.min_contralateral_share_pct = clench->number(
      "min_contralateral_share_pct", s.min_contralateral_share_pct, Range::closed(0.0, 100.0));
  clench->rejectUnknown();
  root.rejectUnknown();
  return s;
}

}  // namespace quern::io
