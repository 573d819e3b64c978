#include "analytic/taylor_couette.hpp"

#include <gsl/gsl_errno.h>
#include <gsl/gsl_roots.h>
#include <gsl/gsl_sf_bessel.h>

#include <cmath>
#include <limits>
#include <memory>
#include <numbers>
#include <stdexcept>
#include <string>

namespace particula::analytic {

namespace {

using std::numbers::pi;

// GSL's J1 underflows below ~2 sqrt(DBL_MIN) and Y0/Y1 overflow near 0; past ~1e12 the rounding of
// the argument alone (ulp ~1e-4) spoils the phase of the oscillation for any reference use. Arguments are checked here so that
// GSL never reaches its error handler (which aborts by default); a failure becomes an exception.
constexpr double kMinArgument = 1e-150;
constexpr double kMaxArgument = 1e12;

double bessel(int (*fn)(double, gsl_sf_result*), double x, const char* name) {
  if (!(x >= kMinArgument && x <= kMaxArgument))
    throw std::domain_error(std::string("TaylorCouette: ") + name + " argument out of range: " +
                            std::to_string(x));
  gsl_sf_result result;
  const int status = fn(x, &result);
  if (status != GSL_SUCCESS)
    throw std::runtime_error(std::string("TaylorCouette: ") + name + ": " + gsl_strerror(status));
  return result.val;
}

double J0(double x) { return bessel(gsl_sf_bessel_J0_e, x, "J0"); }
double J1(double x) { return bessel(gsl_sf_bessel_J1_e, x, "J1"); }
double Y0(double x) { return bessel(gsl_sf_bessel_Y0_e, x, "Y0"); }
double Y1(double x) { return bessel(gsl_sf_bessel_Y1_e, x, "Y1"); }

struct Radii {
  double R1, R2;
};

// F(lambda) = J1(lambda R2) Y1(lambda R1) - J1(lambda R1) Y1(lambda R2), i.e. phi_1(lambda R2).
double eigen_function(double lambda, void* params) {
  const auto& g = *static_cast<const Radii*>(params);
  return J1(lambda * g.R2) * Y1(lambda * g.R1) - J1(lambda * g.R1) * Y1(lambda * g.R2);
}

struct SolverDeleter {
  void operator()(gsl_root_fsolver* s) const { gsl_root_fsolver_free(s); }
};

// Brent's method on a bracket [lo, hi] with F(lo) F(hi) < 0, to a few ulps.
double refine_root(gsl_root_fsolver* solver, gsl_function& F, double lo, double hi) {
  gsl_root_fsolver_set(solver, &F, lo, hi);
  for (int iter = 0; iter < 200; ++iter) {
    gsl_root_fsolver_iterate(solver);
    lo = gsl_root_fsolver_x_lower(solver);
    hi = gsl_root_fsolver_x_upper(solver);
    if (gsl_root_test_interval(lo, hi, 0.0, 4.0 * std::numeric_limits<double>::epsilon()) ==
        GSL_SUCCESS)
      return gsl_root_fsolver_root(solver);
  }
  throw std::runtime_error("TaylorCouette: Brent iteration did not converge");
}

// The first n roots of F, in order, each exactly once. The roots are simple and their spacing
// tends to pi/(R2 - R1) (lambda_n (R2 - R1) -> n pi); a scan with 16 steps per pi/(R2 - R1)
// therefore brackets each root alone. The spacing check at the end guards that assumption.
std::vector<double> find_eigenvalues(double R1, double R2, int n) {
  Radii radii{R1, R2};
  gsl_function F{&eigen_function, &radii};
  std::unique_ptr<gsl_root_fsolver, SolverDeleter> solver(
      gsl_root_fsolver_alloc(gsl_root_fsolver_brent));
  if (!solver) throw std::bad_alloc();

  const double spacing = pi / (R2 - R1);
  const double step = spacing / 16.0;
  std::vector<double> roots;
  roots.reserve(static_cast<std::size_t>(n));
  // F(0+) = -(R2/R1 - R1/R2)/pi != 0, so lambda -> 0 is not a root; start a quarter step in.
  double lo = 0.25 * step;
  double f_lo = eigen_function(lo, &radii);
  while (static_cast<int>(roots.size()) < n) {
    const double hi = lo + step;
    const double f_hi = eigen_function(hi, &radii);
    if (f_hi == 0.0) {  // landed exactly on a root: take it, restart half a step beyond
      roots.push_back(hi);
      lo = hi + 0.5 * step;
      f_lo = eigen_function(lo, &radii);
      continue;
    }
    if ((f_lo < 0.0) != (f_hi < 0.0)) roots.push_back(refine_root(solver.get(), F, lo, hi));
    lo = hi;
    f_lo = f_hi;
  }
  for (std::size_t i = 1; i < roots.size(); ++i) {
    const double gap = (roots[i] - roots[i - 1]) / spacing;
    if (!(gap > 0.5 && gap < 1.5))
      throw std::logic_error("TaylorCouette: eigenvalue scan found an irregular root spacing");
  }
  return roots;
}

}  // namespace

TaylorCouette::TaylorCouette(double R1, double R2, double Omega1, double Omega2, double nu,
                             int n_terms)
    : R1_(R1), R2_(R2), Omega1_(Omega1), Omega2_(Omega2), nu_(nu) {
  if (!(R1 > 0.0) || !(R2 > R1) || !std::isfinite(R2))
    throw std::invalid_argument("TaylorCouette: need 0 < R1 < R2");
  if (!(nu > 0.0)) throw std::invalid_argument("TaylorCouette: nu must be positive");
  if (!std::isfinite(Omega1) || !std::isfinite(Omega2))
    throw std::invalid_argument("TaylorCouette: Omega1, Omega2 must be finite");
  if (n_terms < 1) throw std::invalid_argument("TaylorCouette: n_terms must be >= 1");

  // Steady circular Couette flow: v = A r + B/r with v(R1) = Omega1 R1, v(R2) = Omega2 R2.
  const double R1s = R1 * R1, R2s = R2 * R2;
  A_ = (Omega2 * R2s - Omega1 * R1s) / (R2s - R1s);
  B_ = (Omega1 - Omega2) * R1s * R2s / (R2s - R1s);

  lambda_ = find_eigenvalues(R1, R2, n_terms);
  const auto n = lambda_.size();
  c_.resize(n);
  J1_at_R1_.resize(n);
  Y1_at_R1_.resize(n);
  for (std::size_t i = 0; i < n; ++i) {
    const double lam = lambda_[i];
    J1_at_R1_[i] = J1(lam * R1);
    Y1_at_R1_[i] = Y1(lam * R1);
    // Projection of the initial defect -(A r + B/r) on phi_1 with weight r. With
    // int r^2 phi_1 dr = r^2 phi_2/lambda, int phi_1 dr = -phi_0/lambda, phi_2 = -phi_0 where
    // phi_1 = 0, and the norm int r phi_1^2 dr = [r^2 phi_0^2 / 2] (phi_1 vanishing at both walls):
    //   c_n = (2/lambda) [R2^2 Omega2 phi_0(R2) - R1^2 Omega1 phi_0(R1)]
    //                    / [R2^2 phi_0(R2)^2 - R1^2 phi_0(R1)^2]
    const double p0_R1 = phi(0, i, R1);
    const double p0_R2 = phi(0, i, R2);
    c_[i] = (2.0 / lam) * (R2s * Omega2 * p0_R2 - R1s * Omega1 * p0_R1) /
            (R2s * p0_R2 * p0_R2 - R1s * p0_R1 * p0_R1);
  }
}

double TaylorCouette::phi(int k, std::size_t i, double r) const {
  const double x = lambda_[i] * r;
  return k == 0 ? J0(x) * Y1_at_R1_[i] - J1_at_R1_[i] * Y0(x)
                : J1(x) * Y1_at_R1_[i] - J1_at_R1_[i] * Y1(x);
}

double TaylorCouette::eigen_condition(double lambda) const {
  Radii radii{R1_, R2_};
  return eigen_function(lambda, &radii);
}

double TaylorCouette::time_from_tau(double tau) const {
  return tau * (R2_ - R1_) * (R2_ - R1_) / nu_;
}

double TaylorCouette::steady_velocity(double r) const {
  return A_ * r + B_ / r;
}

namespace {
// Terms are summed while nu lambda_n^2 t <= 50. Later terms (larger lambda) are below e^-50 = 2e-22
// of their t = 0 size, which is at most O(wall speed): far under the ~1e-16 relative round-off that
// the cancelling O(1) terms leave anyway. This makes late-time evaluations cost a few terms.
constexpr double kDecayCutoff = 50.0;

void require_radius(double r, double R1, double R2) {
  if (!(r >= R1 && r <= R2)) throw std::domain_error("TaylorCouette: r outside [R1, R2]");
}
}  // namespace

double TaylorCouette::velocity(double r, double t) const {
  require_radius(r, R1_, R2_);
  if (!(t >= 0.0)) throw std::domain_error("TaylorCouette::velocity: t must be >= 0");
  double sum = 0.0;
  for (std::size_t i = 0; i < lambda_.size(); ++i) {
    const double decay = nu_ * lambda_[i] * lambda_[i] * t;
    if (decay > kDecayCutoff) break;
    sum += c_[i] * phi(1, i, r) * std::exp(-decay);
  }
  return steady_velocity(r) + sum;
}

double TaylorCouette::shear_stress(double r, double t, double mu) const {
  require_radius(r, R1_, R2_);
  if (!(t > 0.0)) throw std::domain_error("TaylorCouette::shear_stress: singular at t <= 0");
  // r d/dr(u/r) for u = c phi_1(lambda r): c (lambda phi_1' - phi_1/r) = c (lambda phi_0 - 2 phi_1/r).
  double sum = 0.0;
  for (std::size_t i = 0; i < lambda_.size(); ++i) {
    const double decay = nu_ * lambda_[i] * lambda_[i] * t;
    if (decay > kDecayCutoff) break;
    sum += c_[i] * (lambda_[i] * phi(0, i, r) - 2.0 * phi(1, i, r) / r) * std::exp(-decay);
  }
  // Steady part: r d/dr(A + B/r^2) = -2B/r^2.
  return mu * (-2.0 * B_ / (r * r) + sum);
}

double TaylorCouette::inner_wall_shear_stress(double t, double mu) const {
  return shear_stress(R1_, t, mu);
}

double TaylorCouette::inner_wall_torque_per_length(double t, double mu) const {
  // Moment of tau_rtheta acting over the circumference 2 pi R1 at lever arm R1.
  return 2.0 * pi * R1_ * R1_ * inner_wall_shear_stress(t, mu);
}

double TaylorCouette::steady_torque_magnitude(double mu) const {
  // 2 pi r^2 * mu * 2|B|/r^2: independent of r (torque balance in the gap).
  return 4.0 * pi * mu * std::abs(B_);
}

}  // namespace particula::analytic
