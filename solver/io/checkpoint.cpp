#include "io/checkpoint.hpp"

#include <cstdio>
#include <stdexcept>

#include "io/atomic_file.hpp"
#include "core/checksum.hpp"
#include "core/particle_fields.hpp"
#include "io/h5.hpp"

namespace particula {

namespace {

// Every kept field of a set under group g, by its name in the set's field list; the derived
// fields are left out (the first evaluation after a restart recomputes them).
template <class Set>
void write_set(H5Writer& h, const std::string& g, const Set& s) {
  h.group(g);
  Set::for_each_field([&](const char* name, auto member, Kept kept) {
    if (kept == Kept::saved) h.write(g + "/" + name, s.*member);
  });
}

template <class Set>
void read_set(const H5Reader& h, const std::string& g, Set& s) {
  Set::for_each_field([&](const char* name, auto member, Kept kept) {
    if (kept == Kept::saved) h.read(g + "/" + name, s.*member);
  });
  // the derived fields: as a new particle's, sized like the rest
  const std::size_t n = s.x.size();
  Set::for_each_field([&](const char*, auto member, Kept kept) {
    auto& field = s.*member;
    using T = typename std::decay_t<decltype(field)>::value_type;
    if (kept == Kept::derived) field.assign(n, zero_value<T>());
    else if (field.size() != n) throw std::runtime_error(h.path() + ": " + g + ": fields of different lengths");
  });
}

template <class Set>
void checksum_set(Checksum& c, const Set& s) {
  Set::for_each_field([&](const char*, auto member, Kept kept) {
    if (kept == Kept::saved) c.field(s.*member);
  });
}

std::string checksum_of(const State& s, const CheckpointMeta& meta) {
  Checksum c;
  c.bytes(&s.time, sizeof s.time);
  c.bytes(&s.step, sizeof s.step);
  c.bytes(&s.dt, sizeof s.dt);
  checksum_set(c, s.fluid);
  checksum_set(c, s.walls);
  checksum_set(c, s.body_particles);
  for (const auto& b : s.bodies) {
    c.text(b.name);
    const double v[] = {b.mass, b.inertia, b.fixed ? 1.0 : 0.0, b.X.x(), b.X.y(), b.V.x(), b.V.y(),
                        b.A.x(), b.A.y(), b.theta, b.omega, b.alpha, b.fluid_force.x(), b.fluid_force.y(),
                        b.contact_force.x(), b.contact_force.y(), b.torque, static_cast<double>(b.first),
                        static_cast<double>(b.count), b.external_force.x(), b.external_force.y(), b.external_torque};
    c.bytes(v, sizeof v);
  }
  c.text(meta.case_path);
  c.text(meta.case_text);
  for (const auto& o : meta.overrides) c.text(o);
  c.bytes(&meta.next_sample, sizeof meta.next_sample);
  c.bytes(&meta.snapshot_count, sizeof meta.snapshot_count);
  c.bytes(&meta.largest_mach, sizeof meta.largest_mach);
  c.text(meta.revision);
  char hex[17];
  std::snprintf(hex, sizeof hex, "%016llx", static_cast<unsigned long long>(c.h));
  return hex;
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
    h.attribute("largest_mach", meta.largest_mach);
    h.attribute("revision", meta.revision);
    h.attribute("checksum", checksum_of(s, meta));
    write_set(h, "fluid", s.fluid);
    write_set(h, "wall", s.walls);
    write_set(h, "body", s.body_particles);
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
  meta.largest_mach = h.number_attribute("largest_mach");
  meta.revision = h.text_attribute("revision");
  const std::string stored = h.text_attribute("checksum");
  read_set(h, "fluid", s.fluid);
  read_set(h, "wall", s.walls);
  read_set(h, "body", s.body_particles);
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
  const std::string computed = checksum_of(s, meta);
  if (stored != computed)
    throw std::runtime_error(path.string() + ": the checkpoint is damaged: its checksum is " + stored + ", its contents give " +
                             computed + " (the file was changed after it was written)");
  return s;
}

}  // namespace particula
