#pragma once
// A case as plain values, every default filled in. Built from a TOML file by case_parser.hpp;
// the schema is documented in docs/case-files.md.
#include <optional>
#include <string>
#include <vector>

#include "case/case_keys.hpp"
#include "core/domain.hpp"
#include "physics/models.hpp"
#include "physics/tait.hpp"

namespace particula {

enum class ShapeKind { rectangle, circle, annulus, polygon, tank };

// A region of the plane. Rectangles are given by their lower and upper corners (before rotation
// about their centre by `angle`); a tank is the open-top box of walls around an inner rectangle,
// `layers` particles thick; circles and annuli may be filled on polar rings (polar = true).
struct Shape {
  ShapeKind kind = ShapeKind::rectangle;
  Vec lo = Vec::Zero(), hi = Vec::Zero();  // rectangle, tank (inner box)
  double angle = 0.0;                      // rectangle rotation [rad]
  Vec centre = Vec::Zero();                // circle, annulus
  double radius = 0.0;                     // circle
  double r_inner = 0.0, r_outer = 0.0;     // annulus
  std::vector<Vec> vertices;               // polygon, counter-clockwise
  bool polar = false;                      // circle/annulus: fill on rings
  int layers = 0;                          // tank: wall thickness in particles (0: from support)
  bool closed_top = false;                 // tank: close the top as well
  double thickness = 0.0;                  // tank: wall thickness [m], set when the scene is built

