// Free fall and the sinking-body estimates, by hand.
#include "analytic/free_fall.hpp"

#include <boost/test/unit_test.hpp>

#include <cmath>
#include <stdexcept>

using namespace particula::analytic;
namespace tt = boost::test_tools;

BOOST_AUTO_TEST_SUITE(free_fall)

BOOST_AUTO_TEST_CASE(ballistic_by_hand) {
  // y0 = 10, v0 = 3, g = 9.81, t = 2: y = 10 + 6 - 19.62 = -3.62, v = 3 - 19.62 = -16.62.
  BOOST_TEST(free_fall_position(10.0, 3.0, 9.81, 2.0) == -3.62, tt::tolerance(1e-14));
  BOOST_TEST(free_fall_velocity(3.0, 9.81, 2.0) == -16.62, tt::tolerance(1e-14));
  BOOST_TEST(free_fall_position(10.0, 3.0, 9.81, 0.0) == 10.0);
  // v is dy/dt (central difference is exact for a quadratic, up to round-off).
  const double t = 0.7, h = 1e-3;
  const double dydt = (free_fall_position(1.0, 2.0, 9.81, t + h) -
                       free_fall_position(1.0, 2.0, 9.81, t - h)) / (2 * h);
  BOOST_TEST(dydt == free_fall_velocity(2.0, 9.81, t), tt::tolerance(1e-10));
}

BOOST_AUTO_TEST_CASE(sinking_body_by_hand) {
  // s = 2, Ca = 1 (circular cylinder): a0/g = 1/3; neutral body s = 1: 0; light body rises.
  BOOST_TEST(sinking_initial_acceleration_ratio(2.0, 1.0) == 1.0 / 3.0, tt::tolerance(1e-15));
  BOOST_TEST(sinking_initial_acceleration_ratio(1.0, 0.5) == 0.0);
  BOOST_TEST(sinking_initial_acceleration_ratio(0.5, 1.0) == -1.0 / 3.0, tt::tolerance(1e-15));
  // Without added mass a body in vacuum-like limit s -> infinity falls at g.
  BOOST_TEST(sinking_initial_acceleration_ratio(1e12, 1.0) == 1.0, tt::tolerance(1e-11));
  // s = 2, g = 9.81, a = 0.1, Cd = 1.2: U = sqrt(2 * 9.81 * 0.1 / 1.2) = sqrt(1.635) = 1.27867...
  const double U = sinking_terminal_speed(2.0, 9.81, 0.1, 1.2);
  BOOST_TEST(U == std::sqrt(1.635), tt::tolerance(1e-15));
  BOOST_TEST(U == 1.278671, tt::tolerance(1e-6));
  // Force balance per unit span for a square of side L = a: (s-1) rho g L^2 = 1/2 rho Cd L U^2.
  BOOST_TEST((2.0 - 1.0) * 9.81 * 0.1 * 0.1 == 0.5 * 1.2 * 0.1 * U * U, tt::tolerance(1e-14));
  BOOST_CHECK_THROW((void)sinking_terminal_speed(0.9, 9.81, 0.1, 1.2), std::invalid_argument);
  BOOST_CHECK_THROW((void)sinking_initial_acceleration_ratio(0.5, -0.6), std::invalid_argument);
}

BOOST_AUTO_TEST_SUITE_END()
