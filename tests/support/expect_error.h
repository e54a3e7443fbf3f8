// Runs a callable that must throw quern::InputError, and returns the error for inspection of its
// file, key, line and message.
#pragma once

#include <gtest/gtest.h>

#include <string>

#include "engine/core/error.h"

namespace quern::testing {

template <typename F>
InputError expectInputError(F f) {
  try {
    f();
  } catch (const InputError& e) {
    return e;
  }
  ADD_FAILURE() << "no InputError thrown";
  return InputError("no error");
}

// The error names this file, key and line, and its message holds `says` (`context`: the input,
// for the failure message).
inline void expectErrorAt(const InputError& e, const std::string& file, const std::string& key,
                          int line, const std::string& says, const std::string& context) {
  EXPECT_EQ(e.file(), file) << context;
  EXPECT_EQ(e.key(), key) << context;
  EXPECT_EQ(e.line(), line) << context;
  EXPECT_NE(std::string(e.what()).find(says), std::string::npos) << context << e.what();
}

}  // namespace quern::testing
