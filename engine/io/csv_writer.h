// A CSV file written row by row and flushed at every output step, so that what was written
// survives an interrupted run. Numbers use one fixed format, so equal runs give equal bytes.
#pragma once

#include <fstream>
#include <optional>
#include <string>
#include <vector>

namespace quern::io {

class CsvWriter {
 public:
  CsvWriter(const std::string& path, const std::vector<std::string>& columns);
  CsvWriter& add(double v);
  CsvWriter& add(std::optional<double> v);  // empty field when absent
  CsvWriter& add(long v);
  CsvWriter& add(int v) { return add(static_cast<long>(v)); }
  CsvWriter& add(const std::string& v);
  void endRow();
  void flush() { out_.flush(); }
  const std::string& path() const { return path_; }

 private:
  void separator();
  std::string path_;
  std::ofstream out_;
  std::size_t columns_;
  std::size_t in_row_ = 0;
};

std::string formatNumber(double v);

}  // namespace quern::io
