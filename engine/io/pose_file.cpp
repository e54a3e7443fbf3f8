#include "engine/io/pose_file.h"

#include <Eigen/Geometry>
#include <cmath>

#include "engine/core/error.h"
#include "engine/io/csv_table.h"

namespace quern::io {

namespace {

// A quaternion written with 10 significant digits is unit within 1e-9; 1e-6 tells a unit
// quaternion from columns that are something else.
constexpr double kUnitTolerance = 1e-6;

Vec3 columnsMm(const CsvTable& t, const CsvTable::Row& row, const std::size_t (&c)[3]) {
  return Vec3(t.number(row, c[0]), t.number(row, c[1]), t.number(row, c[2])) * units::kMillimetre;
}

}  // namespace

RecordedMotion readPoseFile(const std::string& path, const Iso3& X_WL0) {
  const CsvTable t = readCsvTable(path, CutLastLine::kDrop);
  const std::size_t time = t.column("time_s");
  const std::size_t nc[3] = {t.column("NCx_mm"), t.column("NCy_mm"), t.column("NCz_mm")};
  const std::size_t dnc[3] = {t.column("dNCx_mm"), t.column("dNCy_mm"), t.column("dNCz_mm")};
  const std::size_t q[4] = {t.column("qw"), t.column("qx"), t.column("qy"), t.column("qz")};
  if (t.rows.empty()) throw InputError(path, "time_s", t.header_line, "the file has no poses");
  RecordedMotion motion;
  for (const CsvTable::Row& row : t.rows) {
    RecordedPose p;
    p.t_s = t.number(row, time);
    p.line = row.line;
    if (!motion.samples.empty() && p.t_s <= motion.samples.back().t_s)
      throw InputError(path, "time_s", row.line, "times must increase");
    const Eigen::Quaterniond rotation(t.number(row, q[0]), t.number(row, q[1]), t.number(row, q[2]),
                                      t.number(row, q[3]));
    if (std::abs(rotation.norm() - 1.0) > kUnitTolerance)
      throw InputError(path, "qw", row.line, "qw, qx, qy, qz is not a unit quaternion");
    const Vec3 p_NC_W = columnsMm(t, row, nc), p_NC0_W = p_NC_W - columnsMm(t, row, dnc);
    Iso3 X_rel = Iso3::Identity();
    X_rel.linear() = rotation.toRotationMatrix();
    X_rel.translation() = p_NC_W - X_rel.linear() * p_NC0_W;
    p.X_WL = X_rel * X_WL0;
    p.rotation_rad = Eigen::AngleAxisd(rotation).angle();
    p.accepted = true;
    motion.samples.push_back(p);
  }
  return motion;
}

}  // namespace quern::io
