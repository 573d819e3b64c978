#include "report/report_extract.hpp"

#include <algorithm>
#include <cmath>
#include <fstream>
#include <limits>
#include <stdexcept>

#include "io/h5.hpp"

namespace particula::report {

namespace {

std::ofstream open_out(const fs::path& file) {
  fs::create_directories(file.parent_path());
  std::ofstream out(file);
  if (!out) throw std::runtime_error(file.string() + ": cannot write");
  out.precision(7);
  return out;
}

std::vector<Vec> vecs_or_empty(const H5Reader& h, const std::string& name) { return h.has(name) ? h.vecs(name) : std::vector<Vec>{}; }

std::size_t nearest_row(const std::vector<double>& t, double at) {
  std::size_t best = 0;
  for (std::size_t k = 1; k < t.size(); ++k)
    if (std::abs(t[k] - at) < std::abs(t[best] - at)) best = k;
  return best;
}

// The outline of a shape in its initial pose, as closed polylines.
std::vector<std::vector<Vec>> shape_outline(const Shape& s) {
  constexpr double pi = 3.14159265358979323846;
  auto circle = [&](const Vec& c, double r) {
    std::vector<Vec> p;
    const int n = 120;
    for (int k = 0; k <= n; ++k) p.push_back(c + r * Vec(std::cos(2 * pi * k / n), std::sin(2 * pi * k / n)));
    return p;
  };
  switch (s.kind) {
    case ShapeKind::rectangle: {
      const Vec c = 0.5 * (s.lo + s.hi);
      std::vector<Vec> p;
      for (const Vec& corner : {s.lo, Vec(s.hi.x(), s.lo.y()), s.hi, Vec(s.lo.x(), s.hi.y()), s.lo})
        p.push_back(c + rotate(corner - c, s.angle));
      return {p};
    }
    case ShapeKind::circle: return {circle(s.centre, s.radius)};
    case ShapeKind::annulus: return {circle(s.centre, s.r_inner), circle(s.centre, s.r_outer)};
    case ShapeKind::polygon: {
      std::vector<Vec> p = s.vertices;
      if (!p.empty()) p.push_back(p.front());
      return {p};
    }
    case ShapeKind::tank: return {};
  }
  return {};
}

}  // namespace

Particles read_particles(const fs::path& snapshot) {
  H5Reader h(snapshot.string());
  Particles p;
  p.time = h.number_attribute("time");
  p.fluid_x = vecs_or_empty(h, "fluid/x");
  p.fluid_v = vecs_or_empty(h, "fluid/v");
  p.fluid_p = h.has("fluid/p") ? h.doubles("fluid/p") : std::vector<double>(p.fluid_x.size(), 0.0);
  p.wall_x = vecs_or_empty(h, "wall/x");
  p.body_x = vecs_or_empty(h, "body/x");
  if (h.has("body/body_id"))
    for (auto id : h.ints("body/body_id")) p.body_id.push_back(id);
  p.body_id.resize(p.body_x.size(), 0);
  if (p.fluid_v.size() != p.fluid_x.size()) p.fluid_v.assign(p.fluid_x.size(), Vec::Zero());
  return p;
}

std::vector<double> field_values(const Particles& p, Field f) {
  std::vector<double> v(p.fluid_x.size(), 0.0);
  for (std::size_t i = 0; i < v.size(); ++i) {
    if (f == Field::pressure) v[i] = p.fluid_p[i];
    else if (f == Field::speed) v[i] = p.fluid_v[i].norm();
  }
  return v;
}

void write_particle_blocks(std::ostream& out, const Particles& p, double radius, Field f) {
  const auto v = field_values(p, f);
  out << "# fluid: x y radius " << (f == Field::pressure ? "p" : f == Field::speed ? "speed" : "0") << "\n";
  out << "NaN NaN 0 0\n";
  for (std::size_t i = 0; i < p.fluid_x.size(); ++i)
    out << p.fluid_x[i].x() << ' ' << p.fluid_x[i].y() << ' ' << radius << ' ' << v[i] << '\n';
  out << "\n\n# wall\nNaN NaN 0 0\n";
  for (const auto& x : p.wall_x) out << x.x() << ' ' << x.y() << ' ' << radius << " 0\n";
  out << "\n\n# body: x y radius body_id\nNaN NaN 0 0\n";
  for (std::size_t i = 0; i < p.body_x.size(); ++i)
    out << p.body_x[i].x() << ' ' << p.body_x[i].y() << ' ' << radius << ' ' << p.body_id[i] << '\n';
  out << "\n\n";
}

void write_particles(const fs::path& file, const Particles& p, double radius, Field f) {
  auto out = open_out(file);
  write_particle_blocks(out, p, radius, f);
}

Raster rasterize(const Particles& p, Field f, double xmin, double xmax, double ymin, double ymax, double pixel,
                 double radius) {
  Raster r;
  r.pixel = pixel;
  r.x0 = xmin;
  r.y0 = ymin;
  r.nx = std::max(1L, static_cast<long>(std::ceil((xmax - xmin) / pixel)));
  r.ny = std::max(1L, static_cast<long>(std::ceil((ymax - ymin) / pixel)));
  const std::size_t n = static_cast<std::size_t>(r.nx * r.ny);
  r.fluid.assign(n, std::numeric_limits<float>::quiet_NaN());
  r.solid.assign(4 * n, 0);
  std::vector<float> dist(n, std::numeric_limits<float>::infinity());
  const auto values = field_values(p, f);
  auto splat = [&](const Vec& x, int kind, double value) {
    const long i0 = static_cast<long>(std::floor((x.x() - radius - r.x0) / pixel));
    const long i1 = static_cast<long>(std::floor((x.x() + radius - r.x0) / pixel));
    const long j0 = static_cast<long>(std::floor((x.y() - radius - r.y0) / pixel));
    const long j1 = static_cast<long>(std::floor((x.y() + radius - r.y0) / pixel));
    for (long j = std::max(0L, j0); j <= std::min(r.ny - 1, j1); ++j)
      for (long i = std::max(0L, i0); i <= std::min(r.nx - 1, i1); ++i) {
        const double cx = r.x0 + (static_cast<double>(i) + 0.5) * pixel - x.x();
        const double cy = r.y0 + (static_cast<double>(j) + 0.5) * pixel - x.y();
        const float d2 = static_cast<float>(cx * cx + cy * cy);
        const std::size_t k = static_cast<std::size_t>(j * r.nx + i);
        if (d2 > radius * radius || d2 >= dist[k]) continue;
        dist[k] = d2;
        if (kind == 0 && f != Field::sets) {
          r.fluid[k] = static_cast<float>(value);
          r.solid[4 * k + 3] = 0;
        } else {
          // By set: fluid blue, walls grey, bodies orange; a field: walls light, bodies dark grey.
          static const unsigned char sets[3][3] = {{58, 125, 216}, {140, 140, 140}, {230, 85, 13}};
          static const unsigned char greys[3][3] = {{0, 0, 0}, {176, 176, 176}, {96, 96, 96}};
          const unsigned char* rgb = f == Field::sets ? sets[kind] : greys[kind];
          r.fluid[k] = std::numeric_limits<float>::quiet_NaN();
          r.solid[4 * k] = rgb[0];
          r.solid[4 * k + 1] = rgb[1];
          r.solid[4 * k + 2] = rgb[2];
          r.solid[4 * k + 3] = 255;
        }
      }
  };
  for (std::size_t i = 0; i < p.fluid_x.size(); ++i) splat(p.fluid_x[i], 0, values[i]);
  for (const auto& x : p.wall_x) splat(x, 1, 0.0);
  for (const auto& x : p.body_x) splat(x, 2, 0.0);
  return r;
}

void append_raster(std::ostream& fluid, std::ostream& solid, const Raster& r) {
  fluid.write(reinterpret_cast<const char*>(r.fluid.data()), static_cast<std::streamsize>(r.fluid.size() * sizeof(float)));
  solid.write(reinterpret_cast<const char*>(r.solid.data()), static_cast<std::streamsize>(r.solid.size()));
}

void write_outline_block(std::ostream& out, const Case& c, const Table& series, double t) {
  out << "# body outlines at t = " << t << "\nNaN NaN\n\n";
  if (c.bodies.empty() || series.rows.empty()) { out << "\n"; return; }
  const auto time = series.column("time");
  const std::size_t row = nearest_row(time, t);
  for (const auto& b : c.bodies) {
    const bool posed = series.has(b.name + ".x") && series.has(b.name + ".y") && series.has(b.name + ".theta");
    Vec X0 = b.shape.centroid(), Xk = X0;
    double turn = 0.0;
    if (posed) {
      const auto X = series.column(b.name + ".x"), Y = series.column(b.name + ".y"), th = series.column(b.name + ".theta");
      X0 = Vec(X[0], Y[0]);
      Xk = Vec(X[row], Y[row]);
      turn = th[row] - th[0];
    }
    for (const auto& line : shape_outline(b.shape)) {
      for (const auto& p : line) {
        const Vec q = Xk + rotate(p - X0, turn);
        out << q.x() << ' ' << q.y() << '\n';
      }
      out << '\n';
    }
  }
  out << "\n";
}

void write_outlines(const fs::path& file, const Case& c, const Table& series, double t) {
  auto out = open_out(file);
  write_outline_block(out, c, series, t);
}

void write_probes(const fs::path& file, const Case& c) {
  auto out = open_out(file);
  out << "# probes: x y name\nNaN NaN \"\"\n";
  for (const auto& p : c.probes) out << p.position.x() << ' ' << p.position.y() << " \"" << p.name << "\"\n";
}

void write_body_motion(const fs::path& file, const Table& series, const std::string& body) {
  const auto t = series.column("time");
  const auto x = series.column(body + ".x"), y = series.column(body + ".y");
  const auto vx = series.column(body + ".vx"), vy = series.column(body + ".vy");
  const auto th = series.column(body + ".theta"), om = series.column(body + ".omega");
  auto out = open_out(file);
  out.precision(10);
  out << "time,x,y,vx,vy,speed,sink,theta,omega\n";
  for (std::size_t k = 0; k < t.size(); ++k)
    out << t[k] << ',' << x[k] << ',' << y[k] << ',' << vx[k] << ',' << vy[k] << ',' << std::hypot(vx[k], vy[k]) << ','
        << -vy[k] << ',' << th[k] << ',' << om[k] << '\n';
}

double quantile(std::vector<double> v, double p) {
  v.erase(std::remove_if(v.begin(), v.end(), [](double x) { return !std::isfinite(x); }), v.end());
  if (v.empty()) return std::nan("");
  std::sort(v.begin(), v.end());
  const double pos = std::clamp(p, 0.0, 1.0) * static_cast<double>(v.size() - 1);
  const std::size_t k = static_cast<std::size_t>(pos);
  const double f = pos - static_cast<double>(k);
  return k + 1 < v.size() ? v[k] * (1 - f) + v[k + 1] * f : v[k];
}

}  // namespace particula::report
