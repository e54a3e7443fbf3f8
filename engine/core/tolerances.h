// Geometric tolerances, all derived from one length scale.
//
// Penetrations in jaw contact are 10-50 um, jaw dimensions are 10-200 mm. The reference length is
// one nanometre: 1e-5 of the smallest penetration of interest, 1e-8 of a jaw. Every geometric
// tolerance is a multiple of it so that changing units or scale changes them together.
#pragma once

namespace quern::tol {

inline constexpr double kLength_m = 1e-9;                      // reference length scale
inline constexpr double kCoincident_m = kLength_m;             // two points are the same point
inline constexpr double kDegenerateEdge_m = 10.0 * kLength_m;  // shorter edges are degenerate
inline constexpr double kDegenerateArea_m2 = kDegenerateEdge_m * kDegenerateEdge_m;
// Two nodes are welded when closer than this (mesh import, vertex joining).
inline constexpr double kWeld_m = 1e3 * kLength_m;
// A force smaller than this is no force (pure-couple detection in the wrench reduction).
inline constexpr double kForce_N = 1e-12;

}  // namespace quern::tol
