#include "engine/io/landmark_trajectory_file.h"

#include <charconv>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <optional>
#include <sstream>

#include "engine/core/error.h"
#include "engine/core/units.h"
#include "engine/io/yaml_fields.h"

namespace quern::io {

namespace {

std::vector<std::string> splitFields(const std::string& line, bool csv) {
  std::vector<std::string> fields;
  if (csv) {
    std::stringstream in(line);
    for (std::string f; std::getline(in, f, ',');) fields.push_back(f);
    if (!line.empty() && line.back() == ',') fields.emplace_back();
  } else {
    std::istringstream in(line);
    for (std::string f; in >> f;) fields.push_back(f);
  }
  for (std::string& f : fields) {
    const auto b = f.find_first_not_of(" \t\r"), e = f.find_last_not_of(" \t\r");
    f = b == std::string::npos ? "" : f.substr(b, e - b + 1);
  }
  return fields;
}

// The factor into SI of a column's unit suffix, from the scenario keys' table (unitsOf), or 0
// when it has none of the dimension's.
double unitFactor(const std::string& column, Dimension d) {
  const auto cut = column.rfind('_');
  const std::string unit = cut == std::string::npos ? "" : column.substr(cut + 1);
  for (const auto& [suffix, factor] : unitsOf(d))
    if (suffix == unit) return factor;
  return 0.0;
}

std::string unitList(Dimension d) {
  std::string s;
  for (const auto& [suffix, factor] : unitsOf(d)) s += (s.empty() ? "" : ", ") + suffix;
  return s;
}

struct Columns {
  bool csv = false;
  std::vector<std::string> names;
  std::vector<double> factor;  // into SI, per column
};

Columns readHeader(const std::string& file, const std::string& line, int line_no,
                   LandmarkTrajectory& out) {
  Columns c;
  c.csv = line.find(',') != std::string::npos;
  c.names = splitFields(line, c.csv);
  // A line of other whitespace (a form feed, say) is not skipped as blank but splits to nothing.
  if (c.names.empty()) throw InputError(file, "header", line_no, "the header line names no column");
  const std::string& t = c.names.front();
  if ((t.rfind("t_", 0) != 0 && t.rfind("time_", 0) != 0) || unitFactor(t, Dimension::kTime) == 0)
    throw InputError(
        file, t, line_no,
        "the first column is the time, named t_<unit> (" + unitList(Dimension::kTime) + ")");
  c.factor.push_back(unitFactor(t, Dimension::kTime));
  if (c.names.size() < 10 || (c.names.size() - 1) % 3 != 0)
    throw InputError(file, "header", line_no,
                     "expected the time and three columns (x, y, z) per landmark, three landmarks "
                     "or more; found " +
                         std::to_string(c.names.size()) + " columns");
  for (std::size_t i = 1; i < c.names.size(); i += 3) {
    const std::string& first = c.names[i];
    const auto cut = first.rfind("_x_");
    const std::string landmark = cut == std::string::npos ? "" : first.substr(0, cut);
    for (int a = 0; a < 3; ++a) {
      const std::string& name = c.names[i + a];
      const std::string stem = landmark + "_" + "xyz"[a] + "_";
      if (landmark.empty() || name.rfind(stem, 0) != 0)
        throw InputError(file, name, line_no,
                         "expected the column " + (landmark.empty() ? "<landmark>" : landmark) +
                             "_" + "xyz"[a] + "_<unit> (x, y, z of one landmark in a row)");
      const double f = unitFactor(name, Dimension::kLength);
      if (f == 0)
        throw InputError(file, name, line_no,
                         "the unit must be one of " + unitList(Dimension::kLength));
      c.factor.push_back(f);
    }
    out.names.push_back(landmark);
  }
  return c;
}

double parseNumber(const std::string& file, const std::string& column, int line_no,
                   const std::string& text) {
  double v = 0;
  const char* end = text.data() + text.size();
  const auto [ptr, ec] = std::from_chars(text.data(), end, v);
  if (text.empty() || ec != std::errc() || ptr != end || !std::isfinite(v))
    throw InputError(file, column, line_no, "not a finite number: '" + text + "'");
  return v;
}

}  // namespace

LandmarkTrajectory readLandmarkTrajectory(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw InputError(path, "", -1, "cannot read this file");
  LandmarkTrajectory out;
  out.file = path;
  std::optional<Columns> columns;
  int line_no = 0;
  for (std::string line; std::getline(in, line);) {
    ++line_no;
    if (!line.empty() && line.back() == '\r') line.pop_back();
    if (line.find_first_not_of(" \t") == std::string::npos ||
        line[line.find_first_not_of(" \t")] == '#')
      continue;
    if (!columns) {
      columns = readHeader(path, line, line_no, out);
      continue;
    }
    const std::vector<std::string> f = splitFields(line, columns->csv);
    if (f.size() != columns->names.size())
      throw InputError(path, f.size() < columns->names.size() ? columns->names[f.size()] : "row",
                       line_no,
                       "expected " + std::to_string(columns->names.size()) + " values, found " +
                           std::to_string(f.size()));
    const double t = columns->factor[0] * parseNumber(path, columns->names[0], line_no, f[0]);
    if (!out.t_s.empty() && !(t > out.t_s.back()))
      throw InputError(path, columns->names[0], line_no, "times must increase");
    out.t_s.push_back(t);
    out.line.push_back(line_no);
    for (std::size_t i = 1; i < f.size(); i += 3) {
      Vec3 p;
      for (int a = 0; a < 3; ++a)
        p[a] = columns->factor[i + a] * parseNumber(path, columns->names[i + a], line_no, f[i + a]);
      out.p_R.push_back(p);
    }
  }
  if (!columns) throw InputError(path, "header", line_no, "no header line naming the columns");
  if (out.t_s.empty()) throw InputError(path, "", line_no, "no samples");
  return out;
}

void writeLandmarkTrajectory(const std::string& path, const LandmarkTrajectory& trajectory,
                             const std::vector<std::string>& comments) {
  std::ofstream out(path);
  if (!out) throw InputError(path, "", -1, "cannot write this file");
  for (const std::string& c : comments) out << "# " << c << '\n';
  out << "t_s";
  for (const std::string& n : trajectory.names)
    out << ',' << n << "_x_mm," << n << "_y_mm," << n << "_z_mm";
  out << '\n';
  char buffer[48];
  for (std::size_t k = 0; k < trajectory.samples(); ++k) {
    std::snprintf(buffer, sizeof buffer, "%.4f", trajectory.t_s[k]);
    out << buffer;
    for (const Vec3& p : trajectory.sample(k))
      for (int a = 0; a < 3; ++a) {
        // Rounded first, so that a value just below zero prints as 0, not -0.0000.
        const double mm = std::round(p[a] / units::kMillimetre * 1e4) / 1e4;
        std::snprintf(buffer, sizeof buffer, ",%.4f", mm == 0.0 ? 0.0 : mm);
        out << buffer;
      }
    out << '\n';
  }
  if (!out) throw InputError(path, "", -1, "could not write all of this file");
}

}  // namespace quern::io
