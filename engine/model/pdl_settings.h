// The parameters of one tooth's periodontal ligament (dynamics/pdl_law.h has the law and the
// sources; io/tooth_pdl_defaults.h the root of each tooth type).
#pragma once

namespace quern {

struct PdlSettings {
  double ogden_mu_Pa = 50.0;       // mu_1 (unit: Pa; the seed's 0.5e-4 MPa)
  double ogden_alpha = 230.0;      // alpha_1 (unit: 1; the seed)
  double thickness_m = 250e-6;     // h (unit: m; the seed)
  double root_area_m2 = 431e-6;    // A (unit: m^2; lower first molar, Jepsen 1963)
  double root_length_m = 14.4e-3;  // L (unit: m; lower first molar, Dunlap & Gher 1985)
};

}  // namespace quern
