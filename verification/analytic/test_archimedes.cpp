// Floating box: draft, metacentric height and heave period for hand-computed cases.
#include "analytic/archimedes.hpp"

#include <boost/test/unit_test.hpp>

#include <cmath>
#include <numbers>
#include <stdexcept>

using namespace particula::analytic;
namespace tt = boost::test_tools;

BOOST_AUTO_TEST_SUITE(archimedes)

BOOST_AUTO_TEST_CASE(wide_box_by_hand) {
  // B = 2, Hb = 1, rho_b/rho_w = 0.5: d = 0.5; GM = 4/(12*0.5) - (1 - 0.5)/2 = 2/3 - 1/4 = 5/12.
  const FloatingBox box{2.0, 1.0, 0.5};
  BOOST_TEST(draft(box) == 0.5, tt::tolerance(1e-15));
  BOOST_TEST(metacentric_height(box) == 5.0 / 12.0, tt::tolerance(1e-15));
  // T = 2 pi sqrt(0.5 (1 + Ca) / 9.81): Ca = 0 -> 1.41850..., Ca = 0.5 -> sqrt(1.5) times that.
  const double T0 = 2.0 * std::numbers::pi * std::sqrt(0.5 / 9.81);
  BOOST_TEST(heave_period(box, 9.81, 0.0) == T0, tt::tolerance(1e-15));
  BOOST_TEST(T0 == 1.418503, tt::tolerance(1e-6));
  BOOST_TEST(heave_period(box, 9.81, 0.5) == std::sqrt(1.5) * T0, tt::tolerance(1e-15));
}

BOOST_AUTO_TEST_CASE(tall_box_is_unstable) {
  // B = 0.5, Hb = 1, ratio 0.5: GM = 0.25/6 - 0.25 = -5/24 < 0 (it capsizes).
  const FloatingBox box{0.5, 1.0, 0.5};
  BOOST_TEST(metacentric_height(box) == -5.0 / 24.0, tt::tolerance(1e-15));
  // Light box: ratio 0.1, B = 1, Hb = 1: d = 0.1, GM = 1/1.2 - 0.45 = 0.38333...
  BOOST_TEST(metacentric_height(FloatingBox{1.0, 1.0, 0.1}) == 1.0 / 1.2 - 0.45, tt::tolerance(1e-14));
}

BOOST_AUTO_TEST_CASE(boxes_that_do_not_float_are_rejected) {
  const FloatingBox sinks{1.0, 1.0, 1.0}, flat{1.0, 0.0, 0.5}, fine{1.0, 1.0, 0.5};
  BOOST_CHECK_THROW((void)draft(sinks), std::invalid_argument);
  BOOST_CHECK_THROW((void)draft(flat), std::invalid_argument);
  BOOST_CHECK_THROW((void)heave_period(fine, 0.0, 0.0), std::invalid_argument);
}

BOOST_AUTO_TEST_SUITE_END()
