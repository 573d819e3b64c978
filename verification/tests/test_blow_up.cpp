// Blow-up detection: each check in sim/stability.cpp is provoked through the public API (the
// case text, Simulation::mutable_state(), check_stability()) and must throw UnstableRun naming
// the check, the set, the particle and the step. A run through run_case that goes unstable
// returns ok = false and leaves snapshots/failed.h5 beside the earlier snapshots.
#define BOOST_TEST_MODULE blow_up
#include <boost/test/unit_test.hpp>

#include <unistd.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <limits>
#include <string>

#include <nlohmann/json.hpp>

#include "case/case_parser.hpp"
#include "run/start.hpp"
#include "io/h5.hpp"
#include "run/mach_watch.hpp"
#include "run/runner.hpp"
#include "sim/simulation.hpp"
#include "sim/stability.hpp"
#include "test_support.hpp"

using namespace particula;

namespace {

const double nan_value = std::numeric_limits<double>::quiet_NaN();

Simulation small(const std::string& numerics = "", const std::string& extra = "") {
  return start_simulation(parse_case(test::small_scene(numerics) + extra, "small_scene"));
}

// Runs f, which must throw UnstableRun; returns it for the field checks.
template <class F>
UnstableRun expect_unstable(F&& f) {
  try {
    f();
  } catch (const UnstableRun& e) {
    BOOST_TEST_MESSAGE(e.what());
    return e;
  }
  BOOST_FAIL("no UnstableRun thrown");
  throw std::logic_error("unreachable");
}

// The particle index of a fluid particle in the middle of the column (not index 0, so that a
// report of particle 0 by default would be caught).
std::size_t middle(const Simulation& sim) { return sim.state().fluid.size() / 2; }

}  // namespace

BOOST_AUTO_TEST_CASE(a_stable_run_does_not_trip_any_check) {
  Simulation sim = small();
  for (int k = 0; k < 20; ++k) sim.step();
  BOOST_TEST(sim.state().step == 20u);
  BOOST_CHECK_NO_THROW(check_stability(sim.models(), sim.domain(), sim.state()));
}

BOOST_AUTO_TEST_CASE(nan_velocity_is_reported_with_its_particle) {
  Simulation sim = small();
  for (int k = 0; k < 3; ++k) sim.step();
  const std::size_t i = middle(sim);
  sim.mutable_state().fluid.v[i].x() = nan_value;
  // Checked directly: the injected particle, the current step.
  const UnstableRun direct = expect_unstable([&] { check_stability(sim.models(), sim.domain(), sim.state()); });
  BOOST_TEST(direct.check == "non-finite value");
  BOOST_TEST(direct.set == "fluid");
  BOOST_TEST(direct.particle == i);
  BOOST_TEST(direct.step == 3u);
  // Through a step: the NaN spreads only to neighbours within one step, and the lowest failing
  // index is reported, so the named particle is i or one of its neighbours.
  const UnstableRun stepped = expect_unstable([&] { sim.step(); });
  BOOST_TEST(stepped.check == "non-finite value");
  BOOST_TEST(stepped.set == "fluid");
  BOOST_TEST(stepped.step == 4u);
  BOOST_TEST(stepped.particle <= i);
  BOOST_TEST(!std::isfinite(sim.state().fluid.v[stepped.particle].x() + sim.state().fluid.v[stepped.particle].y() +
                            sim.state().fluid.x[stepped.particle].x() + sim.state().fluid.x[stepped.particle].y() +
                            sim.state().fluid.rho[stepped.particle]));
  const Vec d = sim.state().fluid.x[i] - sim.state().fluid.x[stepped.particle];
  BOOST_TEST((stepped.particle == i || !std::isfinite(d.x()) || d.norm() < 3.0 * sim.models().h));
  BOOST_TEST(std::string(stepped.what()).find("step 4") != std::string::npos);
}

BOOST_AUTO_TEST_CASE(nan_density_and_position_are_reported) {
  Simulation sim = small();
  const std::size_t i = middle(sim);
  sim.mutable_state().fluid.rho[i] = std::numeric_limits<double>::infinity();
  UnstableRun e = expect_unstable([&] { check_stability(sim.models(), sim.domain(), sim.state()); });
  BOOST_TEST(e.check == "non-finite value");
  BOOST_TEST(e.particle == i);
  BOOST_TEST(e.step == 0u);
  sim.mutable_state().fluid.rho[i] = sim.models().eos.rho0;
  sim.mutable_state().fluid.x[i + 1].y() = nan_value;
  e = expect_unstable([&] { check_stability(sim.models(), sim.domain(), sim.state()); });
  BOOST_TEST(e.check == "non-finite value");
  BOOST_TEST(e.particle == i + 1);
}

