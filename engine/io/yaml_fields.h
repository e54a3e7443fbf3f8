// Reading scenario YAML with a unit on every quantity and a precise error for every mistake.
//
// A quantity is written with its unit in the key: `offset_mm: 0.7`, `stiffness_N_per_m: 60000`,
// `dt_s: 5e-5`. Any unit of the right dimension is accepted (offset_m, offset_mm, offset_um) and
// converted to SI. Every map is checked for keys it does not know; every error names the file,
// the key (as a dotted path) and the line.
#pragma once

#include <yaml-cpp/yaml.h>

#include <optional>
#include <set>
#include <string>
#include <vector>

#include "engine/core/error.h"
#include "engine/core/types.h"

namespace quern::io {

enum class Dimension {
  kLength,
  kArea,
  kForce,
  kStiffness,
  kPressureModulus,
  kPressure,
  kTime,
  kAngle,
  kMass,
  kDensity,
  kFrequency,
  kRate,
  kInertia,
  kVelocity,
  kAcceleration,
  kTorque,
  kDamping,              // N_s_per_m
  kRotationalStiffness,  // N_m_per_rad
  kRotationalDamping,    // N_m_s_per_rad
  kDimensionless
};

struct Range {
  double min = -std::numeric_limits<double>::infinity();
  double max = std::numeric_limits<double>::infinity();
  bool min_inclusive = true;
  static Range positive() { return {0.0, std::numeric_limits<double>::infinity(), false}; }
  static Range nonNegative() { return {0.0, std::numeric_limits<double>::infinity(), true}; }
  static Range closed(double lo, double hi) { return {lo, hi, true}; }
};

// The unit suffixes accepted for a dimension, with their factors to SI.
const std::vector<std::pair<std::string, double>>& unitsOf(Dimension d);

// Reads a YAML file; `what` names it in errors ("scenario file", "study file", ...). A missing
// file, a syntax error (with its line) or an unreadable file is an InputError naming the file.
// A map that gives the same key twice (at any depth) is an error at the second key's line.
YAML::Node loadYamlFile(const std::string& path, const std::string& what);
// The same check, for a document read from text (a sweep's changes, the fuzz target).
void rejectDuplicateKeys(const YAML::Node& node, const std::string& file);

class YamlMap {
 public:
  YamlMap(YAML::Node node, std::string file, std::string path = "");

  bool has(const std::string& key) const;
  // Whether any unit variant of the quantity `name` is present.
  bool hasQuantity(const std::string& name, Dimension d) const;
  // The unit variant of `name` the file gives (name_mm, ...), for messages; `name` if none.
  std::string givenKey(const std::string& name, Dimension d) const;
  std::optional<double> quantity(const std::string& name, Dimension d, Range range = {});
  double quantity(const std::string& name, Dimension d, double default_si, Range range = {});
  double requiredQuantity(const std::string& name, Dimension d, Range range = {});
  std::optional<Vec3> vector(const std::string& name, Dimension d);
  Vec3 vector(const std::string& name, Dimension d, const Vec3& default_si);
  // A list of quantities, e.g. times_s: [0, 0.1, 0.2].
  std::optional<std::vector<double>> quantityList(const std::string& name, Dimension d);

  std::optional<std::string> string(const std::string& key);
  std::string string(const std::string& key, const std::string& default_value);
  std::string requiredString(const std::string& key);
  std::string choice(const std::string& key, const std::vector<std::string>& options,
                     const std::string& default_value);
  bool boolean(const std::string& key, bool default_value);
  std::optional<double> number(const std::string& key, Range range = {});
  double number(const std::string& key, double default_value, Range range = {});
  long integer(const std::string& key, long default_value, Range range = {});
  std::optional<YamlMap> map(const std::string& key);
  std::vector<YamlMap> mapList(const std::string& key);
  std::vector<std::string> stringList(const std::string& key);
  // The raw node of a key (marks it used).
  std::optional<YAML::Node> node(const std::string& key);

  // Throws for the first key that was never read.
  void rejectUnknown() const;

  InputError error(const std::string& key, const std::string& message) const;
  const std::string& file() const { return file_; }
  const std::string& path() const { return path_; }
  int line() const { return node_.Mark().line + 1; }
  // The line of a key (of the map itself if the key is not there).
  int lineOf(const std::string& key) const;
  const YAML::Node& raw() const { return node_; }

 private:
  std::string dotted(const std::string& key) const {
    return key.empty() ? path_ : path_.empty() ? key : path_ + "." + key;
  }
  double toDouble(const YAML::Node& n, const std::string& key) const;
  void checkRange(double v_si, double factor, const Range& r, const std::string& key) const;

  YAML::Node node_;
  std::string file_;
  std::string path_;
  mutable std::set<std::string> used_;
};

}  // namespace quern::io
