// The two jaws. The upper jaw is fixed (its frame is the world); the lower jaw is one rigid body.
#pragma once

#include <string>

namespace quern {

enum class Jaw : int { kUpper = 0, kLower = 1 };

inline const char* jawName(Jaw j) {
  return j == Jaw::kUpper ? "upper" : "lower";
}

}  // namespace quern
