// Floating 2D rectangular box (per unit span) in a still, incompressible liquid.
//
// Classical naval-architecture results (e.g. Rawson & Tupper, "Basic Ship Theory", ch. 2-4;
// Newman, "Marine Hydrodynamics", 1977, sec. 6.16 for heave added mass). The box is uniform
// (centre of gravity at mid-height), upright, and floats freely (density ratio in (0, 1)).
#pragma once

namespace particula::analytic {

struct FloatingBox {
  double width;          // B   [m]  horizontal size
  double height;         // Hb  [m]  vertical size
  double density_ratio;  // rho_b / rho_w  [-], 0 < ratio < 1
};

// Archimedes: rho_b B Hb = rho_w B d  =>  d = (rho_b/rho_w) Hb             [m]
double draft(const FloatingBox& box);

// Metacentric height GM = KB + BM - KG with KB = d/2, KG = Hb/2 and
// BM = I/V = (B^3/12)/(B d) = B^2/(12 d):
//   GM = B^2/(12 d) - (Hb - d)/2                                            [m]
// GM > 0: upright position stable for small roll.
double metacentric_height(const FloatingBox& box);

// Heave (vertical) natural period. Mass rho_w B d (Archimedes), added mass Ca rho_w B d,
// hydrostatic stiffness rho_w g B:
//   T = 2 pi sqrt(d (1 + Ca) / g)                                            [s]
// Ca [-] is the heave added-mass coefficient relative to the displaced mass; g > 0 [m/s^2].
double heave_period(const FloatingBox& box, double g, double Ca);

}  // namespace particula::analytic
