#include "engine/io/yaml_fields.h"

#include <cmath>
#include <filesystem>
#include <sstream>

#include "engine/core/units.h"

namespace quern::io {

namespace {

// yaml-cpp keeps both of two equal keys and answers a look-up with the first: a second
// `friction:` or `time:` block would be dropped without a word. `budget` bounds the nodes
// visited: aliases share nodes, and a file of nested aliases would be exponential to walk
// (a scenario has a few thousand nodes).
void rejectDuplicateKeysOf(const YAML::Node& node, const std::string& file, long& budget) {
  if (--budget < 0) return;
  if (node.IsSequence())
    for (const YAML::Node& item : node) rejectDuplicateKeysOf(item, file, budget);
  if (!node.IsMap()) return;
  std::set<std::string> seen;
  for (const auto& kv : node) {
    if (kv.first.IsScalar() && !seen.insert(kv.first.Scalar()).second)
      throw InputError(file, kv.first.Scalar(), kv.first.Mark().line + 1,
                       "duplicate key: given already at line " +
                           std::to_string(YamlMap(node, file).lineOf(kv.first.Scalar())) +
                           " of the same map (YAML keeps only one)");
    rejectDuplicateKeysOf(kv.second, file, budget);
  }
}

}  // namespace

void rejectDuplicateKeys(const YAML::Node& node, const std::string& file) {
  long budget = 1000000;
  rejectDuplicateKeysOf(node, file, budget);
}

YAML::Node loadYamlFile(const std::string& path, const std::string& what) {
  if (!std::filesystem::exists(path)) throw InputError(path, "", -1, what + " not found");
  if (std::filesystem::is_directory(path))
    throw InputError(path, "", -1, "is a folder: expected a " + what + " (YAML)");
  try {
    YAML::Node doc = YAML::LoadFile(path);
    rejectDuplicateKeys(doc, path);
    return doc;
  } catch (const YAML::ParserException& e) {
    throw InputError(path, "", e.mark.line + 1, "YAML syntax error: " + e.msg);
  } catch (const YAML::Exception& e) {
    throw InputError(path, "", -1, std::string("cannot read: ") + e.what());
  }
}

const std::vector<std::pair<std::string, double>>& unitsOf(Dimension d) {
  using namespace units;
  static const std::vector<std::pair<std::string, double>> length{
      {"m", kMetre}, {"mm", kMillimetre}, {"um", kMicrometre}, {"cm", kCentimetre}};
  static const std::vector<std::pair<std::string, double>> area{{"m2", 1.0},
                                                                {"mm2", kSquareMillimetre}};
  static const std::vector<std::pair<std::string, double>> force{{"N", 1.0}, {"kN", kKilonewton}};
  static const std::vector<std::pair<std::string, double>> stiffness{{"N_per_m", 1.0},
                                                                     {"N_per_mm", kMmPerM}};
  static const std::vector<std::pair<std::string, double>> pressure_modulus{
      {"N_per_m3", 1.0}, {"N_per_mm3", kMm3PerM3}, {"MPa_per_mm", kMegapascal * kMmPerM}};
  static const std::vector<std::pair<std::string, double>> pressure{
      {"Pa", 1.0}, {"kPa", kKilopascal}, {"MPa", kMegapascal}};
  static const std::vector<std::pair<std::string, double>> time{
      {"s", 1.0}, {"ms", kMillisecond}, {"us", kMicrosecond}};
  static const std::vector<std::pair<std::string, double>> angle{{"rad", 1.0}, {"deg", kDegree}};
  static const std::vector<std::pair<std::string, double>> mass{{"kg", 1.0}, {"g", kGram}};
  static const std::vector<std::pair<std::string, double>> density{
      {"kg_per_m3", 1.0}, {"g_per_cm3", kGramPerCubicCentimetre}};
  static const std::vector<std::pair<std::string, double>> frequency{{"Hz", 1.0}};
  static const std::vector<std::pair<std::string, double>> rate{{"per_s", 1.0}};
  static const std::vector<std::pair<std::string, double>> inertia{{"kg_m2", 1.0},
                                                                   {"kg_mm2", kSquareMillimetre}};
  static const std::vector<std::pair<std::string, double>> velocity{{"m_per_s", 1.0},
                                                                    {"mm_per_s", kMillimetre}};
  static const std::vector<std::pair<std::string, double>> acceleration{{"m_per_s2", 1.0}};
  static const std::vector<std::pair<std::string, double>> torque{{"N_m", 1.0},
                                                                  {"N_mm", kMillimetre}};
  static const std::vector<std::pair<std::string, double>> damping{{"N_s_per_m", 1.0}};
  static const std::vector<std::pair<std::string, double>> rotational_stiffness{
      {"N_m_per_rad", 1.0}};
  static const std::vector<std::pair<std::string, double>> rotational_damping{
      {"N_m_s_per_rad", 1.0}};
  static const std::vector<std::pair<std::string, double>> none{{"", 1.0}};
  switch (d) {
    case Dimension::kLength:
      return length;
    case Dimension::kArea:
      return area;
    case Dimension::kForce:
      return force;
    case Dimension::kStiffness:
      return stiffness;
    case Dimension::kPressureModulus:
      return pressure_modulus;
    case Dimension::kPressure:
      return pressure;
    case Dimension::kTime:
      return time;
    case Dimension::kAngle:
      return angle;
    case Dimension::kMass:
      return mass;
    case Dimension::kDensity:
      return density;
    case Dimension::kFrequency:
      return frequency;
    case Dimension::kRate:
      return rate;
    case Dimension::kInertia:
      return inertia;
    case Dimension::kVelocity:
      return velocity;
    case Dimension::kAcceleration:
      return acceleration;
    case Dimension::kTorque:
      return torque;
    case Dimension::kDamping:
      return damping;
    case Dimension::kRotationalStiffness:
      return rotational_stiffness;
    case Dimension::kRotationalDamping:
      return rotational_damping;
    case Dimension::kDimensionless:
      return none;
  }
  return none;
}

namespace {

std::string keyWithUnit(const std::string& name, const std::string& unit) {
  return unit.empty() ? name : name + "_" + unit;
}

std::string unitList(const std::string& name, Dimension d) {
  std::string s;
  for (const auto& [u, f] : unitsOf(d)) s += (s.empty() ? "" : ", ") + keyWithUnit(name, u);
  return s;
}

}  // namespace

YamlMap::YamlMap(YAML::Node node, std::string file, std::string path)
    : node_(std::move(node)), file_(std::move(file)), path_(std::move(path)) {
  if (node_ && !node_.IsNull() && !node_.IsMap())
    throw InputError(file_, path_, line(), "expected a map of keys");
}

bool YamlMap::has(const std::string& key) const {
  return node_ && node_.IsMap() && node_[key];
}

int YamlMap::lineOf(const std::string& key) const {
  if (!node_ || !node_.IsMap()) return line();
  for (const auto& kv : node_)
    if (kv.first.as<std::string>() == key) return kv.first.Mark().line + 1;
  return line();
}

InputError YamlMap::error(const std::string& key, const std::string& message) const {
  return InputError(file_, dotted(key), key.empty() ? line() : lineOf(key), message);
}

double YamlMap::toDouble(const YAML::Node& n, const std::string& key) const {
  if (!n.IsScalar()) throw error(key, "expected a number");
  try {
    const double v = n.as<double>();
    if (!std::isfinite(v)) throw error(key, "expected a finite number, got '" + n.Scalar() + "'");
    return v;
  } catch (const YAML::Exception&) {
    throw error(key, "expected a number, got '" + n.Scalar() + "'");
  }
}

void YamlMap::checkRange(double v_si, double factor, const Range& r, const std::string& key) const {
  const bool low = r.min_inclusive ? v_si < r.min : v_si <= r.min;
  if (low || v_si > r.max) {
    std::ostringstream m;
    m << "value " << v_si / factor << " is out of range: must be "
      << (r.min_inclusive ? ">= " : "> ") << r.min / factor;
    if (std::isfinite(r.max)) m << " and <= " << r.max / factor;
    throw error(key, m.str());
  }
}

std::string YamlMap::givenKey(const std::string& name, Dimension d) const {
  for (const auto& [u, f] : unitsOf(d))
    if (has(keyWithUnit(name, u))) return keyWithUnit(name, u);
  return name;
}

bool YamlMap::hasQuantity(const std::string& name, Dimension d) const {
  for (const auto& [u, f] : unitsOf(d))
    if (has(keyWithUnit(name, u))) return true;
  return false;
}

std::optional<double> YamlMap::quantity(const std::string& name, Dimension d, Range range) {
  std::optional<double> value;
  std::string found;
  for (const auto& [u, f] : unitsOf(d)) {
    const std::string key = keyWithUnit(name, u);
    if (!has(key)) continue;
    used_.insert(key);
    if (value) throw error(key, "given twice, as '" + found + "' and '" + key + "'");
    const double v = toDouble(node_[key], key) * f;
    checkRange(v, f, range, key);
    value = v;
    found = key;
  }
  if (!value && d != Dimension::kDimensionless && has(name))
    throw error(name, "a quantity needs its unit in the key: one of " + unitList(name, d));
  return value;
}

double YamlMap::quantity(const std::string& name, Dimension d, double default_si, Range range) {
  return quantity(name, d, range).value_or(default_si);
}

double YamlMap::requiredQuantity(const std::string& name, Dimension d, Range range) {
  const auto v = quantity(name, d, range);
  if (!v) throw error("", "missing '" + name + "' (as one of " + unitList(name, d) + ")");
  return *v;
}

std::optional<Vec3> YamlMap::vector(const std::string& name, Dimension d) {
  for (const auto& [u, f] : unitsOf(d)) {
    const std::string key = keyWithUnit(name, u);
    if (!has(key)) continue;
    used_.insert(key);
    const YAML::Node n = node_[key];
    if (!n.IsSequence() || n.size() != 3)
      throw error(key, "expected a list of three numbers [x, y, z]");
    return Vec3(toDouble(n[0], key), toDouble(n[1], key), toDouble(n[2], key)) * f;
  }
  if (d != Dimension::kDimensionless && has(name))
    throw error(name, "a quantity needs its unit in the key: one of " + unitList(name, d));
  return std::nullopt;
}

Vec3 YamlMap::vector(const std::string& name, Dimension d, const Vec3& default_si) {
  return vector(name, d).value_or(default_si);
}

std::optional<std::vector<double>> YamlMap::quantityList(const std::string& name, Dimension d) {
  for (const auto& [u, f] : unitsOf(d)) {
    const std::string key = keyWithUnit(name, u);
    if (!has(key)) continue;
    used_.insert(key);
    const YAML::Node n = node_[key];
    if (!n.IsSequence()) throw error(key, "expected a list of numbers");
    std::vector<double> out;
    for (const auto& item : n) out.push_back(toDouble(item, key) * f);
    return out;
  }
  if (d != Dimension::kDimensionless && has(name))
    throw error(name, "a quantity needs its unit in the key: one of " + unitList(name, d));
  return std::nullopt;
}

std::optional<std::string> YamlMap::string(const std::string& key) {
  if (!has(key)) return std::nullopt;
  used_.insert(key);
  const YAML::Node n = node_[key];
  if (!n.IsScalar()) throw error(key, "expected a text value");
  return n.Scalar();
}

std::string YamlMap::string(const std::string& key, const std::string& default_value) {
  return string(key).value_or(default_value);
}

std::string YamlMap::requiredString(const std::string& key) {
  const auto v = string(key);
  if (!v) throw error("", "missing '" + key + "'");
  return *v;
}

std::string YamlMap::choice(const std::string& key, const std::vector<std::string>& options,
                            const std::string& default_value) {
  const std::string v = string(key, default_value);
  for (const std::string& o : options)
    if (o == v) return v;
  std::string list;
  for (const std::string& o : options) list += (list.empty() ? "" : ", ") + o;
  throw error(key, "'" + v + "' is not one of: " + list);
}

bool YamlMap::boolean(const std::string& key, bool default_value) {
  if (!has(key)) return default_value;
  used_.insert(key);
  try {
    return node_[key].as<bool>();
  } catch (const YAML::Exception&) {
    throw error(key, "expected true or false");
  }
}

std::optional<double> YamlMap::number(const std::string& key, Range range) {
  if (!has(key)) return std::nullopt;
  used_.insert(key);
  const double v = toDouble(node_[key], key);
  checkRange(v, 1.0, range, key);
  return v;
}

double YamlMap::number(const std::string& key, double default_value, Range range) {
  return number(key, range).value_or(default_value);
}

long YamlMap::integer(const std::string& key, long default_value, Range range) {
  const auto v = number(key, range);
  if (!v) return default_value;
  if (std::floor(*v) != *v) throw error(key, "expected a whole number");
  return static_cast<long>(*v);
}

std::optional<YamlMap> YamlMap::map(const std::string& key) {
  if (!has(key)) return std::nullopt;
  used_.insert(key);
  const YAML::Node n = node_[key];
  if (!n.IsMap()) throw error(key, "expected a map of keys");
  return YamlMap(n, file_, dotted(key));
}

std::vector<YamlMap> YamlMap::mapList(const std::string& key) {
  std::vector<YamlMap> out;
  if (!has(key)) return out;
  used_.insert(key);
  const YAML::Node n = node_[key];
  if (!n.IsSequence()) throw error(key, "expected a list");
  for (std::size_t i = 0; i < n.size(); ++i) {
    if (!n[i].IsMap())
      throw InputError(file_, dotted(key) + "[" + std::to_string(i) + "]", n[i].Mark().line + 1,
                       "expected a map of keys");
    out.emplace_back(n[i], file_, dotted(key) + "[" + std::to_string(i) + "]");
  }
  return out;
}

std::vector<std::string> YamlMap::stringList(const std::string& key) {
  std::vector<std::string> out;
  if (!has(key)) return out;
  used_.insert(key);
  const YAML::Node n = node_[key];
  if (n.IsScalar()) return {n.Scalar()};
  if (!n.IsSequence()) throw error(key, "expected a list of names");
  for (const auto& item : n) {
    if (!item.IsScalar()) throw error(key, "expected a list of names");
    out.push_back(item.Scalar());
  }
  return out;
}

std::optional<YAML::Node> YamlMap::node(const std::string& key) {
  if (!has(key)) return std::nullopt;
  used_.insert(key);
  return node_[key];
}

void YamlMap::rejectUnknown() const {
  if (!node_ || !node_.IsMap()) return;
  for (const auto& kv : node_) {
    const std::string key = kv.first.as<std::string>();
    if (!used_.count(key))
      throw InputError(file_, dotted(key), kv.first.Mark().line + 1, "unknown key");
  }
}

}  // namespace quern::io
