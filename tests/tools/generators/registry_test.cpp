// The project's generators are known to scenarios by name once registered, and each builds its
// jaw from its shipped recipe; an unknown name is an error that lists the known ones.
#include "tools/generators/registry.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <string>

#include "engine/io/model_builder.h"
#include "tests/support/expect_error.h"

namespace quern::generators {
namespace {

using ::testing::HasSubstr;

TEST(Registry, EveryProjectGeneratorIsKnownByName) {
  registerProjectGenerators();
  EXPECT_TRUE(io::hasGenerator("goat_jaw"));
  EXPECT_TRUE(io::hasGenerator("human_jaw"));
  EXPECT_FALSE(io::hasGenerator("horse_jaw"));
}

TEST(Registry, EachGeneratorBuildsItsShippedRecipe) {
  registerProjectGenerators();
  for (const char* name : {"goat_jaw", "human_jaw"}) {
    io::GeneratorSettings g;
    g.name = name;
    g.recipe_path =
        std::string(QUERN_SOURCE_DIR) + "/assets/" +
        (std::string(name) == "goat_jaw" ? "goat/goat_jaw.yaml" : "human/human_jaw.yaml");
    g.overrides = YAML::Load("{edge_mm: 1.0}");  // coarse: this checks the wiring, not the jaw
    const PartSet set = io::runGenerator(g, "s.yaml");
    EXPECT_GE(set.parts.size(), 4u) << name;  // both jaws' teeth and joints
    EXPECT_FALSE(set.landmarks.empty()) << name;
  }
}

TEST(Registry, UnknownGeneratorListsTheKnownOnes) {
  registerProjectGenerators();
  io::GeneratorSettings g;
  g.name = "horse_jaw";
  const InputError e = testing::expectInputError([&] { io::runGenerator(g, "s.yaml"); });
  EXPECT_THAT(e.what(), HasSubstr("unknown generator 'horse_jaw'"));
  EXPECT_THAT(e.what(), HasSubstr("goat_jaw"));
  EXPECT_THAT(e.what(), HasSubstr("human_jaw"));
}

}  // namespace
}  // namespace quern::generators
