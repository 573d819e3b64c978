// Taylor-Couette start-up series checked against its own definition, without the tables:
// root finding, the c_n formula (against a quadrature of the projection integral), the initial
// and final states, linearity, and the analytic stress (against a finite difference).
#include "analytic/taylor_couette.hpp"

#include <gsl/gsl_integration.h>
#include <gsl/gsl_sf_bessel.h>

#include <boost/test/unit_test.hpp>

#include <algorithm>
#include <cmath>
#include <limits>
#include <memory>
#include <numbers>
#include <stdexcept>

using particula::analytic::TaylorCouette;
using std::numbers::pi;

namespace {

// phi_1(lambda r) written out again here (independent of the library's cached version).
struct Phi1 {
  double lambda, R1;
  double operator()(double r) const {
    return gsl_sf_bessel_J1(lambda * r) * gsl_sf_bessel_Y1(lambda * R1) -
           gsl_sf_bessel_J1(lambda * R1) * gsl_sf_bessel_Y1(lambda * r);
  }
};

template <class F>
double integrate(F f, double a, double b) {
  struct Workspace {
    void operator()(gsl_integration_workspace* w) const { gsl_integration_workspace_free(w); }
  };
  std::unique_ptr<gsl_integration_workspace, Workspace> w(gsl_integration_workspace_alloc(2000));
  gsl_function g{[](double x, void* p) { return (*static_cast<F*>(p))(x); }, &f};
  double result = 0.0, error = 0.0;
  gsl_integration_qag(&g, a, b, 0.0, 1e-12, 2000, GSL_INTEG_GAUSS61, w.get(), &result, &error);
  return result;
}

double max_abs_interior_velocity_at_t0(const TaylorCouette& tc, double margin) {
  const double d = tc.R2() - tc.R1();
  double worst = 0.0;
  for (int k = 0; k <= 200; ++k) {
    const double r = tc.R1() + d * (margin + (1.0 - 2.0 * margin) * k / 200.0);
    worst = std::max(worst, std::abs(tc.velocity(r, 0.0)));
  }
  return worst;
}

const double radius_ratios[] = {0.02, 0.1, 0.5, 0.9, 0.98};

void check_roots(double eta) {
  const int N = 400;
  const TaylorCouette tc(eta, 1.0, 1.0, 0.0, 1.0, N);
  const auto lam = tc.eigenvalues();
  const double d = 1.0 - eta;
  BOOST_TEST_REQUIRE(lam.size() == static_cast<std::size_t>(N));
  BOOST_TEST_REQUIRE(tc.n_terms() == N);
  // Independent count: sign changes of F on a grid 4x finer than the library's scan, from 0 to
  // halfway past lambda_N. Each grid cell with a sign change must hold exactly the next lambda_n.
  const double h = pi / d / 64.0;
  const double end = lam[N - 1] + 0.5 * pi / d;
  std::size_t next = 0, misplaced = 0, spurious = 0;
  double lo = 0.25 * h, f_lo = tc.eigen_condition(lo);
  for (double hi = lo + h; hi < end; lo = hi, hi += h) {
    const double f_hi = tc.eigen_condition(hi);
    const bool in_cell = next < lam.size() && lam[next] > lo && lam[next] <= hi;
    if ((f_lo < 0.0) != (f_hi < 0.0)) {
      misplaced += in_cell ? 0 : 1;
      ++next;
    } else if (in_cell) {
      ++spurious;  // a returned root where F does not change sign
    }
    f_lo = f_hi;
  }
  BOOST_TEST(misplaced == 0u);
  BOOST_TEST(spurious == 0u);
  BOOST_TEST(next == lam.size());
  for (int n = 1; n <= N; ++n) {
    const double l = lam[n - 1];
    // Residual against the products' envelope 2/(pi l sqrt(R1 R2)): the arguments l R1, l R2 are
    // rounded by ~eps l R2, a phase error of that size in the oscillation. Allow 16 times that.
    const double scale = 2.0 / (pi * l * std::sqrt(eta));
    const double eps = std::numeric_limits<double>::epsilon();
    BOOST_TEST(std::abs(tc.eigen_condition(l)) <= 16.0 * eps * l * 1.0 * scale, "n = " << n);
    // lambda_n d -> n pi from above (McMahon-type expansion): n-th root in (n pi, (n + 1/2) pi).
    BOOST_TEST((l * d / pi - n > 0.0 && l * d / pi - n < 0.5), "n = " << n);
  }
}

}  // namespace

BOOST_AUTO_TEST_SUITE(taylor_couette_series)

