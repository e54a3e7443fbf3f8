// One error type for everything a user can get wrong: it names the file, the key and the line.
#pragma once

#include <sstream>
#include <stdexcept>
#include <string>

namespace quern {

class InputError : public std::runtime_error {
 public:
  InputError(std::string file, std::string key, int line, const std::string& message)
      : std::runtime_error(format(file, key, line, message)),
        file_(std::move(file)),
        key_(std::move(key)),
        line_(line) {}
  explicit InputError(const std::string& message) : std::runtime_error(message), line_(-1) {}

  const std::string& file() const { return file_; }
  const std::string& key() const { return key_; }
  int line() const { return line_; }

 private:
  static std::string format(const std::string& file, const std::string& key, int line,
                            const std::string& message) {
    std::ostringstream out;
    out << file;
    if (line >= 0) out << ':' << line;
    if (!key.empty()) out << (file.empty() && line < 0 ? "" : ": ") << '\'' << key << '\'';
    if (out.tellp() > 0) out << ": ";
    out << message;
    return out.str();
  }
  std::string file_;
  std::string key_;
  int line_;
};

}  // namespace quern
