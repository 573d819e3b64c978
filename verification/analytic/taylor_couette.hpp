// Start-up (spin-up) circular Couette flow between two coaxial cylinders.
//
// Fluid at rest for t < 0; at t = 0 the inner cylinder (radius R1) starts rotating at Omega1 and the
// outer one (radius R2) at Omega2. The azimuthal velocity v(r, t) solves
//   dv/dt = nu (v'' + v'/r - v/r^2),   v(R1) = Omega1 R1,  v(R2) = Omega2 R2,  v(r, 0) = 0.
// Separation of variables (a Sturm-Liouville problem with weight r; the steady part is the classical
// circular Couette flow, e.g. Batchelor, "An Introduction to Fluid Dynamics", 1967; the transient is
// the Bessel cross-product expansion of the hollow cylinder, as in Carslaw & Jaeger, "Conduction of
// Heat in Solids", 1959) gives
//   v(r, t) = A r + B/r + sum_{n=1..N} c_n phi_1(lambda_n r) exp(-nu lambda_n^2 t)
//   phi_k(lambda r) = J_k(lambda r) Y_1(lambda R1) - J_1(lambda R1) Y_k(lambda r)
// with lambda_n the positive roots of phi_1(lambda R2) = 0. Limache & Rojas-Fredini derive such
// Taylor-Couette solutions to evaluate weakly-compressible SPH ("Evaluation of weakly compressible
// SPH variants using derived analytical solutions of Taylor-Couette flows", Comput. Mech., submitted
// 2012); reference/taylor_couette/*.csv tabulate this series (tested in test_taylor_couette.cpp).
#pragma once

#include <cstddef>
#include <span>
#include <vector>

namespace particula::analytic {

class TaylorCouette {
 public:
  static constexpr int default_terms = 400;

  // R1 < R2 [m], Omega1, Omega2 [rad/s], nu [m^2/s] kinematic viscosity, n_terms >= 1.
  // Finds the first n_terms eigenvalues and series coefficients once, here.
  TaylorCouette(double R1, double R2, double Omega1, double Omega2, double nu,
                int n_terms = default_terms);

  [[nodiscard]] double R1() const { return R1_; }
  [[nodiscard]] double R2() const { return R2_; }
  [[nodiscard]] double Omega1() const { return Omega1_; }
  [[nodiscard]] double Omega2() const { return Omega2_; }
  [[nodiscard]] double nu() const { return nu_; }
  [[nodiscard]] int n_terms() const { return static_cast<int>(lambda_.size()); }

  // Steady circular Couette flow v = A r + B/r:
  //   A = (Omega2 R2^2 - Omega1 R1^2) / (R2^2 - R1^2)                      [1/s]
  //   B = (Omega1 - Omega2) R1^2 R2^2 / (R2^2 - R1^2)                      [m^2/s]
  [[nodiscard]] double A() const { return A_; }
  [[nodiscard]] double B() const { return B_; }

  // lambda_n [1/m] and c_n [m/s] for n = 1..N, stored at index n-1, increasing lambda.
  [[nodiscard]] std::span<const double> eigenvalues() const { return lambda_; }
  [[nodiscard]] std::span<const double> coefficients() const { return c_; }

  // Eigenvalue condition F(lambda) = J1(lambda R2) Y1(lambda R1) - J1(lambda R1) Y1(lambda R2).
  [[nodiscard]] double eigen_condition(double lambda) const;

  // Viscous time: t = tau (R2 - R1)^2 / nu                               [s]
  [[nodiscard]] double time_from_tau(double tau) const;

  // v_s(r) = A r + B/r                                                     [m/s]
  [[nodiscard]] double steady_velocity(double r) const;

  // v(r, t) from the N-term series, R1 <= r <= R2, t >= 0                  [m/s]
  // The omitted terms n > N are of relative size ~exp(-nu lambda_N^2 t) (< 1e-16 once
  // tau > 37/(lambda_N d)^2, i.e. tau > 2.4e-5 for N = 400). At t = 0 the partial sum converges
  // only like 1/N, with Gibbs oscillations at the walls.
  [[nodiscard]] double velocity(double r, double t) const;

  // tau_rtheta(r, t) = mu r d(v/r)/dr (mu [Pa s] dynamic viscosity), t > 0  [Pa]
  //   = mu [ -2B/r^2 + sum c_n (lambda_n phi_0(lambda_n r) - 2 phi_1(lambda_n r)/r) e^{-nu lambda_n^2 t} ]
  // using Z_1'(x) = Z_0(x) - Z_1(x)/x (Abramowitz & Stegun 9.1.27). Singular at t = 0.
  [[nodiscard]] double shear_stress(double r, double t, double mu) const;

  // tau_rtheta(R1, t); there phi_1 = 0, so only the lambda phi_0 terms remain.   [Pa]
  [[nodiscard]] double inner_wall_shear_stress(double t, double mu) const;

  // Torque per unit length on the inner wall M = 2 pi R1^2 tau_rtheta(R1, t)     [N m / m]
  [[nodiscard]] double inner_wall_torque_per_length(double t, double mu) const;

  // Steady torque magnitude per unit length |M| = 4 pi mu |B| (same on both walls) [N m / m]
  [[nodiscard]] double steady_torque_magnitude(double mu) const;

 private:
  // phi_k(lambda_n r) for the stored eigenvalue index i, k = 0 or 1.
  [[nodiscard]] double phi(int k, std::size_t i, double r) const;

  double R1_, R2_, Omega1_, Omega2_, nu_;
  double A_, B_;
  std::vector<double> lambda_;     // lambda_n
  std::vector<double> c_;          // c_n
  std::vector<double> J1_at_R1_;   // J1(lambda_n R1), cached for phi_k
  std::vector<double> Y1_at_R1_;   // Y1(lambda_n R1), cached for phi_k
};

}  // namespace particula::analytic