BOOST_AUTO_TEST_CASE(huge_time_step_blows_up_on_the_next_step) {
  Simulation sim = small();
  sim.step();
  // A step of one second (the natural one is ~1e-3 s): the column falls ~5 m in one drift.
  sim.mutable_state().dt = 1.0;
  const UnstableRun e = expect_unstable([&] { sim.step(); });
  BOOST_TEST(e.step == 2u);
  BOOST_TEST(e.set == "fluid");
  // The continuity density of particle id 0 (a corner of the column) turns negative first; the
  // index names it in the failing step's order (the set is sorted by cell every step).
  BOOST_TEST(e.check == "density out of range");
  BOOST_TEST(e.id == 0);
  BOOST_TEST(sim.state().fluid.id[e.particle] == 0);
  BOOST_TEST(sim.state().fluid.rho[e.particle] < 0.0);
  BOOST_TEST(e.time == sim.state().time);
  BOOST_TEST(e.time > 1.0);
}

BOOST_AUTO_TEST_CASE(huge_time_step_from_the_case_file) {
  // cfl = 1 with a tiny sound speed and no step cap: the step the limits allow is large.
  std::string text = test::small_scene("cfl = 1.0\ncfl_force = 1.0\ncfl_viscous = 1.0\ndt_max = 100.0\n");
  const auto at = text.find("sound_speed = 20.0");
  BOOST_REQUIRE(at != std::string::npos);
  text.replace(at, std::string("sound_speed = 20.0").size(), "sound_speed = 0.001");
  // At rest, not hydrostatic: with c = 0.001 m/s the hydrostatic density would be out of the band.
  const auto init = text.find("initial = \"hydrostatic\"\nsurface = 0.8");
  BOOST_REQUIRE(init != std::string::npos);
  text.replace(init, std::string("initial = \"hydrostatic\"\nsurface = 0.8").size(), "initial = \"rest\"");
  Simulation sim = start_simulation(parse_case(text, "small_scene"));
  const UnstableRun e = expect_unstable([&] {
    for (int k = 0; k < 50; ++k) sim.step();
  });
  BOOST_TEST(e.set == "fluid");
  // The first step (~0.08 s, capped by cfl_force) compresses the bottom corner past the band.
  BOOST_TEST(e.step == 1u);
  BOOST_TEST(e.step == sim.state().step);
  BOOST_TEST(sim.state().time > 0.05);
  BOOST_TEST(e.check == "density out of range");
  BOOST_TEST(e.id == 0);
}

BOOST_AUTO_TEST_CASE(particle_outside_the_domain_is_reported) {
  Simulation sim = small();
  sim.step();
  const std::size_t i = middle(sim);
  const std::int32_t id = sim.state().fluid.id[i];
  sim.mutable_state().fluid.x[i] = sim.domain().hi + Vec::Constant(0.5);
  UnstableRun e = expect_unstable([&] { check_stability(sim.models(), sim.domain(), sim.state()); });
  BOOST_TEST(e.check == "left the domain");
  BOOST_TEST(e.set == "fluid");
  BOOST_TEST(e.particle == i);
  BOOST_TEST(e.id == id);
  BOOST_TEST(e.step == 1u);
  // Far below the box: a step does not bring it back (no wall is there); the step sorts the set
  // by cell, so the report names it by id, and its index in the new order points at it.
  sim.mutable_state().fluid.x[i] = sim.domain().lo - Vec::Constant(10.0);
  sim.mutable_state().fluid.v[i] = Vec::Zero();
  e = expect_unstable([&] { sim.step(); });
  BOOST_TEST(e.check == "left the domain");
  BOOST_TEST(e.set == "fluid");
  BOOST_TEST(e.id == id);
  BOOST_TEST(sim.state().fluid.id[e.particle] == id);
  BOOST_TEST(e.step == 2u);
}

BOOST_AUTO_TEST_CASE(density_out_of_the_band_is_reported) {
  Simulation sim = small();
  sim.step();
  const std::size_t i = middle(sim);
  const double rho0 = sim.models().eos.rho0;
  const double r = sim.models().density_ratio_max;
  BOOST_TEST(r == 1.3);
  // Above the band.
  sim.mutable_state().fluid.rho[i] = rho0 * r * 1.01;
  UnstableRun e = expect_unstable([&] { check_stability(sim.models(), sim.domain(), sim.state()); });
  BOOST_TEST(e.check == "density out of range");
  BOOST_TEST(e.set == "fluid");
  BOOST_TEST(e.particle == i);
  BOOST_TEST(e.step == 1u);
  // Below the band (continuity density: the lower bound applies).
  sim.mutable_state().fluid.rho[i] = rho0 / r * 0.99;
  e = expect_unstable([&] { check_stability(sim.models(), sim.domain(), sim.state()); });
  BOOST_TEST(e.check == "density out of range");
  BOOST_TEST(e.particle == i);
  // Just inside the band passes.
  sim.mutable_state().fluid.rho[i] = rho0 * r * 0.999;
  BOOST_CHECK_NO_THROW(check_stability(sim.models(), sim.domain(), sim.state()));
  // Through a step: a particle at twice rho0 is still out of the band one step later.
  sim.mutable_state().fluid.rho[i] = 2.0 * rho0;
  e = expect_unstable([&] { sim.step(); });
  BOOST_TEST(e.check == "density out of range");
  BOOST_TEST(e.particle == i);
  BOOST_TEST(e.step == 2u);
}

