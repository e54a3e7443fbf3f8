// FDI (ISO 3950) two-digit tooth numbers from the teeth's places in the arch.
//
// The first digit is the quadrant: 1 upper right, 2 upper left, 3 lower left, 4 lower right (the
// subject's sides). The second counts from the midline: 1 central incisor, 2 lateral incisor,
// 3 canine, 4-5 premolars, 6-8 molars. A tooth's side is that of its centroid about the
// mid-sagittal plane, which passes midway between the two most anterior teeth (the central
// incisors); within a quadrant the teeth are counted in order of decreasing anterior coordinate,
// which along a parabolic arch is the order of distance from the midline.
#pragma once

#include <vector>

#include "engine/core/jaw.h"
#include "engine/core/types.h"

namespace quern {

std::vector<int> numberTeethFdi(const std::vector<Vec3>& centroids_W, Jaw jaw, const Vec3& left_W,
                                const Vec3& anterior_W);

}  // namespace quern
