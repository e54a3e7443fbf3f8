// The bite-plate stages of buildModel (bite_plate_settings.h; the method of
// individualized-masticatory-system-bite-plate.txt, "Bite force analysis with orthodontic bite
// plate"):
//
// 1. The jaw, where the initial overlap left it (intercuspal, just apart), turns about the hinge
//    through the two condylar points by the TMJ joint's opening DOF Rx (motion/tmj_joint.h) until
//    the incisor point has dropped along the vertical by the plate's thickness: the seed opens
//    its mandible "according to the opening movement data" at openings equal to the thicknesses;
//    up to about 20 mm of opening is mostly rotation about the condyles, so at 2.3 to 6.3 mm
//    (4 degrees at most on F1) the hinge alone is the opening motion.
// 2. The plate: a box fixed to the upper jaw, its lower face on the highest point of the plate's
//    teeth along its normal, the thickness above it, reaching `margin` past the teeth sideways.
//    The normal is the vertical or the teeth's mean long axis (geometry/long_axis.h).
// The pair is assembled with the box far away (so the initial-overlap search ignores it); the
// box is put in place once the jaw is opened, with the same triangulation.
#pragma once

#include "engine/io/model_builder.h"

namespace quern::io {

void addBitePlatePart(const Scenario& s, PartSet& parts);
PairSettings bitePlatePair(const Scenario& s);
// Records the closed start pose; with a plate, opens the jaw and places the plate.
void openToBitePlate(const Scenario& s, BuiltModel& out);

}  // namespace quern::io
