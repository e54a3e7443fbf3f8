#include "engine/io/csv_writer.h"

#include <cmath>
#include <cstdio>

#include "engine/core/error.h"

namespace quern::io {

std::string formatNumber(double v) {
  char buffer[32];
  // 10 significant digits: far below the physics' resolution, and stable across runs.
  if (std::isnan(v)) return "nan";  // one spelling whatever the sign bit
  std::snprintf(buffer, sizeof buffer, "%.10g", v == 0.0 ? 0.0 : v);
  return buffer;
}

CsvWriter::CsvWriter(const std::string& path, const std::vector<std::string>& columns)
    : path_(path), out_(path), columns_(columns.size()) {
  if (!out_) throw InputError(path, "", -1, "cannot write this file");
  for (std::size_t i = 0; i < columns.size(); ++i) out_ << (i ? "," : "") << columns[i];
  out_ << '\n';
}

void CsvWriter::separator() {
  if (in_row_++) out_ << ',';
}

CsvWriter& CsvWriter::add(double v) {
  separator();
  out_ << formatNumber(v);
  return *this;
}

CsvWriter& CsvWriter::add(std::optional<double> v) {
  separator();
  if (v) out_ << formatNumber(*v);
  return *this;
}

CsvWriter& CsvWriter::add(long v) {
  separator();
  out_ << v;
  return *this;
}

CsvWriter& CsvWriter::add(const std::string& v) {
  separator();
  // RFC 4180: a field with a comma, quote or line break is quoted, its quotes doubled.
  if (v.find_first_of(",\"\n\r") == std::string::npos) {
    out_ << v;
    return *this;
  }
  out_ << '"';
  for (char c : v) out_ << (c == '"' ? "\"\"" : std::string(1, c));
  out_ << '"';
  return *this;
}

void CsvWriter::endRow() {
  if (in_row_ != columns_)
    throw std::logic_error(path_ + ": row has " + std::to_string(in_row_) + " fields, header has " +
                           std::to_string(columns_));
  out_ << '\n';
  in_row_ = 0;
}

}  // namespace quern::io
