#pragma once
// Particle stores as structures of arrays. Fluid, wall and body particles are distinct sets of
// distinct types; a pair loop is written for a pair of sets, never with a flag tested inside.
// Units: SI, 2D quantities per unit depth (mass in kg/m, force in N/m).
#include <cstddef>
#include <cstdint>
#include <vector>

#include "core/dimension.hpp"

namespace particula {

struct FluidParticles {
  std::vector<Vec> x;        // position [m]
  std::vector<Vec> v;        // velocity [m/s]
  std::vector<Vec> a;        // acceleration from the last force evaluation [m/s^2]
  std::vector<double> m;     // mass [kg/m]
  std::vector<double> rho;   // density [kg/m^3]
  std::vector<double> drho;  // density rate from the last evaluation [kg/m^3/s]
  std::vector<double> p;     // pressure [Pa]
  std::vector<Mat> tau;      // viscous stress (full-stress model only) [Pa]
  std::vector<Vec> grad_rho; // renormalised density gradient (Antuono et al. 2010 diffusion) [kg/m^4]
  // A particle's name for its life: the set is reordered by cell as it moves, so the index of a
  // particle changes from step to step; its id does not (0..n-1 in the order the scene made them).
  std::vector<std::int32_t> id;

  std::size_t size() const { return x.size(); }
  void resize(std::size_t n) {
    x.resize(n, Vec::Zero()); v.resize(n, Vec::Zero()); a.resize(n, Vec::Zero());
    m.resize(n, 0.0); rho.resize(n, 0.0); drho.resize(n, 0.0); p.resize(n, 0.0);
    tau.resize(n, Mat::Zero()); grad_rho.resize(n, Vec::Zero()); id.resize(n, 0);
  }
};

// Wall and body particles act on the fluid as ghost fluid particles (paper, section 5): their
// pressure, density, velocity and stress are extrapolated from the fluid around them
// (Adami, Hu & Adams 2012).
struct SolidParticles {
  std::vector<Vec> x;         // position [m]
  std::vector<Vec> v;         // the solid's own velocity [m/s]
  std::vector<Vec> a_wall;    // the solid's own acceleration, for the pressure extrapolation
  std::vector<double> omega;  // angular velocity of the solid's rigid motion [1/s] (0 for a fixed wall)
  std::vector<double> volume; // dx^2 [m^2]
  // ghost state, recomputed each evaluation
  std::vector<double> p;      // [Pa]
  std::vector<double> rho;    // [kg/m^3]
  std::vector<Vec> v_ghost;   // no-slip: 2 v - (fluid average); free-slip: v [m/s]
  std::vector<Mat> tau;       // Shepard average of the fluid stress [Pa]

  std::size_t size() const { return x.size(); }
  void resize(std::size_t n) {
    x.resize(n, Vec::Zero()); v.resize(n, Vec::Zero()); a_wall.resize(n, Vec::Zero()); omega.resize(n, 0.0);
    volume.resize(n, 0.0); p.resize(n, 0.0); rho.resize(n, 0.0);
    v_ghost.resize(n, Vec::Zero()); tau.resize(n, Mat::Zero());
  }
};

struct WallParticles : SolidParticles {};

struct BodyParticles : SolidParticles {
  std::vector<std::int32_t> body;  // index of the rigid body the particle belongs to
  std::vector<Vec> r_body;         // offset from the body's centre of mass in the body frame [m]
  std::vector<double> m;           // the solid's own mass [kg/m] (rho_s dx^2)
  std::vector<Vec> force;          // fluid + contact force on the particle [N/m]

  void resize(std::size_t n) {
    SolidParticles::resize(n);
    body.resize(n, 0); r_body.resize(n, Vec::Zero()); m.resize(n, 0.0);
    force.resize(n, Vec::Zero());
  }
};

}  // namespace particula
