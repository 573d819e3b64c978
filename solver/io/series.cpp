#include "io/series.hpp"

#include <cmath>
#include <fstream>
#include <limits>
#include <sstream>
#include <stdexcept>

#include "io/atomic_file.hpp"
#include "io/csv.hpp"
#include "io/h5.hpp"

namespace particula {

namespace {
// The series' columns (docs/output.md): unit and meaning by name, a body's and a probe's by the
// part after "<name>.".
struct ColumnInfo {
  const char* unit;
  const char* meaning;
};
ColumnInfo column_info(const std::string& column) {
  static const std::pair<const char*, ColumnInfo> table[] = {
      {"time", {"s", "simulated time"}},
      {"step", {"1", "steps taken"}},
      {"dt", {"s", "the step the limits allow next"}},
      {"kinetic_energy", {"J/m", "kinetic energy of fluid and bodies"}},
      {"potential_energy", {"J/m", "potential energy -m g.x of fluid and bodies"}},
      {"max_speed", {"m/s", "largest fluid speed"}},
      {"fluid_x_max", {"m", "largest x of a fluid particle (the surge front)"}},
      {"x", {"m", "body centre of mass, x"}},
      {"y", {"m", "body centre of mass, y"}},
      {"theta", {"rad", "body angle"}},
      {"vx", {"m/s", "velocity, x (a body's centre; a probe's Shepard average)"}},
      {"vy", {"m/s", "velocity, y"}},
      {"omega", {"rad/s", "body angular velocity"}},
      {"fx", {"N/m", "load on the body from the fluid and the contact, x (gravity not included)"}},
      {"fy", {"N/m", "load on the body from the fluid and the contact, y (gravity not included)"}},
      {"contact_fx", {"N/m", "contact force on the body, x"}},
      {"contact_fy", {"N/m", "contact force on the body, y"}},
      {"torque", {"N", "fluid and contact torque about the body's centre"}},
      {"p", {"Pa", "probe pressure (Shepard average of the fluid, averaged over the probe's points)"}},
      {"wet", {"1", "1 when fluid lies within reach of a probe point, else 0"}},
  };
  const auto dot = column.rfind('.');
  const std::string key = dot == std::string::npos ? column : column.substr(dot + 1);
  for (const auto& [name, info] : table)
    if (key == name) return info;
  return {"", ""};
}
}  // namespace

Series::Series(const Simulation& sim) {
  columns_ = {"time", "step", "dt", "kinetic_energy", "potential_energy", "max_speed", "fluid_x_max"};
  for (const auto& b : sim.state().bodies)
    for (const char* c : {"x", "y", "theta", "vx", "vy", "omega", "fx", "fy", "contact_fx", "contact_fy", "torque"})
      columns_.push_back(b.name + "." + c);
  for (const auto& p : sim.config().probes)
    for (const char* c : {"p", "vx", "vy", "wet"}) columns_.push_back(p.name + "." + c);
}

void Series::record(const Simulation& sim) {
  const State& s = sim.state();
  const Energy e = sim.energy();
  double x_max = -std::numeric_limits<double>::infinity();
  for (const auto& x : s.fluid.x) x_max = std::max(x_max, x.x());
  const double v_max = std::sqrt(fastest_fluid_particle(s).speed2);
  std::vector<double> row{s.time, static_cast<double>(s.step), s.dt, e.kinetic, e.potential, v_max, x_max};
  for (const auto& b : s.bodies) {
    const Vec f = b.fluid_force + b.contact_force;
    for (double v : {b.X.x(), b.X.y(), b.theta, b.V.x(), b.V.y(), b.omega, f.x(), f.y(), b.contact_force.x(),
                     b.contact_force.y(), b.torque})
      row.push_back(v);
  }
  for (const auto& p : sim.config().probes) {
    const ProbeSample q = sim.sample(p);
    for (double v : {q.p, q.v.x(), q.v.y(), q.wet ? 1.0 : 0.0}) row.push_back(v);
  }
  rows_.push_back(std::move(row));
}

void Series::truncate_after(double t) {
  while (!rows_.empty() && rows_.back()[0] > t) rows_.pop_back();
}

void Series::write(const std::filesystem::path& dir) const {
  write_text_atomically(dir / "series.csv", numeric_csv_text(columns_, rows_, 17));

  AtomicFile out(dir / "series.h5");
  {
    H5Writer h(out.temp_path());
    std::string names;
    for (const auto& c : columns_) names += (names.empty() ? "" : ",") + c;
    h.attribute("columns", names);
    for (std::size_t c = 0; c < columns_.size(); ++c) {
      std::vector<double> col;
      col.reserve(rows_.size());
      for (const auto& row : rows_) col.push_back(row[c]);
      h.write("/" + columns_[c], col);
      const ColumnInfo info = column_info(columns_[c]);
      h.attribute("/" + columns_[c], "unit", info.unit);
      h.attribute("/" + columns_[c], "meaning", info.meaning);
    }
    h.close();
  }
  out.commit();
}

Series Series::read_csv(const std::filesystem::path& file) {
  NumericTable t = read_numeric_csv(file);
  Series s;
  s.columns_ = std::move(t.columns);
  s.rows_ = std::move(t.rows);
  return s;
}

}  // namespace particula
