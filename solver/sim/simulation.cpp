#include "sim/simulation.hpp"

#include <algorithm>

#include "bodies/rigid_motion.hpp"
#include "core/parallel.hpp"
#include "core/particle_fields.hpp"
#include "sim/stability.hpp"

namespace particula {

Simulation::Simulation(const Case& c, Domain domain, State state, Start start)
    : case_(c), models_(make_models(c)), domain_(domain), state_(std::move(state)) {
  if (start == Start::fresh) initialise();
  else build_neighbours(models_, domain_, state_, neighbours_);
}

void Simulation::initialise() {
  // Two evaluations: the first sets the ghost densities that density summation reads.
  evaluate(models_, domain_, state_, neighbours_, scratch_, 0.0);
  evaluate(models_, domain_, state_, neighbours_, scratch_, 0.0);
  for (auto& b : state_.bodies) place_body_particles(b, state_.body_particles);
  state_.dt = stable_time_step(models_, state_);
  check_stability(models_, domain_, state_);
}

void Simulation::update_case(const Case& c) {
  case_ = c;
  models_ = make_models(c);
  state_.dt = stable_time_step(models_, state_);
}

void Simulation::step(double dt_limit) {
  PhaseClock clock;
  const double dt = std::min(state_.dt, dt_limit);
  const double half = 0.5 * dt;
  auto& F = state_.fluid;
  const std::int64_t n = static_cast<std::int64_t>(F.size());

  // kick (half) and drift; the density (continuity) is drifted inside evaluate()
#pragma omp parallel for if (team_for_light_loop(n)) schedule(static, chunk_for(n))
  for (std::int64_t i = 0; i < n; ++i) {
    F.v[i] += half * F.a[i];
    F.x[i] = domain_.wrap(F.x[i] + dt * F.v[i]);
  }
  for (auto& b : state_.bodies) {
    if (!b.fixed) {
      b.V += half * b.A;
      b.omega += half * b.alpha;
    }
    b.X += dt * b.V;
    b.theta += dt * b.omega;
    place_body_particles(b, state_.body_particles);
  }
  state_.time += dt;
  clock.lap(scratch_.times.integration);

  evaluate(models_, domain_, state_, neighbours_, scratch_, dt);
  PhaseClock after;

  // kick (half)
#pragma omp parallel for if (team_for_light_loop(n)) schedule(static, chunk_for(n))
  for (std::int64_t i = 0; i < n; ++i) F.v[i] += half * F.a[i];
  for (auto& b : state_.bodies) {
    if (b.fixed) continue;
    b.V += half * b.A;
    b.omega += half * b.alpha;
    place_body_particles(b, state_.body_particles);
  }
  ++state_.step;
  state_.dt = stable_time_step(models_, state_);
  check_stability(models_, domain_, state_);
  after.lap(scratch_.times.integration);
}

std::size_t Simulation::pair_interactions() const {
  const auto& N = neighbours_;
  return N.ff.pairs() + N.fw.pairs() + N.fb.pairs() + N.wf.pairs() + N.bf.pairs();
}

namespace {
template <class T>
std::size_t held(const std::vector<T>& v) { return v.capacity() * sizeof(T); }
}  // namespace

std::size_t Simulation::memory_bytes() const {
  const auto& N = neighbours_;
  const auto& X = scratch_;
  std::size_t b = set_bytes(state_.fluid) + set_bytes(state_.walls) + set_bytes(state_.body_particles);
  b += N.fluid.bytes() + N.walls.bytes() + N.bodies.bytes();
  b += N.ff.bytes() + N.fw.bytes() + N.fb.bytes() + N.wf.bytes() + N.bf.bytes();
  b += held(X.contact) + held(X.moment) + held(X.shepard_walls) + held(X.shepard_bodies) + held(X.grad_v) +
       set_bytes(X.reorder);
  for (const Reciprocals* r : {&X.fluid_recip, &X.wall_recip, &X.body_recip}) b += held(r->inv_rho) + held(r->p_rho) + held(r->packed);
  return b;
}

Energy Simulation::energy() const {
  Energy e;
  const auto& F = state_.fluid;
  const Vec& g = models_.gravity;
  for (std::size_t i = 0; i < F.size(); ++i) {
    e.kinetic += 0.5 * F.m[i] * F.v[i].squaredNorm();
    e.potential -= F.m[i] * g.dot(F.x[i]);
  }
  for (const auto& b : state_.bodies) {
    e.kinetic += 0.5 * b.mass * b.V.squaredNorm() + 0.5 * b.inertia * b.omega * b.omega;
    e.potential -= b.mass * g.dot(b.X);
  }
  return e;
}

ProbeSample Simulation::sample(const ProbeSpec& probe) const {
  const auto& F = state_.fluid;
  const bool clip = probe.clip_negative;
  // The probe's own kernel: the run's, with the probe's smoothing length.
  Kernel wide = models_.kernel;
  const bool own_kernel = probe.smoothing != 1.0;
  if (own_kernel) make_kernel(case_.numerics.kernel, probe.smoothing * models_.h, wide);
  const double radius = own_kernel ? support_radius(wide) : models_.support;
  ProbeSample mean;
  const int n = std::max(1, probe.points);
  for (int k = 0; k < n; ++k) {
    const double s = n > 1 ? static_cast<double>(k) / (n - 1) : 0.0;
    const Vec x = domain_.wrap(probe.position + s * (probe.end - probe.position) + models_.dx * probe.offset_dx);
    double sw = 0.0, sp = 0.0;
    Vec sv = Vec::Zero();
    auto add = [&](std::uint32_t j, double w) {
      w *= F.m[j] / F.rho[j];
      sw += w;
      sp += w * (clip ? std::max(0.0, F.p[j]) : F.p[j]);
      sv += w * F.v[j];
    };
    std::visit(
        [&](const auto& W) {
          if (!own_kernel) {
            neighbours_.fluid.for_each_neighbour(x, radius, [&](std::uint32_t j, const Vec&, double r) { add(j, W.W(r)); });
            return;
          }
          // A support wider than the cell list's: every fluid particle is a candidate.
          for (std::size_t j = 0; j < F.size(); ++j) {
            const double r = domain_.separation(x, F.x[j]).norm();
            if (r < radius) add(static_cast<std::uint32_t>(j), W.W(r));
          }
        },
        wide);
    if (sw > 0.0) {
      mean.p += sp / sw;
      mean.v += sv / sw;
      mean.wet = true;
    }
  }
  mean.p /= n;
  mean.v /= n;
  return mean;
}

ProbeSample Simulation::sample(const Vec& x) const {
  // Shepard interpolation over fluid neighbours: p = sum p_j W V_j / sum W V_j.
  ProbeSample s;
  const auto& F = state_.fluid;
  double sw = 0.0;
  std::visit(
      [&](const auto& W) {
        neighbours_.fluid.for_each_neighbour(domain_.wrap(x), models_.support, [&](std::uint32_t j, const Vec&, double r) {
          const double w = W.W(r) * F.m[j] / F.rho[j];
          sw += w;
          s.p += w * F.p[j];
          s.v += w * F.v[j];
        });
      },
      models_.kernel);
  if (sw > 0.0) {
    s.p /= sw;
    s.v /= sw;
    s.wet = true;
  }
  return s;
}

}  // namespace particula
