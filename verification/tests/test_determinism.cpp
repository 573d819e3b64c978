// Same input, same bits: a run on 1 and on 2 threads gives bitwise-equal states, and a run
// stopped at a checkpoint and restarted gives the same bits as an uninterrupted run.
#define BOOST_TEST_MODULE determinism
#include <boost/test/unit_test.hpp>

#include <omp.h>

#include <cstring>
#include <filesystem>
#include <fstream>

#include "case/case_parser.hpp"
#include "run/start.hpp"
#include "io/checkpoint.hpp"
#include "run/runner.hpp"
#include "sim/simulation.hpp"
#include "test_support.hpp"

using namespace particula;

namespace {
template <class T>
bool same_bits(const std::vector<T>& a, const std::vector<T>& b) {
  return a.size() == b.size() && std::memcmp(a.data(), b.data(), a.size() * sizeof(T)) == 0;
}
bool same_state(const State& a, const State& b) {
  bool ok = a.time == b.time && a.step == b.step && a.dt == b.dt;
  ok = ok && same_bits(a.fluid.x, b.fluid.x) && same_bits(a.fluid.v, b.fluid.v) && same_bits(a.fluid.rho, b.fluid.rho) &&
       same_bits(a.fluid.a, b.fluid.a) && same_bits(a.fluid.drho, b.fluid.drho);
  ok = ok && same_bits(a.walls.p, b.walls.p) && same_bits(a.body_particles.x, b.body_particles.x) &&
       same_bits(a.body_particles.force, b.body_particles.force);
  ok = ok && a.bodies.size() == b.bodies.size();
  for (std::size_t k = 0; ok && k < a.bodies.size(); ++k)
    ok = std::memcmp(&a.bodies[k].X, &b.bodies[k].X, sizeof(Vec)) == 0 && a.bodies[k].theta == b.bodies[k].theta &&
         std::memcmp(&a.bodies[k].V, &b.bodies[k].V, sizeof(Vec)) == 0;
  return ok;
}

State run_steps(const std::string& text, int threads, int steps) {
  omp_set_num_threads(threads);
  Simulation sim = start_simulation(parse_case(text, "small_scene"));
  for (int k = 0; k < steps; ++k) sim.step();
  return sim.state();
}
}  // namespace

BOOST_AUTO_TEST_CASE(one_and_two_threads_give_the_same_bits) {
  for (const std::string numerics : {"", "density = \"summation\"\nviscosity = \"morris1997\"\n"}) {
    const std::string text = test::small_scene(numerics);
    const State one = run_steps(text, 1, 120);
    const State two = run_steps(text, 2, 120);
    BOOST_TEST(same_state(one, two), "1 vs 2 threads differ (" << numerics << ")");
    // The run moved: equal states are not equal by doing nothing.
    const State start = run_steps(text, 1, 0);
    BOOST_TEST(!same_state(one, start));
  }
}

// The fluid-fluid momentum terms eight pairs at a time (AVX-512, where the processor has it) and
// one at a time give the same run, bit for bit: small_scene has the catalogue's models (the
// stabilised full stress with artificial viscosity), the ones with the AVX-512 version.
BOOST_AUTO_TEST_CASE(avx512_pair_terms_give_the_scalar_run) {
  const Case c = parse_case(test::small_scene(), "small_scene");
  BOOST_TEST(c.numerics.viscosity == "full_stress");
  BOOST_TEST(c.numerics.particle_scale_stabilisation > 0.0);
  BOOST_TEST(c.numerics.alpha > 0.0);
  omp_set_num_threads(2);
  auto run = [&](bool avx512) {
    Simulation sim = start_simulation(c);
    sim.use_avx512_pair_terms(avx512);
    for (int k = 0; k < 120; ++k) sim.step();
    return sim.state();
  };
  const State wide = run(true);
  BOOST_TEST(same_state(wide, run(false)));
  BOOST_TEST(!same_state(wide, run_steps(test::small_scene(), 1, 0)));
}

BOOST_AUTO_TEST_CASE(restart_continues_bit_for_bit) {
  namespace fs = std::filesystem;
  const fs::path dir = fs::temp_directory_path() / ("particula_restart_" + std::to_string(::getpid()));
  fs::remove_all(dir);
  fs::create_directories(dir);
  const fs::path case_file = dir / "small_scene.toml";
  std::ofstream(case_file) << test::small_scene();

  RunOptions whole;
  whole.case_path = case_file.string();
  whole.out = dir / "whole";
  whole.progress = false;
  BOOST_REQUIRE(run_case(whole).ok);

  RunOptions first = whole;
  first.out = dir / "split";
  first.stop_after = 0.1;
  BOOST_REQUIRE(run_case(first).ok);
  RunOptions second;
  second.out = dir / "split";
  second.restart = true;
  second.progress = false;
  BOOST_REQUIRE(run_case(second).ok);

  CheckpointMeta m1, m2;
  const State a = read_checkpoint(dir / "whole" / "checkpoint.h5", m1);
  const State b = read_checkpoint(dir / "split" / "checkpoint.h5", m2);
  BOOST_TEST(a.time == 0.2);
  BOOST_TEST(same_state(a, b), "restarted run differs from the uninterrupted one");
  // The series of the restarted run is the same too.
  std::ifstream s1(dir / "whole" / "series.csv"), s2(dir / "split" / "series.csv");
  const std::string t1((std::istreambuf_iterator<char>(s1)), {}), t2((std::istreambuf_iterator<char>(s2)), {});
  BOOST_TEST(t1 == t2);
  fs::remove_all(dir);
}
