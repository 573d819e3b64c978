// Taylor-Couette measures against the start-up series (analytic/taylor_couette.hpp).
#include <cmath>

#include "analytic/taylor_couette.hpp"
#include "verify/measures.hpp"

namespace particula::verify {

namespace {
analytic::TaylorCouette series_of(MeasureInput& in) {
  const double R1 = in.args.number("r_inner", Range::positive());
  const double R2 = in.args.number("r_outer", Range::positive());
  const double W1 = in.args.number("omega_inner", 0.0, Range{});
  const double W2 = in.args.number("omega_outer", 0.0, Range{});
  const Case& c = in.run().config();
  return analytic::TaylorCouette(R1, R2, W1, W2, c.fluid.mu / c.fluid.rho0);
}
}  // namespace

// Relative error of v_theta(r) at a time against the series: the fluid is binned in rings of
// width dx between R1 and R2 and each ring's mean v_theta compared at the ring's mean radius.
// Norm "l2" (RMS over rings) or "linf", divided by the largest wall speed. Args: r_inner,
// r_outer, omega_inner, omega_outer, centre, time, norm.
double couette_profile_error(MeasureInput& in) {
  const analytic::TaylorCouette tc = series_of(in);
  const Vec centre = in.args.vec("centre", Vec::Zero());
  const double t = in.args.number("time", Range::non_negative());
  const std::string norm = in.args.choice("norm", "l2", {"l2", "linf"});
  const RunOutput& run = in.run();
  const std::size_t k = run.snapshot_at(t);
  if (std::abs(run.snapshot_time(k) - t) > 1e-9 * std::max(1.0, t))
    in.args.fail("time", "no snapshot at t = " + std::to_string(t) + " s (nearest " + std::to_string(run.snapshot_time(k)) +
                             "); make it a multiple of output.interval");
  const Snapshot& s = run.snapshot(k);
  const double dx = run.dx();
  const int rings = std::max(1, static_cast<int>(std::lround((tc.R2() - tc.R1()) / dx)));
  const double dr = (tc.R2() - tc.R1()) / rings;
  std::vector<double> sum_v(rings, 0.0), sum_r(rings, 0.0);
  std::vector<int> n(rings, 0);
  for (std::size_t i = 0; i < s.x.size(); ++i) {
    const Vec r = s.x[i] - centre;
    const double rad = r.norm();
    const int b = static_cast<int>(std::floor((rad - tc.R1()) / dr));
    if (b < 0 || b >= rings) continue;
    sum_v[b] += cross_scalar(r, s.v[i]) / rad;
    sum_r[b] += rad;
    ++n[b];
  }
  const double scale = std::max(std::abs(tc.Omega1()) * tc.R1(), std::abs(tc.Omega2()) * tc.R2());
  double e2 = 0.0, einf = 0.0;
  int used = 0;
  std::vector<std::vector<double>> rows;
  for (int b = 0; b < rings; ++b) {
    if (n[b] == 0) continue;
    const double r = sum_r[b] / n[b], v = sum_v[b] / n[b];
    const double exact = t > 0 ? tc.velocity(r, t) : 0.0;
    const double e = std::abs(v - exact) / scale;
    e2 += e * e;
    einf = std::max(einf, e);
    ++used;
    rows.push_back({r, v, exact});
  }
  if (used == 0) in.args.fail("r_inner", "no fluid between r_inner and r_outer");
  in.emit({"r", "v_theta", "exact"}, rows);
  return norm == "l2" ? std::sqrt(e2 / used) : einf;
}

// |mean torque on the inner cylinder (a body) - (-4 pi mu B)| / (4 pi mu |B|) over a window.
double couette_torque_error(MeasureInput& in) {
  const analytic::TaylorCouette tc = series_of(in);
  const std::string body = in.args.text("body", "inner");
  const Window w = read_window(in.args);
  const RunOutput& run = in.run();
  const double mu = run.config().fluid.mu;
  const double exact = -4.0 * 3.14159265358979323846 * mu * tc.B();
  const auto t = run.column("time");
  const auto T = run.column(body + ".torque");
  double sum = 0.0;
  int n = 0;
  std::vector<std::vector<double>> rows;
  for (std::size_t k = 0; k < t.size(); ++k) {
    rows.push_back({t[k], T[k], exact});
    if (w.contains(t[k])) { sum += T[k]; ++n; }
  }
  if (n == 0) in.args.fail("window", "no samples in the window");
  in.emit({"time", "torque", "steady_exact"}, rows);
  return std::abs(sum / n - exact) / std::abs(exact);
}

}  // namespace particula::verify
