// Makes the project's generators known to scenarios by name (`geometry: {generator: goat_jaw}`).
#pragma once

namespace quern::generators {

void registerProjectGenerators();

}  // namespace quern::generators