BOOST_AUTO_TEST_CASE(steady_flow_meets_the_walls) {
  // A = (Omega2 R2^2 - Omega1 R1^2)/(R2^2 - R1^2), B = (Omega1 - Omega2) R1^2 R2^2/(R2^2 - R1^2):
  // by hand for R1 = 1, R2 = 2, Omega1 = 3, Omega2 = -1: A = (-4 - 3)/3, B = 4 * 4/3.
  const TaylorCouette tc(1.0, 2.0, 3.0, -1.0, 0.1, 5);
  BOOST_TEST(tc.A() == -7.0 / 3.0, boost::test_tools::tolerance(1e-15));
  BOOST_TEST(tc.B() == 16.0 / 3.0, boost::test_tools::tolerance(1e-15));
  BOOST_TEST(tc.steady_velocity(1.0) == 3.0, boost::test_tools::tolerance(1e-15));
  BOOST_TEST(tc.steady_velocity(2.0) == -2.0, boost::test_tools::tolerance(1e-15));
  BOOST_TEST(tc.steady_torque_magnitude(2.0) == 4.0 * pi * 2.0 * 16.0 / 3.0,
             boost::test_tools::tolerance(1e-15));
  BOOST_TEST(tc.time_from_tau(0.5) == 0.5 * 1.0 / 0.1, boost::test_tools::tolerance(1e-15));
}

BOOST_AUTO_TEST_CASE(every_root_found_once_in_order) {
  for (const double eta : radius_ratios) BOOST_TEST_CONTEXT("eta = " << eta) { check_roots(eta); }
}

BOOST_AUTO_TEST_CASE(coefficients_equal_projection_integrals) {
  // c_n = -int (A r + B/r) phi_1 r dr / int phi_1^2 r dr (orthogonality with weight r) must equal
  // the closed form used by the library. Quadrature to 1e-12 relative; allow 1e-10.
  for (const auto& [eta, O1, O2] : {std::tuple{0.5, 1.0, 0.0}, std::tuple{0.5, 0.0, 1.0},
                                    std::tuple{0.2, 1.3, -0.7}, std::tuple{0.9, -2.0, 0.5}}) {
    const TaylorCouette tc(eta, 1.0, O1, O2, 0.3, 60);
    for (int n : {1, 2, 3, 7, 20, 60}) {
      const Phi1 phi1{tc.eigenvalues()[n - 1], tc.R1()};
      const double num = integrate(
          [&](double r) { return -(tc.A() * r + tc.B() / r) * phi1(r) * r; }, tc.R1(), tc.R2());
      const double den = integrate([&](double r) { return phi1(r) * phi1(r) * r; }, tc.R1(), tc.R2());
      BOOST_TEST_CONTEXT("eta = " << eta << " n = " << n) {
        BOOST_TEST(tc.coefficients()[n - 1] == num / den, boost::test_tools::tolerance(1e-10));
      }
    }
  }
}

BOOST_AUTO_TEST_CASE(initial_state_is_rest_with_moving_walls) {
  const TaylorCouette coarse(0.5, 1.0, 1.0, -0.5, 1.0, 100);
  const TaylorCouette fine(0.5, 1.0, 1.0, -0.5, 1.0, 400);
  // At the walls phi_1 vanishes, so v is the wall speed to round-off.
  BOOST_TEST(std::abs(fine.velocity(0.5, 0.0) - 0.5) <= 1e-13);
  BOOST_TEST(std::abs(fine.velocity(1.0, 0.0) + 0.5) <= 1e-13);
  // Inside, the partial sum of a series for a field that jumps by J at a wall is off by about
  // J/(pi N x/d) at distance x (Gibbs aside). At x >= 0.1 d, N = 400, J = 0.5: <= 4e-3.
  const double e400 = max_abs_interior_velocity_at_t0(fine, 0.1);
  const double e100 = max_abs_interior_velocity_at_t0(coarse, 0.1);
  BOOST_TEST(e400 <= 0.5 / (pi * 400 * 0.1));
  // and shrinks like 1/N: four times the terms, about a quarter of the error.
  BOOST_TEST(e400 <= 0.35 * e100);
  BOOST_TEST_MESSAGE("max |v(r, 0)| on [R1 + 0.1d, R2 - 0.1d]: N=100 " << e100 << ", N=400 " << e400);
}