  Vec centroid() const;
  bool contains(const Vec& x) const;       // tank: inside the wall band
};

enum class FluidInit { rest, hydrostatic, rigid_rotation };

struct FluidRegion {
  Shape shape;
  FluidInit init = FluidInit::rest;
  double surface = 0.0;  // free-surface height for the hydrostatic start [m]
  Vec velocity = Vec::Zero();
  // rigid_rotation: v = velocity + omega e_z x (x - centre), p = pressure_at_centre +
  // rho0 omega^2 |x - centre|^2 / 2 (the pressure that balances the centripetal acceleration).
  double omega = 0.0;             // [rad/s]
  Vec centre = Vec::Zero();       // rotation centre [m]
  double pressure_at_centre = 0.0;  // [Pa]
};

enum class WallMotion { fixed, rotation };

struct WallSpec {
  Shape shape;
  WallMotion motion = WallMotion::fixed;
  Vec centre = Vec::Zero();  // rotation centre [m]
  double omega = 0.0;        // angular velocity [rad/s]; the wall keeps its place (symmetric walls)
};

struct BodySpec {
  std::string name;
  Shape shape;
  double density = 0.0;       // [kg/m^3]
  Vec velocity = Vec::Zero();
  double angular_velocity = 0.0;
  bool fixed = false;         // kinematic: keeps its initial velocity and angular velocity (a driven
                              // cylinder, a held obstacle) and still reports the loads on it
  bool density_relative_to_fluid = keys::body_density_relative.fallback != 0.0;  // see the key
};

// A pressure sensor on the fluid: a point, or a segment sampled at `points` evenly spaced points
// (both ends included) and averaged, as the finite face of a real sensor is. Each point reads the
// Shepard average of the fluid within the support of a kernel whose smoothing length is
// `smoothing` h; a point with no fluid in reach reads 0 and counts in the average (a dry sensor
// reads nothing). The conventions of published sensors (a face of some height, negative pressure
// clipped, a wider interpolation) are these keys, so that a case can state which it follows.
struct ProbeSpec {
  std::string name;
  Vec position = Vec::Zero();  // the point, or the segment's first end [m]
  Vec end = Vec::Zero();       // the segment's other end (a point probe: = position) [m]
  int points = 1;              // sample points along the segment
  Vec offset_dx = Vec::Zero(); // every point shifted by this many particle spacings (dx)
  double smoothing = keys::probe_smoothing.fallback;  // the interpolation's smoothing length over the run's h
  bool clip_negative = false;  // negative particle pressures read as 0 (a sensor that reads no tension)
};

// Every default below is its key's (case/case_keys.hpp).
struct FluidProperties {
  double rho0 = keys::rho0.fallback;   // [kg/m^3]
  double c_s = 0.0;                    // [m/s], required
  double gamma = keys::gamma.fallback;
  double mu = keys::mu.fallback;       // dynamic viscosity [Pa s]
  NegativePressure negative_pressure = NegativePressure::allow;
  double background_pressure = keys::background_pressure.fallback;  // [Pa], internal flows only
  TaitEOS eos() const { return {rho0, c_s, gamma, negative_pressure, background_pressure}; }
};

struct Numerics {
  double dx = 0.0;  // required
  double h_over_dx = keys::h_over_dx.fallback;
  std::string kernel{keys::kernel.fallback_text};
  DensityModel density = DensityModel::continuity;
  double density_diffusion = keys::density_diffusion.fallback;  // delta of the diffusion term
  std::string diffusion{keys::diffusion_model.fallback_text};  // a name of DensityDiffusionModels
  std::string viscosity{keys::viscosity.fallback_text};        // a name of ViscosityModels
  // Full stress only: coefficient of the particle-scale stabilisation, the Morris 1997 pair term
  // on the deviation of v_ij from the particles' own linear fields (docs/method.md); 0: the
  // paper's Eqs. (17)-(18) alone.
  double particle_scale_stabilisation = keys::particle_scale_stabilisation.fallback;
  double alpha = keys::artificial_alpha.fallback, beta = keys::artificial_beta.fallback;  // Monaghan 1992
  double artificial_solid_factor = keys::artificial_solid_factor.fallback;  // its factor for fluid-solid pairs
  WallCondition wall = WallCondition::no_slip;
  double cfl = keys::cfl.fallback, cfl_viscous = keys::cfl_viscous.fallback, cfl_force = keys::cfl_force.fallback;
  double dt_max = keys::dt_max.fallback;  // [s]
  double dt_min = keys::dt_min.fallback;  // [s], below this the run is declared unstable
  double h() const { return h_over_dx * dx; }
};

// Normal spring-dashpot contact between solid particles of different bodies (or a body and a
// wall), with Coulomb friction (sim/evaluate.cpp, contact_forces).
struct ContactModel {
  double stiffness = keys::contact_stiffness.fallback;  // per particle pair [N/m per m]; 0: m (c_s/h)^2
  double distance = keys::contact_distance.fallback;    // particle centres touch at distance * dx
  double restitution = keys::contact_restitution.fallback;
  double friction = keys::contact_friction.fallback;
  bool wet_film = true;  // contact.film: the fluid's pressure through a contact (physics/static_film_contact.hpp)
};

struct OutputSpec {
  double end_time = 1.0;   // [s], required
  double interval = 0.05;  // [s], end_time / 20 by default
  bool snapshots = keys::snapshots.fallback != 0.0;
};

struct StabilityLimits {
  double density_ratio_max = keys::density_ratio_max.fallback;  // rho/rho0 outside [1/max, max] stops the run
  double memory_gb = keys::memory_gb.fallback;  // the most memory a run may take; 0: 80 % of this machine's
  bool allow_overlaps = false;                  // bodies may overlap each other or a wall at the start
};

struct Case {
  std::string name;
  std::string description;
  // The family of flows whose numerics the case shares (docs/verification.md, "Numerics"): the
  // catalogue's cases of one family carry the same [numerics] but dx (a unit test holds them to it).
  std::string family;
  std::string source;        // the file it was read from
  FluidProperties fluid;
  Numerics numerics;
  Vec gravity = Vec(keys::gravity.fallback_vector[0], keys::gravity.fallback_vector[1]);
  std::optional<Domain> domain;  // none: the bounding box of the particles plus a margin
  std::vector<FluidRegion> fluid_regions;
  std::vector<WallSpec> walls;
  std::vector<BodySpec> bodies;
  std::vector<ProbeSpec> probes;
  ContactModel contact;
  OutputSpec output;
  StabilityLimits limits;
  std::string resolved_toml;  // the case with every default filled, as TOML
};

}  // namespace particula
