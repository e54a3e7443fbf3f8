#include "engine/io/scenario.h"

#include <cstdlib>
#include <filesystem>
#include <regex>

#include "engine/io/scenario_readers.h"

namespace quern::io {

namespace fs = std::filesystem;

std::string resolvePath(const std::string& text, const std::string& dir) {
  // ${VAR:-default} or ${VAR}
  static const std::regex var(R"(\$\{([A-Za-z_][A-Za-z0-9_]*)(:-([^}]*))?\})");
  std::string out;
  auto begin = std::sregex_iterator(text.begin(), text.end(), var);
  std::size_t last = 0;
  // A path that starts with a value from the environment is read as the shell that set it would
  // read it, relative to the working directory; one written in the file, relative to the file.
  bool from_environment = false;
  for (auto it = begin; it != std::sregex_iterator(); ++it) {
    const std::smatch& m = *it;
    out += text.substr(last, static_cast<std::size_t>(m.position()) - last);
    const char* env = std::getenv(m[1].str().c_str());
    if ((!env || !*env) && !m[2].matched)
      throw InputError("the environment variable " + m[1].str() + " is not set and '" + text +
                       "' gives no default (write ${" + m[1].str() + ":-default})");
    if (m.position() == 0) from_environment = env && *env;
    out += (env && *env) ? std::string(env) : m[3].str();
    last = static_cast<std::size_t>(m.position() + m.length());
  }
  out += text.substr(last);
  fs::path p(out);
  if (p.is_relative()) p = (from_environment ? fs::current_path() : fs::path(dir)) / p;
  return p.lexically_normal().string();
}

namespace {

// One reader per top-level key (engine/io/scenario_readers.h), in the order the keys are read: a
// file with several mistakes reports the first in this order. A new key adds its reader here.
void applyFile(YamlMap& root, Scenario& s, const std::string& dir) {
  root.string("base");  // consumed by loadChain
  s.name = root.string("name", s.name);
  s.description = root.string("description", s.description);
  readGeometry(root, s, dir);
  readParts(root, s, dir);
  readLowerJaw(root, s);
  readRegions(root, s);
  readContact(root, s);
  readNodes(root, s);
  readReportRegions(root, s);
  readInitialPenetration(root, s);
  readClench(root, s);
  readLoads(root, s);
  readTime(root, s);
  readPhases(root, s);
  readOutput(root, s);
  readEdits(root, s, dir);
  readMuscles(root, s, dir);
  readGroups(root, s);
  readExcitation(root, s, dir);
  readBolus(root, s);
  readBitePlate(root, s);
  readTeeth(root, s);
  readMotion(root, s, dir);
  root.rejectUnknown();
}

Scenario loadChain(const std::string& path, std::vector<std::string>& visiting) {
  const std::string file = fs::absolute(path).lexically_normal().string();
  for (const std::string& v : visiting)
    if (v == file) throw InputError(file, "base", -1, "the base chain loops back to this file");
  visiting.push_back(file);
  const YAML::Node doc = loadYamlFile(file, "scenario file");
  if (!doc.IsMap()) throw InputError(file, "", 1, "a scenario is a map of keys");
  const std::string dir = fs::path(file).parent_path().string();
  Scenario s;
  YamlMap root(doc, file);
  if (auto base = root.string("base")) {
    std::string base_path;
    try {
      base_path = resolvePath(*base, dir);
    } catch (const InputError& e) {
      throw root.error("base", e.what());
    }
    if (!fs::exists(base_path)) throw root.error("base", base_path + ": scenario file not found");
    if (fs::is_directory(base_path))
      throw root.error("base", base_path + " is a folder: expected a scenario file (YAML)");
    s = loadChain(base_path, visiting);
    s.bases.insert(s.bases.begin(), s.file);
  }
  s.file = file;
  if (s.name.empty()) s.name = fs::path(file).stem().string();
  applyFile(root, s, dir);
  if (!root.has("name") && !s.bases.empty()) s.name = fs::path(file).stem().string();
  return s;
}

}  // namespace

void applyScenarioKeys(Scenario& s, const YAML::Node& keys, const std::string& file,
                       const std::string& dir) {
  if (!keys || keys.IsNull()) return;
  const std::string chain_file = s.file;
  s.file = file;
  YamlMap root(keys, file);
  if (root.has("base"))
    throw root.error("base", "changes cannot name a base: they apply to the case");
  applyFile(root, s, dir);
  s.file = chain_file;
  resolvePairs(s);
  checkTimes(s);
}

Scenario loadScenario(const std::string& path) {
  std::vector<std::string> visiting;
  Scenario s = loadChain(path, visiting);
  resolvePairs(s);
  checkTimes(s);
  return s;
}

}  // namespace quern::io
