// Taylor-Couette start-up series against the cited tables in reference/taylor_couette/.
//
// The tables were computed from the same series with N = 400 terms (their '#' header says so),
// so the differences measured here are the tables' printing and round-off, not truncation:
// each tolerance below is the printed precision plus the round-off the table itself carries.
#include "analytic/taylor_couette.hpp"
#include "analytic/test_csv_table.hpp"

#include <boost/test/unit_test.hpp>

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>
#include <string>

using particula::analytic::TaylorCouette;
using particula::analytic::test::CsvTable;
using particula::analytic::test::printed_half_unit;
using particula::analytic::test::read_csv;

namespace {

constexpr double eps = std::numeric_limits<double>::epsilon();
const char* const cases[] = {"inner_rotating", "outer_rotating"};

CsvTable table(const std::string& name, const std::string& kind) {
  std::string path = PARTICULA_REFERENCE_DIR;
  path.append("/taylor_couette/taylor_couette_").append(name).append("_eta0.5_");
  path.append(kind).append(".csv");
  return read_csv(path);
}

// The geometry and wall speeds are read from the table's own header ("R1=0.5 R2=1 ...").
TaylorCouette flow_of(const CsvTable& t) {
  const auto p = t.parameters();
  return TaylorCouette(p.at("R1"), p.at("R2"), p.at("Omega1"), p.at("Omega2"), p.at("nu"), 400);
}

// Largest wall speed: the size of the O(1) terms that cancel in the series.
double wall_speed(const TaylorCouette& tc) {
  return std::max(std::abs(tc.Omega1() * tc.R1()), std::abs(tc.Omega2() * tc.R2()));
}

void check_steady_header(const std::string& name) {
  const auto eigen = table(name, "eigen");
  const auto p = eigen.parameters();
  const auto tc = flow_of(eigen);
  // The header prints A and B with 15 significant digits.
  BOOST_TEST(std::abs(tc.A() - p.at("A")) <= printed_half_unit(p.at("A"), 15));
  BOOST_TEST(std::abs(tc.B() - p.at("B")) <= printed_half_unit(p.at("B"), 15));
}

void check_eigen_table(const std::string& name) {
  const auto eigen = table(name, "eigen");
  const auto tc = flow_of(eigen);
  const double d = tc.R2() - tc.R1();
  // The table prints 15 digits, but its lambda_n are only good to ~1.9e-12 absolute (7.6e-15
  // relative; measured against a 30-digit mpmath recomputation, which ours match to 2.3e-16):
  // consistent with a root finder stopped at an absolute tolerance of 2e-12. Allow that 2e-12
  // (times d for lambda d), plus the printed half-unit. Its c_n, evaluated at those lambda_n,
  // are off by up to 1.2e-14 relative (ours: 2.4e-15 against mpmath); allow 2e-14 relative.
  const double lambda_tol = 2e-12;
  const double c_rel_tol = 2e-14;
  BOOST_TEST_REQUIRE(eigen.rows.size() >= 40u);
  const auto n_col = eigen.index("n"), lam_col = eigen.index("lam_n");
  const auto lamd_col = eigen.index("lam_n_times_d"), c_col = eigen.index("c_n");
  double max_dlambda = 0.0, max_dc = 0.0;
  for (const auto& row : eigen.rows) {
    const auto n = static_cast<std::size_t>(row[n_col]);
    BOOST_TEST_REQUIRE((n >= 1 && n <= tc.eigenvalues().size()));
    const double lam = tc.eigenvalues()[n - 1];
    const double c = tc.coefficients()[n - 1];
    BOOST_TEST_CONTEXT("n = " << n) {
      BOOST_TEST(std::abs(lam - row[lam_col]) <= lambda_tol + printed_half_unit(row[lam_col], 15));
      BOOST_TEST(std::abs(lam * d - row[lamd_col]) <=
                 lambda_tol * d + printed_half_unit(row[lamd_col], 15));
      BOOST_TEST(std::abs(c - row[c_col]) <= c_rel_tol * std::abs(row[c_col]));
    }
    max_dlambda = std::max(max_dlambda, std::abs(lam - row[lam_col]));
    max_dc = std::max(max_dc, std::abs(c - row[c_col]) / std::abs(row[c_col]));
  }
  BOOST_TEST_MESSAGE(name << ": " << eigen.rows.size() << " rows, max |d lambda| = " << max_dlambda
                          << ", max |d c|/|c| = " << max_dc);
}

void check_profiles_table(const std::string& name) {
  const auto profiles = table(name, "profiles");
  const auto tc = flow_of(profiles);
  // Values are printed with 10 significant digits: allow half a unit in that place, plus a
  // round-off floor. Where v is tiny (early times, far from the moving wall) the series adds
  // O(wall speed) terms that cancel to ~0, so both the table and we carry an absolute error of a
  // few ulps of the wall speed (measured: up to 1.8e-15; e.g. the table prints 8.3e-16 at a wall
  // where v = 0 exactly). 32 ulps of the wall speed (7e-15) covers it.
  const double floor = 32.0 * eps * wall_speed(tc);
  const auto r_col = profiles.index("r");
  double max_dev = 0.0;
  std::size_t checked = 0;
  for (std::size_t j = 0; j < profiles.columns.size(); ++j) {
    const std::string& col = profiles.columns[j];
    if (j == r_col) continue;
    const bool steady = (col == "steady");
    BOOST_TEST_REQUIRE((steady || col.rfind("tau_", 0) == 0), "unexpected column " << col);
    const double tau = steady ? 0.0 : std::stod(col.substr(4));
    for (const auto& row : profiles.rows) {
      const double r = row[r_col];
      const double v = steady ? tc.steady_velocity(r) : tc.velocity(r, tc.time_from_tau(tau));
      BOOST_TEST(std::abs(v - row[j]) <= printed_half_unit(row[j], 10) + floor,
                 col << ", r = " << r << ": " << v << " vs " << row[j]);
      max_dev = std::max(max_dev, std::abs(v - row[j]));
      ++checked;
    }
  }
  BOOST_TEST(checked == 21u * 9u);  // 21 radii x (8 times + steady)
  BOOST_TEST_MESSAGE(name << ": max |d v| = " << max_dev << " over " << checked << " entries");
}

void check_wall_stress_table(const std::string& name) {
  const auto stress = table(name, "wallstress");
  const auto tc = flow_of(table(name, "eigen"));  // the stress table's header has no parameters
  const double mu = 1.0;                          // its header: "(mu = 1)"
  // Printed with 10 significant digits. Round-off floor: at R1 each term is
  // c_n lambda_n phi_0(lambda_n R1) = -2 c_n/(pi R1) (Wronskian), all of similar size, so a sum
  // that cancels to ~0 keeps a few ulps of that size: the table prints -1.5e-14 at tau = 0.002 for
  // the outer-rotating case, whose true stress there is ~e^(-125) > 0. Allow 32 such ulps (4e-14).
  double c_max = 0.0;
  for (double c : tc.coefficients()) c_max = std::max(c_max, std::abs(c));
  const double term = mu * 2.0 * c_max / (std::numbers::pi * tc.R1());
  const double stress_floor = 32.0 * eps * term;
  const double torque_floor = 2.0 * std::numbers::pi * tc.R1() * tc.R1() * stress_floor;
  const auto tau_col = stress.index("tau_nondim"), t_col = stress.index("t");
  const auto s_col = stress.index("tau_rtheta_R1"), m_col = stress.index("torque_per_length");
  double max_ds = 0.0, max_dm = 0.0;
  for (const auto& row : stress.rows) {
    const double t = tc.time_from_tau(row[tau_col]);
    const double s = tc.inner_wall_shear_stress(t, mu);
    const double m = tc.inner_wall_torque_per_length(t, mu);
    BOOST_TEST_CONTEXT("tau = " << row[tau_col]) {
      BOOST_TEST(std::abs(t - row[t_col]) <= printed_half_unit(row[t_col], 10));
      BOOST_TEST(std::abs(s - row[s_col]) <= printed_half_unit(row[s_col], 10) + stress_floor);
      BOOST_TEST(std::abs(m - row[m_col]) <= printed_half_unit(row[m_col], 10) + torque_floor);
    }
    max_ds = std::max(max_ds, std::abs(s - row[s_col]));
    max_dm = std::max(max_dm, std::abs(m - row[m_col]));
  }
  BOOST_TEST_MESSAGE(name << ": max |d tau_w| = " << max_ds << ", max |d M| = " << max_dm);

  // Steady limit named in the header: tau = -2 mu B/R1^2, |M| = 4 pi mu |B| (= 4 pi/3 here).
  const double t_long = tc.time_from_tau(20.0);  // e^(-lambda_1^2 t) ~ e^(-200): steady
  BOOST_TEST(tc.inner_wall_shear_stress(t_long, mu) == -2.0 * mu * tc.B() / (tc.R1() * tc.R1()),
             boost::test_tools::tolerance(1e-14));
  BOOST_TEST(tc.steady_torque_magnitude(mu) == 4.0 * std::numbers::pi / 3.0,
             boost::test_tools::tolerance(1e-15));
  BOOST_TEST(std::abs(tc.inner_wall_torque_per_length(t_long, mu)) == tc.steady_torque_magnitude(mu),
             boost::test_tools::tolerance(1e-14));
}

}  // namespace

BOOST_AUTO_TEST_SUITE(taylor_couette_reference_tables)

BOOST_AUTO_TEST_CASE(steady_coefficients_match_header) {
  for (const std::string name : cases) BOOST_TEST_CONTEXT(name) { check_steady_header(name); }
}

BOOST_AUTO_TEST_CASE(eigenvalues_and_coefficients_match_table) {
  for (const std::string name : cases) BOOST_TEST_CONTEXT(name) { check_eigen_table(name); }
}

BOOST_AUTO_TEST_CASE(profiles_match_table) {
  for (const std::string name : cases) BOOST_TEST_CONTEXT(name) { check_profiles_table(name); }
}

BOOST_AUTO_TEST_CASE(wall_stress_and_torque_match_table) {
  for (const std::string name : cases) BOOST_TEST_CONTEXT(name) { check_wall_stress_table(name); }
}

BOOST_AUTO_TEST_SUITE_END()
