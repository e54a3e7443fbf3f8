#include "engine/io/bite_plate_csv.h"

#include "engine/core/units.h"
#include "engine/io/csv_writer.h"

namespace quern::io {

void writeBitePlateCsv(const BuiltModel& built, const BitePlateSettings& plate,
                       const std::string& path) {
  const BitePlatePlacement& placed = built.bite_plate;
  CsvWriter csv(path,
                {"tooth", "axis_x", "axis_y", "axis_z", "gap_mm", "normal_x", "normal_y",
                 "normal_z", "thickness_mm", "opening_deg"},
                CsvMode::kWholeFile);
  for (std::size_t t = 0; t < placed.teeth.size(); ++t) {
    csv.add(placed.teeth[t]);
    for (int k = 0; k < 3; ++k) csv.add(placed.long_axes_W[t][k]);
    csv.add(placed.gaps_m[t] * units::kMmPerM);
    for (int k = 0; k < 3; ++k) csv.add(placed.normal_W[k]);
    csv.add(plate.thickness_m * units::kMmPerM).add(units::degrees(placed.opening_rad));
    csv.endRow();
  }
  csv.commit();
}

}  // namespace quern::io
