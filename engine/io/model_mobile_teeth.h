// The scenario's mobile teeth in the model (dynamics/mobile_tooth.h): which lower teeth move on
// their PDL, and each one's root axis, centre of resistance and PDL (mobile_tooth_model.h).
#pragma once

#include <string>
#include <vector>

#include "engine/geometry/part.h"
#include "engine/io/scenario.h"
#include "engine/model/model.h"

namespace quern::io {

// The labels (T46, ...) of the lower teeth that move, in FDI order. A tooth listed but absent, or
// carrying an implant, is an InputError at teeth.mobile; `all` leaves implants out (with a note
// in `warnings`).
std::vector<std::string> mobileToothLabels(const Scenario& s, const PartSet& parts,
                                           std::vector<std::string>& warnings);

// The tooth `label`'s model, its surface `surface`, from its crown (parts, world frame) with the
// lower jaw's body frame at X_LW.
MobileToothModel mobileToothModel(const Scenario& s, const PartSet& parts, const std::string& label,
                                  int surface, const Iso3& X_LW);

}  // namespace quern::io
