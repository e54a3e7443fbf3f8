// Checks that a run folder, however its run ended, holds no half-written file: CSVs end at a row
// boundary with whole rows, every VTK frame and the .pvd are whole, summary.json parses.
#pragma once

#include <gtest/gtest.h>

#include <cstdint>
#include <cstring>
#include <filesystem>
#include <nlohmann/json.hpp>
#include <string>

#include "tests/support/temp_dir.h"

namespace quern::testing {

// Every line of a CSV file has the header's number of fields (none of ours are quoted), and the
// file ends with a line break. Returns the number of data rows, -1 when it is not so.
inline long wholeCsvRows(const std::string& path) {
  const std::string text = readFile(path);
  if (text.empty() || text.back() != '\n') return -1;
  long rows = -1;
  std::size_t fields = 0, header_fields = 0;
  for (char c : text) {
    if (c == ',') ++fields;
    if (c != '\n') continue;
    if (rows < 0) header_fields = fields;
    if (fields != header_fields) return -1;
    ++rows, fields = 0;
  }
  return rows;
}

// A .vtp frame as vtk_writer writes it: the XML head, the appended blocks, one per DataArray,
// then the closing tags, nothing missing or extra. A block is a UInt64 byte count and its bytes,
// or, in a compressed file (vtk_compression.h), the UInt64 header [blocks, block size, last
// block's size, each block's compressed size] and the compressed blocks.
inline bool wholeVtp(const std::string& path) {
  const std::string text = readFile(path);
  const std::string start = "<AppendedData encoding=\"raw\">\n   _";
  const std::string end = "\n  </AppendedData>\n</VTKFile>\n";
  const std::size_t at = text.find(start);
  if (at == std::string::npos) return false;
  const bool compressed = text.find(" compressor=\"") < at;
  std::size_t arrays = 0;
  // Field data (the time, the region names) is inline; the arrays' data is appended.
  const std::string appended = "format=\"appended\"";
  for (std::size_t p = text.find(appended); p < at; p = text.find(appended, p + 1)) ++arrays;
  std::size_t pos = at + start.size();
  auto word = [&](std::uint64_t& n) {
    if (pos + sizeof n > text.size()) return false;
    std::memcpy(&n, text.data() + pos, sizeof n);
    pos += sizeof n;
    return true;
  };
  for (std::size_t k = 0; k < arrays; ++k) {
    std::uint64_t n = 0;
    if (!word(n)) return false;
    if (compressed) {
      std::uint64_t block_size = 0, last = 0, bytes = 0;
      if (!word(block_size) || !word(last) || n > text.size()) return false;
      for (std::uint64_t b = 0; b < n; ++b) {
        std::uint64_t c = 0;
        if (!word(c)) return false;
        bytes += c;
      }
      n = bytes;
    }
    if (n > text.size() - pos) return false;
    pos += n;
  }
  return text.compare(pos, std::string::npos, end) == 0;
}

// contacts.pvd is whole and lists only whole frames; every frame in the folder is whole. Returns
// the number of frames listed (-1 when something is not whole).
inline int wholeContacts(const std::string& contacts_dir) {
  namespace fs = std::filesystem;
  for (const auto& e : fs::directory_iterator(contacts_dir))
    if (e.path().extension() == ".vtp" && !wholeVtp(e.path().string())) {
      ADD_FAILURE() << e.path() << " is not whole";
      return -1;
    }
  const std::string pvd_path = contacts_dir + "/contacts.pvd";
  if (!fs::exists(pvd_path)) return 0;
  const std::string pvd = readFile(pvd_path);
  if (pvd.size() < 11 || pvd.compare(pvd.size() - 11, 11, "</VTKFile>\n") != 0) {
    ADD_FAILURE() << pvd_path << " is not whole (" << pvd.size() << " bytes)";
    return -1;
  }
  int listed = 0;
  for (std::size_t p = pvd.find("file=\""); p != std::string::npos;
       p = pvd.find("file=\"", p + 1)) {
    const std::size_t q = pvd.find('"', p + 6);
    const std::string frame = contacts_dir + "/" + pvd.substr(p + 6, q - p - 6);
    if (!fs::exists(frame)) {
      ADD_FAILURE() << pvd_path << " lists " << frame << ", which is not there";
      return -1;
    }
    ++listed;
  }
  return listed;
}

}  // namespace quern::testing
