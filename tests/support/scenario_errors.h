// An error table for scenario readers: each YAML text, loaded as a scenario file, is refused with
// one InputError naming that file, the key and the line (and saying `says`).
#pragma once

#include <string>
#include <vector>

#include "engine/io/scenario.h"
#include "tests/support/expect_error.h"
#include "tests/support/temp_dir.h"

namespace quern::testing {

struct ScenarioErrorCase {
  std::string yaml;
  const char* key;
  int line;
  const char* says;
};

inline void expectScenarioErrors(const std::vector<ScenarioErrorCase>& cases) {
  for (const ScenarioErrorCase& c : cases) {
    TempDir dir;
    const std::string file = dir.write("bad.yaml", c.yaml);
    const InputError e = expectInputError([&] { io::loadScenario(file); });
    expectErrorAt(e, file, c.key, c.line, c.says, c.yaml);
  }
}

}  // namespace quern::testing
