// Free fall in vacuum, and simple estimates for a rigid body sinking in a still liquid.
// Coordinates: y upward, g > 0 is the magnitude of gravity (acting in -y).
#pragma once

namespace particula::analytic {

// Uniformly accelerated motion (Galileo):  y(t) = y0 + v0 t - g t^2 / 2        [m]
double free_fall_position(double y0, double v0, double g, double t);

//                                          v(t) = v0 - g t                        [m/s]
double free_fall_velocity(double v0, double g, double t);

// Initial downward acceleration of a body released from rest in a liquid, with buoyancy
// and added mass but no drag yet: (m + Ca rho V) a0 = (rho_s - rho) V g, so
//   a0 / g = (s - 1) / (s + Ca),   s = rho_s / rho                               [-]
// Ca [-] is the added-mass coefficient (1 for a circular cylinder in 2D; Newman 1977, sec. 4.15).
double sinking_initial_acceleration_ratio(double s, double Ca);

// Terminal sinking speed from the balance of net weight and quadratic drag, per unit span:
//   (s - 1) rho g A = 1/2 rho Cd D U_t^2   =>   U_t = sqrt(2 (s - 1) g a / Cd)    [m/s]
// where a = A / D is the cross-section area over the frontal width D (for a square cylinder of
// side L, a = L; for a circular cylinder of radius R, a = pi R / 2). Requires s >= 1, Cd > 0.
double sinking_terminal_speed(double s, double g, double a, double Cd);

}  // namespace particula::analytic