BOOST_AUTO_TEST_CASE(low_density_is_accepted_with_summation) {
  Simulation sim = small("density = \"summation\"\n");
  const std::size_t i = middle(sim);
  sim.mutable_state().fluid.rho[i] = sim.models().eos.rho0 * 0.5;
  BOOST_CHECK_NO_THROW(check_stability(sim.models(), sim.domain(), sim.state()));
  sim.mutable_state().fluid.rho[i] = sim.models().eos.rho0 * 1.5;
  const UnstableRun e = expect_unstable([&] { check_stability(sim.models(), sim.domain(), sim.state()); });
  BOOST_TEST(e.check == "density out of range");
  BOOST_TEST(e.particle == i);
}

BOOST_AUTO_TEST_CASE(dt_floor_above_the_natural_step) {
  // The natural step is ~ cfl h / c = 0.25 * 0.065 / 20 ~ 8e-4 s; a floor of 0.1 s trips at
  // once: the simulation is checked when it is built (step 0).
  const UnstableRun e = expect_unstable([&] { small("dt_min = 0.1\n"); });
  BOOST_TEST(e.check == "time step collapsed");
  BOOST_TEST(e.set == "fluid");
  BOOST_TEST(e.particle == 0u);
  BOOST_TEST(e.step == 0u);
  BOOST_TEST(std::string(e.what()).find("numerics.dt_min") != std::string::npos);
  // And directly: a state whose next step is below the floor.
  Simulation ok = small("dt_min = 1e-6\n");
  ok.step();
  ok.mutable_state().dt = 1e-7;
  const UnstableRun d = expect_unstable([&] { check_stability(ok.models(), ok.domain(), ok.state()); });
  BOOST_TEST(d.check == "time step collapsed");
  BOOST_TEST(d.step == 1u);
  ok.mutable_state().dt = nan_value;  // a NaN step is below every floor
  BOOST_CHECK_THROW(check_stability(ok.models(), ok.domain(), ok.state()), UnstableRun);
}

BOOST_AUTO_TEST_CASE(body_faults_name_the_body) {
  Simulation sim = small();
  sim.step();
  BOOST_REQUIRE(sim.state().bodies.size() == 1u);
  sim.mutable_state().bodies[0].omega = nan_value;
  UnstableRun e = expect_unstable([&] { check_stability(sim.models(), sim.domain(), sim.state()); });
  BOOST_TEST(e.check == "non-finite value");
  BOOST_TEST(e.set == "body");
  BOOST_TEST(e.particle == 0u);
  BOOST_TEST(e.step == 1u);
  BOOST_TEST(std::string(e.what()).find("'box'") != std::string::npos);
  sim.mutable_state().bodies[0].omega = 0.0;
  sim.mutable_state().bodies[0].X = sim.domain().hi + Vec::Constant(1.0);
  e = expect_unstable([&] { check_stability(sim.models(), sim.domain(), sim.state()); });
  BOOST_TEST(e.check == "left the domain");
  BOOST_TEST(e.set == "body");
  BOOST_TEST(e.particle == 0u);
}