BOOST_AUTO_TEST_CASE(late_times_are_steady) {
  const TaylorCouette tc(0.3, 1.2, 2.0, 0.5, 0.01, 400);
  for (double r : {0.3, 0.5, 0.75, 1.0, 1.2}) {
    // tau = 10: the slowest mode has decayed by e^(-lambda_1^2 d^2 * 10) < e^(-90).
    BOOST_TEST(tc.velocity(r, tc.time_from_tau(10.0)) == tc.steady_velocity(r),
               boost::test_tools::tolerance(1e-14));
    // Far beyond: every exp underflows; the result must still be finite and steady.
    BOOST_TEST(tc.velocity(r, 1e30) == tc.steady_velocity(r));
  }
  // The approach is monotone at mid-gap for inner-only driving (slowest mode dominates).
  const TaylorCouette inner(0.5, 1.0, 1.0, 0.0, 1.0);
  BOOST_TEST(inner.velocity(0.75, 0.01) < inner.velocity(0.75, 0.05));
  BOOST_TEST(inner.velocity(0.75, 0.05) < inner.steady_velocity(0.75));
}

BOOST_AUTO_TEST_CASE(response_is_linear_in_the_wall_speeds) {
  const TaylorCouette inner(0.4, 1.0, 1.0, 0.0, 0.5), outer(0.4, 1.0, 0.0, 1.0, 0.5);
  const TaylorCouette both(0.4, 1.0, 2.0, -3.0, 0.5);
  for (double t : {0.0, 1e-3, 0.05, 0.4}) {
    for (double r : {0.4, 0.45, 0.6, 0.8, 0.95, 1.0}) {
      const double expected = 2.0 * inner.velocity(r, t) - 3.0 * outer.velocity(r, t);
      BOOST_TEST(std::abs(both.velocity(r, t) - expected) <= 1e-13, "r = " << r << " t = " << t);
    }
  }
}

BOOST_AUTO_TEST_CASE(shear_stress_is_the_derivative_of_the_series) {
  // tau = mu r d(v/r)/dr by a 4th-order finite difference of the library's own velocity
  // (h = 1e-3 d: truncation ~h^4 v^(5) and round-off ~eps/h both below 1e-8 of the stress scale).
  const TaylorCouette tc(0.5, 1.0, 1.0, 0.3, 1.0);
  const double mu = 1.7, h = 1e-3 * 0.5;
  auto w = [&](double r, double t) { return tc.velocity(r, t) / r; };
  for (double t : {0.002, 0.02, 0.2}) {
    for (double r : {0.55, 0.7, 0.9}) {
      const double dw = (-w(r + 2 * h, t) + 8 * w(r + h, t) - 8 * w(r - h, t) + w(r - 2 * h, t)) /
                        (12 * h);
      BOOST_TEST(tc.shear_stress(r, t, mu) == mu * r * dw, boost::test_tools::tolerance(1e-7));
    }
    // At the inner wall, one-sided 4th-order stencil.
    const double r = tc.R1();
    const double dw = (-25 * w(r, t) + 48 * w(r + h, t) - 36 * w(r + 2 * h, t) +
                       16 * w(r + 3 * h, t) - 3 * w(r + 4 * h, t)) / (12 * h);
    BOOST_TEST(tc.inner_wall_shear_stress(t, mu) == mu * r * dw, boost::test_tools::tolerance(1e-6));
    BOOST_TEST(tc.inner_wall_torque_per_length(t, mu) ==
               2 * pi * r * r * tc.inner_wall_shear_stress(t, mu), boost::test_tools::tolerance(1e-15));
  }
}

BOOST_AUTO_TEST_CASE(invalid_input_is_rejected) {
  BOOST_CHECK_THROW(TaylorCouette(1.0, 1.0, 1.0, 0.0, 1.0), std::invalid_argument);
  BOOST_CHECK_THROW(TaylorCouette(0.0, 1.0, 1.0, 0.0, 1.0), std::invalid_argument);
  BOOST_CHECK_THROW(TaylorCouette(0.5, 1.0, 1.0, 0.0, 0.0), std::invalid_argument);
  BOOST_CHECK_THROW(TaylorCouette(0.5, 1.0, 1.0, 0.0, 1.0, 0), std::invalid_argument);
  // A Bessel argument where GSL would underflow: refused before GSL's (aborting) error handler.
  BOOST_CHECK_THROW(TaylorCouette(1e-200, 1.0, 1.0, 0.0, 1.0), std::domain_error);
  const TaylorCouette tc(0.5, 1.0, 1.0, 0.0, 1.0, 10);
  BOOST_CHECK_THROW((void)tc.velocity(0.49, 0.1), std::domain_error);
  BOOST_CHECK_THROW((void)tc.velocity(0.7, -1.0), std::domain_error);
  BOOST_CHECK_THROW((void)tc.shear_stress(0.7, 0.0, 1.0), std::domain_error);
}

BOOST_AUTO_TEST_SUITE_END()
