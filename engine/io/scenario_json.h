// The effective scenario (every default resolved) as JSON, with units in the keys.
#pragma once

#include <nlohmann/json.hpp>

#include "engine/io/scenario.h"

namespace quern::io {

nlohmann::json toJson(const Scenario& scenario);

}  // namespace quern::io
