#include "io/checkpoint.hpp"

#include <stdexcept>

#include "io/atomic_file.hpp"
#include "io/h5.hpp"

namespace particula {

namespace {

void write_solid(H5Writer& h, const std::string& g, const SolidParticles& s) {
  h.group(g);
  h.write(g + "/x", s.x);
  h.write(g + "/v", s.v);
  h.write(g + "/a_wall", s.a_wall);
  h.write(g + "/omega", s.omega);
  h.write(g + "/volume", s.volume);
  h.write(g + "/p", s.p);
  h.write(g + "/rho", s.rho);
  h.write(g + "/v_ghost", s.v_ghost);
  h.write(g + "/tau", s.tau);
}

void read_solid(const H5Reader& h, const std::string& g, SolidParticles& s) {
  s.x = h.vecs(g + "/x");
  s.v = h.vecs(g + "/v");
  s.a_wall = h.vecs(g + "/a_wall");
  s.omega = h.doubles(g + "/omega");
  s.volume = h.doubles(g + "/volume");
  s.p = h.doubles(g + "/p");
  s.rho = h.doubles(g + "/rho");
  s.v_ghost = h.vecs(g + "/v_ghost");
  s.tau = h.mats(g + "/tau");
}

std::string join(const std::vector<std::string>& v) {
  std::string s;
  for (const auto& x : v) s += x + '\n';
  return s;
}

}  // namespace

void write_checkpoint(const std::filesystem::path& path, const State& s, const CheckpointMeta& meta) {
  AtomicFile out(path);
  {
    H5Writer h(out.temp_path());
    h.attribute("time", s.time);
    h.attribute("step", static_cast<std::uint64_t>(s.step));
    h.attribute("dt", s.dt);
    h.attribute("case_path", meta.case_path);
    h.attribute("case_text", meta.case_text);
    h.attribute("overrides", join(meta.overrides));
    h.attribute("next_sample", meta.next_sample);
    h.attribute("snapshot_count", meta.snapshot_count);
    const auto& F = s.fluid;
    h.group("fluid");
    h.write("fluid/x", F.x);
    h.write("fluid/v", F.v);
    h.write("fluid/a", F.a);
    h.write("fluid/m", F.m);
    h.write("fluid/rho", F.rho);
    h.write("fluid/drho", F.drho);
    h.write("fluid/p", F.p);
    h.write("fluid/tau", F.tau);
    h.write("fluid/id", F.id);
    write_solid(h, "wall", s.walls);
    write_solid(h, "body", s.body_particles);
    h.write("body/body_id", s.body_particles.body);
    h.write("body/r_body", s.body_particles.r_body);
    h.write("body/m", s.body_particles.m);
    h.write("body/force", s.body_particles.force);
    h.group("rigid");
    std::vector<double> scalars;
    for (const auto& b : s.bodies) {
      const double v[] = {b.mass, b.inertia, b.fixed ? 1.0 : 0.0, b.X.x(), b.X.y(), b.V.x(), b.V.y(),
                          b.A.x(), b.A.y(), b.theta, b.omega, b.alpha, b.fluid_force.x(), b.fluid_force.y(),
                          b.contact_force.x(), b.contact_force.y(), b.torque,
                          static_cast<double>(b.first), static_cast<double>(b.count),
                          b.external_force.x(), b.external_force.y(), b.external_torque};
      scalars.insert(scalars.end(), std::begin(v), std::end(v));
    }
    h.write("rigid/state", scalars);
    std::string names;
    for (const auto& b : s.bodies) names += b.name + '\n';
    h.attribute("body_names", names);
    h.close();
  }
  out.commit();
}

State read_checkpoint(const std::filesystem::path& path, CheckpointMeta& meta) {
  H5Reader h(path.string());
  State s;
  s.time = h.number_attribute("time");
  s.step = h.count_attribute("step");
  s.dt = h.number_attribute("dt");
  meta.case_path = h.text_attribute("case_path");
  meta.case_text = h.text_attribute("case_text");
  meta.overrides.clear();
  {
    const std::string o = h.text_attribute("overrides");
    std::size_t start = 0;
    while (start < o.size()) {
      const auto nl = o.find('\n', start);
      meta.overrides.push_back(o.substr(start, nl - start));
      start = nl == std::string::npos ? o.size() : nl + 1;
    }
  }
  meta.next_sample = h.count_attribute("next_sample");
  meta.snapshot_count = h.count_attribute("snapshot_count");
  auto& F = s.fluid;
  F.x = h.vecs("fluid/x");
  F.v = h.vecs("fluid/v");
  F.a = h.vecs("fluid/a");
  F.m = h.doubles("fluid/m");
  F.rho = h.doubles("fluid/rho");
  F.drho = h.doubles("fluid/drho");
  F.p = h.doubles("fluid/p");
  F.tau = h.mats("fluid/tau");
  F.id = h.ints("fluid/id");
  F.grad_rho.assign(F.x.size(), Vec::Zero());  // derived: recomputed by every evaluation
  read_solid(h, "wall", s.walls);
  read_solid(h, "body", s.body_particles);
  s.body_particles.body = h.ints("body/body_id");
  s.body_particles.r_body = h.vecs("body/r_body");
  s.body_particles.m = h.doubles("body/m");
  s.body_particles.force = h.vecs("body/force");
  const auto scalars = h.doubles("rigid/state");
  const std::string names = h.text_attribute("body_names");
  constexpr std::size_t per = 22;
  if (scalars.size() % per != 0) throw std::runtime_error(path.string() + ": corrupt rigid/state");
  std::size_t start = 0;
  for (std::size_t k = 0; k < scalars.size() / per; ++k) {
    const double* v = &scalars[k * per];
    RigidBody b;
    const auto nl = names.find('\n', start);
    b.name = names.substr(start, nl - start);
    start = nl + 1;
    b.mass = v[0]; b.inertia = v[1]; b.fixed = v[2] != 0.0;
    b.X = Vec(v[3], v[4]); b.V = Vec(v[5], v[6]); b.A = Vec(v[7], v[8]);
    b.theta = v[9]; b.omega = v[10]; b.alpha = v[11];
    b.fluid_force = Vec(v[12], v[13]); b.contact_force = Vec(v[14], v[15]); b.torque = v[16];
    b.first = static_cast<std::size_t>(v[17]); b.count = static_cast<std::size_t>(v[18]);
    b.external_force = Vec(v[19], v[20]); b.external_torque = v[21];
    s.bodies.push_back(b);
  }
  return s;
}

}  // namespace particula
