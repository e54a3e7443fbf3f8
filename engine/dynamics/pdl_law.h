// Periodontal-ligament (PDL) law of one tooth: its nonlinear resistance to intrusion and tipping
// relative to the jaw bone.
//
// Material: the seed's PDL, fe-kinetics-of-chewing-cycles.txt Table 3 (first-order Ogden as
// LS-DYNA's *MAT_077, W = (mu/alpha) sum_i (lambda_i^alpha - 1), mu = 0.5e-4 MPa, alpha = 230,
// which the seed matched against Yoshida et al. for molars), taken incompressible, in a layer of
// thickness h = 250 um (the seed's 250 um offset of the teeth, section 3.1.5).
// Geometry: the root as a cylinder of length L and radius r = A / (2 pi L) in its socket, A the
// tooth's root surface area; the apex is neglected. Defaults: a lower first molar, A = 431 mm^2
// (Jepsen 1963, Acta Odontol Scand 21:35), L = 14.4 mm (Dunlap & Gher 1985, J Periodontol 56:234).
// Every lower tooth type's A and L: tooth_roots.h (Jepsen's areas, Wheeler's root lengths).
//
// Simple shear. A wall moved by u along the layer shears it by gamma = u / h. For the Ogden
// material in simple shear (stretches lambda = e^b, 1/lambda, 1 with b = asinh(gamma / 2))
//   tau(gamma) = mu sinh(alpha b) / cosh(b) = dW/dgamma,    tau ~ G gamma, G = mu alpha / 2,
// stiffening by e over every 2 h / alpha = 2.2 um of wall motion.
// Intrusion delta (along the root into the socket) shears the whole wall:
//   F(delta) = A tau(delta / h).
// Tipping theta about an axis through the middle of the root (the cylinder's centre of
// resistance), perpendicular to it: the wall at s from the middle moves by theta s. Each wall
// element resists that motion with the same law whatever its direction to the wall (compression
// of the layer taken as stiff as its shear: an isotropic approximation), so with g = theta L/(2h)
//   M(theta) = 4 pi r int_0^{L/2} s tau(theta s / h) ds = (2 A / L) (h / theta)^2 Phi(g),
//   Phi(g) = int_0^g gamma tau dgamma = 2 mu [sinh((alpha+1) b) / (alpha+1)
//                                             - sinh((alpha-1) b) / (alpha-1)],  b = asinh(g/2),
// and for small theta M = A G L^2 theta / (12 h). Intrusion and the two tipping directions are
// uncoupled (the tipping magnitude |theta| sets M, along theta); the law is odd, so extrusion is
// resisted alike.
#pragma once

#include "engine/core/types.h"
#include "engine/model/pdl_settings.h"

namespace quern {

struct PdlValue {
  double value = 0.0;  // stress (Pa), force (N) or moment (N m)
  double slope = 0.0;  // its derivative
};

PdlValue ogdenShearStress(const PdlSettings& s, double shear);
PdlValue pdlIntrusionForce(const PdlSettings& s, double intrusion_m);
PdlValue pdlTippingMoment(const PdlSettings& s, double angle_rad);

// Generalised coordinates of a tooth on its PDL: q = (intrusion, tipping about axis a, tipping
// about axis b). The PDL's generalised force on the tooth (restoring: -F, -M) and its derivative.
struct PdlForce {
  Vec3 Q = Vec3::Zero();
  Mat3 dQ_dq = Mat3::Zero();
};
PdlForce pdlGeneralisedForce(const PdlSettings& s, const Vec3& q);

}  // namespace quern
