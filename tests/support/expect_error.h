// Runs a callable that must throw quern::InputError, and returns the error for inspection of its
// file, key, line and message.
#pragma once

#include <gtest/gtest.h>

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

}  // namespace quern::testing