BOOST_AUTO_TEST_CASE(unstable_run_case_leaves_failed_snapshot_beside_earlier_ones) {
  namespace fs = std::filesystem;
  const fs::path dir = fs::temp_directory_path() / ("particula_blow_up_" + std::to_string(::getpid()));
  fs::remove_all(dir);
  fs::create_directories(dir);
  // A floor under the natural step at rest (~8.1e-4 s): the step shrinks as the column falls and
  // gains speed (7.5e-4 s at t = 0.1 s, 7.3e-4 s at t = 0.12 s), and the run stops after the
  // output times 0, 0.05 and 0.1 s.
  const fs::path case_file = dir / "small_scene.toml";
  std::ofstream(case_file) << test::small_scene("dt_min = 7.4e-4\n");
  RunOptions o;
  o.case_path = case_file.string();
  o.out = dir / "out";
  o.progress = false;
  const RunSummary s = run_case(o);
  BOOST_TEST(!s.ok);
  BOOST_TEST(s.message.find("time step collapsed") != std::string::npos, s.message);
  BOOST_TEST(s.time > 0.1);
  BOOST_TEST(s.time < 0.2);
  const fs::path failed = o.out / "snapshots" / "failed.h5";
  BOOST_REQUIRE(fs::exists(failed));
  H5Reader r(failed.string());
  const std::string status = r.text_attribute("status");
  BOOST_TEST(status.rfind("failed", 0) == 0u, status);
  BOOST_TEST(status.find("time step collapsed") != std::string::npos);
  BOOST_TEST(fs::exists(o.out / "snapshots" / "snap_000000.h5"));
  BOOST_TEST(fs::exists(o.out / "checkpoint.h5"));
  BOOST_TEST(fs::exists(o.out / "series.csv"));
  int earlier = 0;
  for (const auto& f : fs::directory_iterator(o.out / "snapshots")) {
    const std::string name = f.path().filename().string();
    BOOST_TEST(name.find(".part") == std::string::npos, name);
    if (name.rfind("snap_", 0) == 0) {
      ++earlier;
      BOOST_TEST(H5Reader(f.path().string()).text_attribute("status") == "ok");
    }
  }
  BOOST_TEST_MESSAGE("earlier snapshots: " << earlier << ", stopped at t = " << s.time);
  BOOST_TEST(earlier == 3);
  fs::remove_all(dir);
}

// The Mach watch (run/mach_watch.hpp): it keeps the largest M and warns once, naming the step,
// the time and the fastest particle, only when M passes 0.3.
BOOST_AUTO_TEST_CASE(mach_above_the_weakly_compressible_bound_warns_once) {
  Simulation sim = small();
  State& s = sim.mutable_state();
  MachWatch watch{sim.models().eos.c_s};
  for (auto& v : s.fluid.v) v = Vec::Zero();
  s.fluid.v[3] = Vec(0.0, -0.25 * watch.c_s);
  BOOST_TEST(watch.observe(s).empty());
  BOOST_TEST(watch.largest == 0.25, boost::test_tools::tolerance(1e-12));
  s.fluid.v[5] = Vec(0.3 * watch.c_s, 0.1 * watch.c_s);
  s.step = 17;
  s.time = 0.125;
  const std::string w = watch.observe(s);
  BOOST_TEST_MESSAGE(w);
  BOOST_TEST(w.find("Mach number 0.3162") != std::string::npos);
  BOOST_TEST(w.find("step 17, t = 0.125 s") != std::string::npos);
  BOOST_TEST(w.find("above 0.3") != std::string::npos);
  BOOST_TEST(w.find("(5-10 %)") != std::string::npos);
  BOOST_TEST(w.find("fluid particle " + std::to_string(s.fluid.id[5])) != std::string::npos);
  BOOST_TEST(w.find("fluid.sound_speed") != std::string::npos);
  s.fluid.v[5] = Vec(0.5 * watch.c_s, 0.0);
  BOOST_TEST(watch.observe(s).empty());  // once
  BOOST_TEST(watch.largest == 0.5, boost::test_tools::tolerance(1e-12));
  MachWatch resumed{watch.c_s};  // a restart goes on from the checkpoint's largest value
  resumed.resume(watch.largest);
  BOOST_TEST(resumed.observe(s).empty());
  BOOST_TEST(resumed.largest == 0.5, boost::test_tools::tolerance(1e-12));
}

// run.json records the largest Mach number, and a restart carries it through the checkpoint.
BOOST_AUTO_TEST_CASE(the_largest_mach_number_is_in_the_manifest_and_survives_a_restart) {
  const std::filesystem::path dir = std::filesystem::temp_directory_path() / ("particula_mach_" + std::to_string(getpid()));
  std::filesystem::remove_all(dir);
  const std::string case_file = (dir.string() + ".toml");
  {
    std::ofstream f(case_file);
    f << test::small_scene();
  }
  auto largest = [&]() {
    std::ifstream f(dir / "run.json");
    return nlohmann::json::parse(f).at("largest_mach").get<double>();
  };
  RunOptions o;
  o.case_path = case_file;
  o.out = dir;
  o.progress = false;
  const double end = parse_case(test::small_scene(), "small_scene").output.end_time;
  o.stop_after = 0.5 * end;
  BOOST_REQUIRE(run_case(o).ok);
  const double half = largest();
  BOOST_TEST(half > 0.0);
  RunOptions r = o;
  r.restart = true;
  r.stop_after = -1.0;
  BOOST_REQUIRE(run_case(r).ok);
  BOOST_TEST(largest() >= half);
  std::filesystem::remove_all(dir);
  std::filesystem::remove(case_file);
}
