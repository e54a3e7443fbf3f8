#include <cmath>
#include <cstdio>
#include <filesystem>
#include <nlohmann/json.hpp>
#include <sstream>

#include "engine/api/api_internal.h"
#include "engine/io/scenario_json.h"
#include "engine/io/yaml_fields.h"

namespace quern {

namespace {

namespace fs = std::filesystem;

// {a: {b: {c: value}}} for the key path "a.b.c".
YAML::Node nested(const std::string& key_path, const YAML::Node& value) {
  std::vector<std::string> keys;
  std::stringstream in(key_path);
  for (std::string key; std::getline(in, key, '.');) keys.push_back(key);
  if (keys.empty() || key_path.back() == '.')
    throw ScenarioError("'" + key_path + "': not a key path (keys separated by dots)", "", key_path,
                        -1);
  for (const std::string& key : keys)
    if (key.empty())
      throw ScenarioError("'" + key_path + "': an empty key in the path", "", key_path, -1);
  YAML::Node node = value;
  for (auto it = keys.rbegin(); it != keys.rend(); ++it) {
    YAML::Node map(YAML::NodeType::Map);
    map[*it] = node;
    node = map;
  }
  return node;
}

// Merges `add` into `into`: maps key by key, anything else replaced (edits appended).
void merge(YAML::Node into, const YAML::Node& add) {
  for (const auto& kv : add) {
    const std::string key = kv.first.as<std::string>();
    if (key == "edits" && into[key] && into[key].IsSequence()) {
      for (const auto& item : kv.second) into[key].push_back(item);
    } else if (kv.second.IsMap() && into[key] && into[key].IsMap()) {
      merge(into[key], kv.second);
    } else {
      into[key] = kv.second;
    }
  }
}

YAML::Node parseYaml(const std::string& text, const std::string& file, const std::string& key) {
  try {
    YAML::Node doc = YAML::Load(text);
    io::rejectDuplicateKeys(doc, file);
    return doc;
  } catch (const YAML::ParserException& e) {
    throw api::toScenarioError(
        InputError(file, key, e.mark.line + 1, "YAML syntax error: " + e.msg));
  } catch (const InputError& e) {
    throw api::toScenarioError(e);
  }
}

std::string numberText(double v) {
  char buffer[32];
  std::snprintf(buffer, sizeof buffer, "%.17g", v);  // round-trips exactly
  return buffer;
}

}  // namespace

Scenario::Scenario(std::shared_ptr<Impl> impl) : impl_(std::move(impl)) {}

Scenario::Impl& Scenario::mutableImpl() {
  if (impl_.use_count() > 1) {  // copies share their state until one changes
    auto copy = std::make_shared<Impl>(*impl_);
    copy->changes = YAML::Clone(impl_->changes);
    impl_ = copy;
  }
  return *impl_;
}

Scenario Scenario::load(const std::string& path) {
  auto impl = std::make_shared<Impl>();
  impl->scenario = api::translated([&] { return io::loadScenario(path); });
  impl->source = impl->scenario.file;
  impl->dir = fs::path(impl->source).parent_path().string();
  return Scenario(impl);
}

Scenario Scenario::fromString(const std::string& yaml, const std::string& name) {
  auto impl = std::make_shared<Impl>();
  impl->source = name;
  impl->text = yaml;
  impl->dir = fs::current_path().string();
  YAML::Node doc = parseYaml(yaml, name, "");
  if (!doc.IsMap())
    throw api::toScenarioError(InputError(name, "", 1, "a scenario is a map of keys"));
  api::translated([&] {
    io::Scenario& s = impl->scenario;
    if (doc["base"]) {
      const std::string base = io::resolvePath(doc["base"].as<std::string>(), impl->dir);
      if (!fs::exists(base))
        throw InputError(name, "base", doc["base"].Mark().line + 1,
                         base + ": scenario file not found");
      s = io::loadScenario(base);
      s.bases.insert(s.bases.begin(), s.file);
      doc.remove("base");
    }
    s.file = name;
    s.name = doc["name"] ? doc["name"].as<std::string>() : name;
    io::applyScenarioKeys(s, doc, name, impl->dir);
    return 0;
  });
  return Scenario(impl);
}

// Applies a change to a copy first, so that a change that fails leaves the scenario as it was.
void Scenario::apply(const YAML::Node& change, const std::string& where) {
  io::Scenario next = impl_->scenario;
  api::translated([&] {
    io::applyScenarioKeys(next, change, where, impl_->dir);
    return 0;
  });
  Impl& impl = mutableImpl();
  impl.scenario = std::move(next);
  merge(impl.changes, change);
}

Scenario& Scenario::setYaml(const std::string& key_path, const std::string& yaml_value) {
  const std::string where = "changes to " + impl_->source;
  const YAML::Node change = nested(key_path, parseYaml(yaml_value, where, key_path));
  apply(change, where);
  return *this;
}

Scenario& Scenario::set(const std::string& key_path, double value) {
  if (!std::isfinite(value))
    throw ScenarioError("'" + key_path + "': not a finite number", "", key_path, -1);
  return setYaml(key_path, numberText(value));
}

Scenario& Scenario::set(const std::string& key_path, const std::string& value) {
  YAML::Emitter out;
  out << YAML::DoubleQuoted << value;  // a string stays a string (not read as a number)
  return setYaml(key_path, out.c_str());
}

Scenario& Scenario::set(const std::string& key_path, const char* value) {
  return set(key_path, std::string(value));
}

Scenario& Scenario::set(const std::string& key_path, bool value) {
  return setYaml(key_path, value ? "true" : "false");
}

Scenario& Scenario::edit(const std::string& yaml_item) {
  const std::string where = "changes to " + impl_->source;
  YAML::Node edits(YAML::NodeType::Sequence);
  edits.push_back(parseYaml(yaml_item, where, "edits"));
  YAML::Node change(YAML::NodeType::Map);
  change["edits"] = edits;
  apply(change, where);
  return *this;
}

std::string Scenario::name() const {
  return impl_->scenario.name;
}
std::string Scenario::file() const {
  return impl_->source;
}

std::string Scenario::toYaml() const {
  YAML::Node doc = impl_->text.empty() ? YAML::Node(YAML::NodeType::Map) : YAML::Load(impl_->text);
  if (impl_->text.empty()) {
    doc["base"] = impl_->source;
    if (impl_->changes.size() > 0) doc["name"] = impl_->scenario.name;
  }
  merge(doc, YAML::Clone(impl_->changes));
  YAML::Emitter out;
  out << doc;
  return std::string(out.c_str()) + "\n";
}

std::string Scenario::effectiveJson() const {
  api::registerGenerators();  // the JSON shows a generator's resolved recipe
  return api::translated([&] { return io::toJson(impl_->scenario).dump(2); });
}

}  // namespace quern
