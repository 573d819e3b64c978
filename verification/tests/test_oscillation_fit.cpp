// The centre of a decaying oscillation (verification/verify/oscillation_fit.hpp), on signals
// with a known centre, sampled as the floating-box draft is: every 0.1 s over 1.5 s, a period
// of ~0.8 s (1.9 periods in the window).
#define BOOST_TEST_MODULE oscillation_fit
#include <boost/test/unit_test.hpp>

#include <cmath>
#include <vector>

#include "verify/oscillation_fit.hpp"

using particula::verify::fit_damped_oscillation;

namespace {
struct Signal {
  std::vector<double> t, y;
};
Signal sample(double m, double A, double omega, double lambda, double phase, double t0 = 2.5, double t1 = 4.0,
              double step = 0.1) {
  Signal s;
  for (double t = t0; t <= t1 + 1e-9; t += step) {
    s.t.push_back(t);
    s.y.push_back(m + A * std::exp(-lambda * (t - t0)) * std::cos(omega * (t - t0) + phase));
  }
  return s;
}
double mean(const std::vector<double>& v) {
  double s = 0.0;
  for (double x : v) s += x;
  return s / static_cast<double>(v.size());
}
}  // namespace

BOOST_AUTO_TEST_CASE(recovers_the_centre_where_the_window_mean_does_not) {
  // the draft of the finest full-level floating box: amplitude ~0.02 m, period ~0.8 s
  const Signal s = sample(0.05, 0.02, 2.0 * M_PI / 0.8, 0.3, 2.0);
  const auto fit = fit_damped_oscillation(s.t, s.y);
  BOOST_TEST(std::abs(mean(s.y) - 0.05) > 5e-4);  // the window mean is off by more than 0.1 dx (dx = 5 mm)
  BOOST_TEST(std::abs(fit.centre - 0.05) < 1e-6);
  BOOST_TEST(std::abs(fit.omega - 2.0 * M_PI / 0.8) < 1e-2);
  BOOST_TEST(std::abs(fit.decay - 0.3) < 1e-2);
  BOOST_TEST(fit.rms_residual < 1e-5);  // the refined grid of (omega, lambda) is finite: 1e-4 of the amplitude
}

BOOST_AUTO_TEST_CASE(a_signal_at_rest_gives_its_value) {
  const Signal s = sample(0.1, 0.0, 1.0, 0.0, 0.0);
  const auto fit = fit_damped_oscillation(s.t, s.y);
  BOOST_TEST(std::abs(fit.centre - 0.1) < 1e-12);
  BOOST_TEST(fit.amplitude < 1e-12);
}

BOOST_AUTO_TEST_CASE(noise_keeps_the_centre_within_the_size_of_the_noise) {
  // a deterministic +-1 mm zig-zag on top of the oscillation (16 samples): the centre stays
  // within the noise's size
  Signal s = sample(0.05, 0.01, 2.0 * M_PI / 0.75, 0.5, -0.4);
  for (std::size_t k = 0; k < s.y.size(); ++k) s.y[k] += (k % 2 ? 1e-3 : -1e-3) * (k % 3 ? 1.0 : 0.5);
  const auto fit = fit_damped_oscillation(s.t, s.y);
  BOOST_TEST(std::abs(fit.centre - 0.05) < 1e-3);
}

BOOST_AUTO_TEST_CASE(too_few_samples_give_the_plain_mean) {
  const std::vector<double> t{0.0, 0.1, 0.2}, y{1.0, 2.0, 3.0};
  const auto fit = fit_damped_oscillation(t, y);
  BOOST_TEST(fit.centre == 2.0);
  BOOST_TEST(fit.omega == 0.0);
}
