// Unit tests of engine/io/scenario_bite_plate.cpp: the `bite_plate` key read into SI settings, a
// derived file changing one key, and errors that name the file, the key and the line.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "engine/io/scenario.h"
#include "tests/support/expect_error.h"
#include "tests/support/scenario_errors.h"
#include "tests/support/temp_dir.h"

namespace quern::io {
namespace {

using testing::expectScenarioErrors;

using quern::testing::expectErrorAt;
using quern::testing::expectInputError;
using quern::testing::TempDir;

const char* kPlate = R"(bite_plate:
  thickness_mm: 5
  orientation: incisor_axis
  teeth: [31, 41]
  left_condyle_mm: [50, 30, 80]
  right_condyle_mm: [-50, 30, 80]
  incisor_point_mm: [0, -47, 42]
  margin_mm: 0.5
)";

TEST(ScenarioBitePlate, KeysAreReadInSi) {
  TempDir dir;
  const BitePlateSettings b = loadScenario(dir.write("a.yaml", kPlate)).bite_plate;
  ASSERT_TRUE(b.present);
  EXPECT_DOUBLE_EQ(b.thickness_m, 5e-3);
  EXPECT_EQ(b.orientation, BitePlateSettings::Orientation::kIncisorAxis);
  EXPECT_EQ(b.teeth, (std::vector<std::string>{"T31", "T41"}));
  EXPECT_DOUBLE_EQ(b.p_left_condyle_W.x(), 0.05);
  EXPECT_DOUBLE_EQ(b.p_right_condyle_W.x(), -0.05);
  EXPECT_DOUBLE_EQ(b.p_incisor_W.y(), -0.047);
  EXPECT_DOUBLE_EQ(b.margin_m, 5e-4);
}

TEST(ScenarioBitePlate, ADerivedFileChangesOneKey) {
  TempDir dir;
  dir.write("a.yaml", kPlate);
  const BitePlateSettings b =
      loadScenario(dir.write("b.yaml", "base: a.yaml\nbite_plate: {thickness_mm: 2.3}\n"))
          .bite_plate;
  EXPECT_DOUBLE_EQ(b.thickness_m, 2.3e-3);
  EXPECT_EQ(b.orientation, BitePlateSettings::Orientation::kIncisorAxis);  // kept
  EXPECT_DOUBLE_EQ(b.p_left_condyle_W.x(), 0.05);                          // kept
}

TEST(ScenarioBitePlate, MistakesAreNamedAtTheirKeyAndLine) {
  const std::string hinge =
      "  left_condyle_mm: [50, 30, 80]\n  right_condyle_mm: [-50, 30, 80]\n"
      "  incisor_point_mm: [0, -47, 42]\n";
  expectScenarioErrors({
      {"bite_plate:\n  thickness_mm: 3\n", "bite_plate.left_condyle_mm", 2, "missing"},
      {"bite_plate:\n  orientation: sideways\n" + hinge, "bite_plate.orientation", 2, "vertical"},
      {"bite_plate:\n  teeth: [11, 21]\n" + hinge, "bite_plate.teeth", 2, "lower FDI"},
      {"bite_plate:\n  thickness_mm: -1\n" + hinge, "bite_plate.thickness_mm", 2, ""},
  });
}

}  // namespace
}  // namespace quern::io
