// Tolerance-aware matchers for vectors and scalars (GoogleMock).
#pragma once

#include <gmock/gmock.h>

#include <cmath>
#include <sstream>

#include "engine/core/types.h"

namespace quern::testing {

// |actual - expected| <= tol (Euclidean norm).
MATCHER_P2(IsNearVec, expected, tol,
           "is within " + ::testing::PrintToString(tol) + " of the expected vector") {
  const double err = (Vec3(arg) - Vec3(expected)).norm();
  if (err > tol) {
    *result_listener << "error " << err << ", expected (" << expected.transpose() << "), got ("
                     << Vec3(arg).transpose() << ")";
    return false;
  }
  return true;
}

// |actual - expected| <= rel |expected|.
MATCHER_P2(IsRelNear, expected, rel,
           "is within a relative " + ::testing::PrintToString(rel) + " of " +
               ::testing::PrintToString(expected)) {
  const double err = std::abs(double(arg) - double(expected));
  const double bound = rel * std::abs(double(expected));
  if (err > bound) {
    *result_listener << "relative error " << err / std::abs(double(expected));
    return false;
  }
  return true;
}

}  // namespace quern::testing
