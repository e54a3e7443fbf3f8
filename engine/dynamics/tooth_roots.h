// A lower tooth's root by tooth type: the PDL's area A and the root's length L (pdl_law.h).
//
//   position (FDI x1..x8)     A (mm^2)   L (mm)
//   1 central incisor           154       12.5
//   2 lateral incisor           168       14.0
//   3 canine                    268       16.0
//   4 first premolar            180       14.0
//   5 second premolar           207       14.5
//   6 first molar               431       14.4
//   7 second molar              426       13.0
//   8 third molar               426       11.0
// Areas: Jepsen 1963 (Acta Odontol Scand 21:35), mandibular teeth; it has no third molars, which
// take the second's. Lengths: Ash & Nelson, Wheeler's Dental Anatomy (8th ed.), the mandibular
// teeth's mean root lengths; the first molar's is Dunlap & Gher 1985 (J Periodontol 56:234), as
// the PDL defaults are (pdl_settings.h).
#pragma once

#include "engine/model/pdl_settings.h"

namespace quern {

// The PDL of lower tooth `fdi` (31-38, 41-48): `base`'s material and thickness, with the root of
// its type. Other numbers keep base's root.
PdlSettings lowerToothPdl(int fdi, const PdlSettings& base = {});

}  // namespace quern
