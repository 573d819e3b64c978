// The fluid's pressure through a contact (physics/static_film_contact.hpp): a 0.2 x 0.1 m block
// held on the floor of 0.52 m of water feels the buoyancy rho g A (Archimedes: the water reaches
// under it through the film) with contact.film = "wet", and with "sealed" (the coupling alone, no
// pressure between solids) only the load of the water above it, rho g (H - h) B downward. Held 2 dx above the floor, with water under it, it
// feels rho g A through the fluid and the solid pairs across the gap. The 2 % is the level the
// project set for a body at rest on the floor (reference/README.md).
#define BOOST_TEST_MODULE static_film
#include <boost/test/unit_test.hpp>

#include <cmath>
#include <string>

#include "case/case_parser.hpp"
#include "run/start.hpp"
#include "sim/simulation.hpp"

using namespace particula;

namespace {
constexpr double rho = 1000.0, g = 9.81, H = 0.52, width = 0.2, height = 0.1;

// The water and the numerics of the catalogue's bodies family, at spacing dx and sound speed c.
std::string bodies_family(double dx, double c) {
  return "[fluid]\nrho0 = 1000.0\nsound_speed = " + std::to_string(c) + "\nmu = 1.0e-3\n[numerics]\ndx = " +
         std::to_string(dx) + R"(
h_over_dx = 2.0
kernel = "wendland_c2"
density = "continuity"
viscosity = "full_stress"
artificial_alpha = 0.05
)";
}

// The block's fluid force after a number of steps, with its lower-left corner at (x0, y0).
Vec held_block_force(double x0, double y0, const std::string& film, int steps = 100) {
  const std::string text = bodies_family(0.02, 25.0) + R"(
[[fluid_region]]
lo = [0.0, 0.0]
hi = [1.0, 0.52]
initial = "hydrostatic"
surface = 0.52
[[wall]]
shape = "tank"
lo = [0.0, 0.0]
hi = [1.0, 1.0]
[[body]]
name = "block"
lo = [)" + std::to_string(x0) + ", " + std::to_string(y0) + R"(]
hi = [)" + std::to_string(x0 + width) + ", " + std::to_string(y0 + height) + R"(]
density = 2000.0
fixed = true
[contact]
film = ")" + film + R"("
[output]
end_time = 1.0
)";
  Simulation sim = start_simulation(parse_case(text, "held_block"));
  for (int k = 0; k < steps; ++k) sim.step();
  return sim.state().bodies.at(0).fluid_force;
}
}  // namespace

BOOST_AUTO_TEST_CASE(wet_film_carries_the_buoyancy) {
  const double buoyancy = rho * g * width * height;
  const Vec f = held_block_force(0.4, 0.0, "wet");
  BOOST_TEST(std::abs(f.y() - buoyancy) < 0.02 * buoyancy, "fluid force " << f.y() << " N/m, rho g A " << buoyancy);
  BOOST_TEST(std::abs(f.x()) < 0.02 * buoyancy);
}

BOOST_AUTO_TEST_CASE(sealed_contact_carries_the_water_above) {
  const double load = -rho * g * (H - height) * width;
  const Vec f = held_block_force(0.4, 0.0, "sealed");
  BOOST_TEST(std::abs(f.y() - load) < 0.02 * std::abs(load), "fluid force " << f.y() << " N/m, sealed " << load);
}

BOOST_AUTO_TEST_CASE(water_under_a_block_near_the_floor) {
  // 2 dx of water under the block: fluid and solid pairs across the gap, no film
  const double buoyancy = rho * g * width * height;
  const Vec f = held_block_force(0.4, 0.04, "wet");
  BOOST_TEST(std::abs(f.y() - buoyancy) < 0.02 * buoyancy, "fluid force " << f.y() << " N/m, rho g A " << buoyancy);
}

BOOST_AUTO_TEST_CASE(wet_film_whatever_the_registration) {
  // the block an eighth, a quarter and half a spacing along the floor from its particles, as the
  // run starts (its side faces are then off the fluid's lattice, and the flow that fills the gaps
  // moves the water)
  const double buoyancy = rho * g * width * height;
  for (const double offset : {0.0025, 0.005, 0.01}) {
    const Vec f = held_block_force(0.4 + offset, 0.0, "wet", 0);
    BOOST_TEST_CONTEXT("offset " << offset) {
      BOOST_TEST(std::abs(f.y() - buoyancy) < 0.02 * buoyancy, "fluid force " << f.y() << " N/m, rho g A " << buoyancy);
    }
  }
  // half a spacing across, the two floor particles under each face particle are as near: no side force
  BOOST_TEST(std::abs(held_block_force(0.41, 0.0, "wet", 0).x()) < 1e-6 * buoyancy);
}

BOOST_AUTO_TEST_CASE(wet_film_whatever_the_pressing) {
  // A face resting on the floor's particles slides into the troughs between them: half a spacing
  // across, (1 - sqrt(3)/2) dx below the line of their tops. The film's load is taken at the
  // contact distance, so it is there what it is on the crests. The film's part of the load is the
  // wet force less the sealed one at the same place (the water above and beside the block is
  // the same in both, and its lattice does not register with a top face lowered by the relief).
  const double dx = 0.02, relief = (1.0 - std::sqrt(3.0) / 2.0) * dx, x0 = 0.4 + 0.5 * dx;
  auto film_load = [&](double y0) { return held_block_force(x0, y0, "wet", 0).y() - held_block_force(x0, y0, "sealed", 0).y(); };
  const double crest = film_load(0.0), trough = film_load(-relief);
  BOOST_TEST(std::abs(trough - crest) < 0.02 * crest, "film's load " << trough << " N/m in the troughs, " << crest << " on the crests");
}

BOOST_AUTO_TEST_CASE(light_block_lifts_off_the_floor) {
  // A block of density 800 (48 x 24 mm) released on the floor of water 52 mm deep, dx = 4 mm
  // (light_body_on_floor's set-up at its coarse level). A regression guard, its threshold chosen
  // after the runs: 2 dx at 0.4 s lies between the model's 3.7 dx and the 0.25 dx it lifts with
  // the film's opening left open (a hover); with the sealed contact it stays down.
  auto lift = [](const std::string& film) {
    const std::string text = bodies_family(0.004, 7.2) + R"(
[[fluid_region]]
lo = [0.0, 0.0]
hi = [0.14, 0.052]
initial = "hydrostatic"
surface = 0.052
[[wall]]
shape = "tank"
lo = [0.0, 0.0]
hi = [0.14, 0.1]
[[body]]
name = "block"
lo = [0.046, 0.0]
hi = [0.094, 0.024]
density = 800.0
[contact]
film = ")" + film + R"("
[output]
end_time = 0.4
)";
    Simulation sim = start_simulation(parse_case(text, "light_block"));
    const double y0 = sim.state().bodies.at(0).X.y();
    while (sim.state().time < 0.4) sim.step();
    return (sim.state().bodies.at(0).X.y() - y0) / 0.004;
  };
  const double wet = lift("wet"), sealed = lift("sealed");
  BOOST_TEST(wet > 2.0, "lift " << wet << " dx");
  BOOST_TEST(sealed < 0.1, "lift " << sealed << " dx with the sealed contact");
}
