#include "engine/io/ply_header.h"

#include <algorithm>
#include <cctype>
#include <filesystem>
#include <fstream>
#include <functional>
#include <map>
#include <set>
#include <sstream>
#include <vector>

#include "engine/core/error.h"

namespace quern::io {

namespace {

int scalarBytes(const std::string& type) {
  static const std::map<std::string, int> sizes = {
      {"char", 1},  {"uchar", 1},   {"int8", 1},   {"uint8", 1},  {"short", 2}, {"ushort", 2},
      {"int16", 2}, {"uint16", 2},  {"int", 4},    {"uint", 4},   {"int32", 4}, {"uint32", 4},
      {"float", 4}, {"float32", 4}, {"double", 8}, {"float64", 8}};
  const auto it = sizes.find(type);
  return it == sizes.end() ? 0 : it->second;
}

bool isName(const std::string& s) {
  if (s.empty() || !(std::isalpha(static_cast<unsigned char>(s[0])) || s[0] == '_')) return false;
  for (char c : s)
    if (!(std::isalnum(static_cast<unsigned char>(c)) || c == '_')) return false;
  return true;
}

struct Element {
  std::string name;
  unsigned long long count = 0;
  unsigned long long min_bytes = 0;  // of one record
};

// The header's text up to end_header, and where the data begin; empty text: not a PLY file.
struct HeaderText {
  std::string text;
  std::size_t data_begin = 0;
};

HeaderText readHeader(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::string head(65536, '\0');
  in.read(head.data(), static_cast<std::streamsize>(head.size()));
  head.resize(static_cast<std::size_t>(in.gcount()));
  if (head.rfind("ply", 0) != 0) return {};
  // end_header as a line of its own: Assimp hangs on one that runs on into the data.
  const std::size_t lf = head.find("\nend_header\n"), crlf = head.find("\nend_header\r\n");
  const std::size_t end = std::min(lf, crlf);
  if (end == std::string::npos)
    throw InputError(path, "", -1, "PLY header without an end_header line in its first 64 KiB");
  for (std::size_t i = 0; i < end; ++i) {
    const unsigned char c = static_cast<unsigned char>(head[i]);
    if (c != '\n' && c != '\r' && c != '\t' && (c < 0x20 || c > 0x7e))
      throw InputError(path, "", -1,
                       "PLY header holds a byte that is not text at " + std::to_string(i));
  }
  return {head.substr(0, end), end + (end == lf ? 12 : 13)};
}

// One `property` line into the current element's least record size.
void addProperty(const std::vector<std::string>& w, bool ascii, Element& e,
                 const std::function<InputError(const std::string&)>& error) {
  const bool list = w.size() == 5 && w[1] == "list";
  if (list ? !(scalarBytes(w[2]) && scalarBytes(w[3]) && isName(w[4]))
           : !(w.size() == 3 && scalarBytes(w[1]) && isName(w[2])))
    throw error("a property is 'property <type> <name>' or 'property list <type> <type> <name>'");
  e.min_bytes += ascii ? 2 : static_cast<unsigned long long>(scalarBytes(w[list ? 2 : 1]));
}

}  // namespace

void checkPlyHeader(const std::string& path) {
  const HeaderText h = readHeader(path);
  if (h.text.empty()) return;
  std::istringstream lines(h.text);
  std::vector<Element> elements;
  std::set<std::string> names;
  bool ascii = false, format = false;
  int n = 0;
  for (std::string line; std::getline(lines, line);) {
    ++n;
    if (!line.empty() && line.back() == '\r') line.pop_back();
    auto error = [&](const std::string& what) {
      return InputError(path, "", n, "PLY header: " + what);
    };
    std::istringstream words(line);
    std::vector<std::string> w;
    for (std::string word; words >> word;) w.push_back(word);
    if (n == 1) {
      if (w != std::vector<std::string>{"ply"}) throw error("the first line must be 'ply'");
    } else if (w.empty()) {
      throw error("an empty line");
    } else if (w[0] == "comment" || w[0] == "obj_info") {
    } else if (w[0] == "format") {
      if (w.size() != 3 || w[2] != "1.0" ||
          (w[1] != "ascii" && w[1] != "binary_little_endian" && w[1] != "binary_big_endian"))
        throw error("the format is 'format ascii|binary_little_endian|binary_big_endian 1.0'");
      ascii = w[1] == "ascii", format = true;
    } else if (w[0] == "element") {
      if (w.size() != 3 || !isName(w[1]) || w[2].size() > 18 ||
          w[2].find_first_not_of("0123456789") != std::string::npos)
        throw error("an element is 'element <name> <count>'");
      if (!names.insert(w[1]).second) throw error("the element '" + w[1] + "' is declared twice");
      elements.push_back({w[1], std::stoull(w[2]), 0});
    } else if (w[0] == "property") {
      if (elements.empty()) throw error("a property before any element");
      addProperty(w, ascii, elements.back(), error);
    } else {
      throw error("unknown line '" + w[0] + "'");
    }
  }
  if (!format) throw InputError(path, "", 2, "PLY header without its format line");
  const unsigned long long size = std::filesystem::file_size(path);
  const unsigned long long data = size > h.data_begin ? size - h.data_begin : 0;
  unsigned long long need = 0;
  for (const Element& e : elements) {
    const unsigned long long per = std::max(1ULL, e.min_bytes);
    if (e.count > (data + 1) / per || need + e.count * per > data + 1)  // +1: no final newline
      throw InputError(path, "", -1,
                       "PLY header declares " + std::to_string(e.count) + " '" + e.name +
                           "' records, more than its " + std::to_string(data) +
                           " bytes of data can hold");
    need += e.count * per;
  }
}

}  // namespace quern::io
