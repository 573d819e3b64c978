// Kernel moments on a square lattice of spacing dx: sum W V = 1, sum grad_i W V = 0 and
// sum (x_j - x_i) (x) grad_i W V = +I (equivalently -I with grad_j W = -grad_i W).
// On a lattice these sums are quadratures of the continuous integrals; their error depends on
// h/dx (Quinlan et al. 2006) and does not vanish as dx -> 0 at fixed h/dx. Measured with this
// file's lattice: at h/dx = 1.3-1.5 at most 1.05e-2 (sum W V, Wendland C2 at 1.3) and 3.7e-2
// (second moment, Wendland C2 at 1.3); at h/dx = 2.5 at most 4.1e-4 and 2.4e-3. The tolerances
// sit above those and far below what a wrong normalisation constant (tens of %) or a wrong
// gradient sign (an error of 2) gives.
#define BOOST_TEST_MODULE kernels
#include <boost/test/unit_test.hpp>

#include <cmath>

#include "kernels/kernels.hpp"

using namespace particula;

namespace {
struct Moments {
  double m0 = 0.0;
  Vec m1 = Vec::Zero();
  Mat m2 = Mat::Zero();
};

template <class K>
Moments lattice_moments(const K& w, double dx, const Vec& offset) {
  Moments m;
  const int n = static_cast<int>(std::ceil(w.support * w.h / dx)) + 1;
  const double V = dx * dx;
  for (int j = -n; j <= n; ++j)
    for (int i = -n; i <= n; ++i) {
      const Vec xj = Vec(i * dx, j * dx) + offset;  // x_i at the origin
      const Vec xij = -xj;
      const double r = xij.norm();
      m.m0 += w.W(r) * V;
      const Vec g = grad_W(w, xij, r);
      m.m1 += g * V;
      m.m2 += (xj * g.transpose()) * V;
    }
  return m;
}

template <class K>
void check_kernel(double h_over_dx, double tol0, double tol2) {
  const double dx = 0.1;
  const K w(h_over_dx * dx);
  const Moments m = lattice_moments(w, dx, Vec::Zero());
  BOOST_TEST_CONTEXT(K::name << " h/dx = " << h_over_dx) {
    BOOST_TEST(std::abs(m.m0 - 1.0) < tol0, "sum W V = " << m.m0);
    BOOST_TEST(m.m1.norm() < 1e-12 / dx, "|sum grad W V| = " << m.m1.norm());
    BOOST_TEST((m.m2 - Mat::Identity()).norm() < tol2, "|sum (x_j - x_i) grad W V - I| = " << (m.m2 - Mat::Identity()).norm());
  }
}
}  // namespace

BOOST_AUTO_TEST_CASE(normalisation_by_radial_quadrature) {
  // integral over the plane of W = 2 pi int_0^R W(r) r dr must be 1 to the quadrature's accuracy.
  auto integral = [](const auto& w) {
    const int n = 200000;
    const double R = w.support * w.h, dr = R / n;
    double s = 0.0;
    for (int k = 0; k < n; ++k) {
      const double r = (k + 0.5) * dr;
      s += w.W(r) * r * dr;
    }
    return 2.0 * 3.14159265358979323846 * s;
  };
  BOOST_TEST(std::abs(integral(CubicSpline(0.7)) - 1.0) < 1e-8);
  BOOST_TEST(std::abs(integral(QuinticSpline(0.7)) - 1.0) < 1e-8);
  BOOST_TEST(std::abs(integral(WendlandC2(0.7)) - 1.0) < 1e-8);
  BOOST_TEST(std::abs(integral(WendlandC4(0.7)) - 1.0) < 1e-8);
}

BOOST_AUTO_TEST_CASE(derivative_matches_finite_difference) {
  auto check = [](const auto& w) {
    const double e = 1e-6 * w.h;
    for (double q = 0.05; q < w.support; q += 0.07) {
      const double r = q * w.h;
      const double fd = (w.W(r + e) - w.W(r - e)) / (2 * e);
      BOOST_TEST(std::abs(fd - w.dW_dr(r)) < 1e-6 * std::abs(w.W(0.0)) / w.h, w.name << " q = " << q);
    }
    BOOST_TEST(w.W(w.support * w.h) == 0.0);
    BOOST_TEST(w.dW_dr(w.support * w.h * 1.0001) == 0.0);
  };
  check(CubicSpline(0.3));
  check(QuinticSpline(0.3));
  check(WendlandC2(0.3));
  check(WendlandC4(0.3));
}

BOOST_AUTO_TEST_CASE(lattice_moments_at_the_resolutions_in_use) {
  for (double hdx : {1.3, 1.5}) {
    check_kernel<CubicSpline>(hdx, 2e-2, 5e-2);
    check_kernel<QuinticSpline>(hdx, 2e-2, 5e-2);
    check_kernel<WendlandC2>(hdx, 2e-2, 5e-2);
    check_kernel<WendlandC4>(hdx, 2e-2, 5e-2);
  }
}

BOOST_AUTO_TEST_CASE(lattice_moments_wide_support) {
  check_kernel<CubicSpline>(2.5, 2e-3, 5e-3);
  check_kernel<QuinticSpline>(2.5, 2e-3, 5e-3);
  check_kernel<WendlandC2>(2.5, 2e-3, 5e-3);
  check_kernel<WendlandC4>(2.5, 2e-3, 5e-3);
}

BOOST_AUTO_TEST_CASE(selection_by_name) {
  Kernel k = WendlandC2(1.0);
  for (const auto& name : kernel_names()) {
    BOOST_TEST(make_kernel(name, 0.1, k));
    BOOST_TEST(std::visit([](const auto& w) { return std::string(w.name); }, k) == name);
  }
  BOOST_TEST(!make_kernel("gaussian", 0.1, k));
}

// The fused evaluation the pair lists use must agree with W and (dW/dr)/r everywhere in the
// support and vanish outside it (f = 0 at r = 0 by convention, where grad W = f x_ij = 0).
template <class K>
void check_fused(double h) {
  const K w(h);
  const double R = w.support * h;
  for (int k = 1; k <= 4000; ++k) {
    const double r = R * (k - 0.5) / 4000.0 * 1.01;
    double W = 0.0, f = 0.0;
    w.W_and_f(r, W, f);
    const double f_ref = w.dW_dr(r) / r;
    BOOST_TEST_CONTEXT(K::name << " r/h = " << r / h) {
      BOOST_TEST(std::abs(W - w.W(r)) <= 1e-13 * w.W(0.0));
      BOOST_TEST(std::abs(f - f_ref) <= 1e-11 * std::abs(w.dW_dr(0.5 * h) / (0.5 * h)));
    }
  }
  double W0 = 0.0, f0 = 1.0;
  w.W_and_f(0.0, W0, f0);
  BOOST_TEST(W0 == w.W(0.0));
  BOOST_TEST(f0 == 0.0);
}

BOOST_AUTO_TEST_CASE(fused_value_and_gradient_match) {
  check_fused<CubicSpline>(0.013);
  check_fused<QuinticSpline>(0.013);
  check_fused<WendlandC2>(0.013);
  check_fused<WendlandC4>(0.013);
}
