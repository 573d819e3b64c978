#include "case/case_parser.hpp"

#include <cstdio>

#include <algorithm>
#include <cctype>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <stdexcept>

#include "case/case_keys.hpp"
#include "case/utf8.hpp"
#include "kernels/kernels.hpp"

namespace particula {

namespace {

// toml11 wraps a long basic string at 80 columns with line-ending backslashes, and reading it
// back drops the whitespace after each break ("2.955 m/s" became "2.955m/s"); it never wraps a
// literal string. So the resolved case writes its strings as literal ones, except those a literal
// string cannot hold as they are (a line break, three apostrophes in a row).
void literal_strings(TomlValue& v) {
  if (v.is_table()) {
    for (auto& [key, x] : v.as_table()) literal_strings(x);
  } else if (v.is_array()) {
    for (auto& x : v.as_array()) literal_strings(x);
  } else if (v.is_string()) {
    const std::string& s = v.as_string().str;
    const bool fits = s.find('\n') == std::string::npos && s.find("'''") == std::string::npos;
    if (fits) v.as_string().kind = toml::string_t::literal;
  }
}

// A choice key whose names are those of an enum's table.
template <class E, std::size_t N>
E named(TableReader& t, const CaseKey& key, const std::array<NamedValue<E>, N>& table) {
  const std::string s = t.choice(key);
  for (const auto& e : table)
    if (e.name == s) return e.value;
  return table[0].value;
}

Shape read_shape(TableReader& t, bool allow_tank) {
  std::vector<std::string> kinds(keys::shape.choices.begin(), keys::shape.choices.end());
  if (!allow_tank) kinds.pop_back();  // "tank", the last choice, is for walls only
  const std::string kind = t.choice(std::string(keys::shape.name), std::string(keys::shape.fallback_text), kinds);
  Shape s;
  if (kind == "rectangle" || kind == "tank") {
    s.kind = kind == "tank" ? ShapeKind::tank : ShapeKind::rectangle;
    s.lo = t.vec(keys::shape_lo);
    s.hi = t.vec(keys::shape_hi);
    for (int d = 0; d < dim; ++d)
      if (!(s.hi[d] > s.lo[d])) t.fail("hi", "must exceed 'lo' in every component");
    if (kind == "rectangle") s.angle = t.number(keys::shape_angle);
    if (kind == "tank") {
      s.layers = t.integer(keys::shape_layers);
      s.closed_top = t.boolean(keys::shape_closed_top);
    }
  } else if (kind == "circle") {
    s.kind = ShapeKind::circle;
    s.centre = t.vec(keys::shape_centre);
    s.radius = t.number(keys::shape_radius);
    s.polar = t.boolean(keys::shape_polar_circle);
  } else if (kind == "annulus") {
    s.kind = ShapeKind::annulus;
    s.centre = t.vec(keys::shape_centre);
    s.r_inner = t.number(keys::shape_r_inner);
    s.r_outer = t.number(keys::shape_r_outer);
    if (!(s.r_outer > s.r_inner)) t.fail("r_outer", "must exceed r_inner");
    s.polar = t.boolean(keys::shape_polar_annulus);
  } else {
    s.kind = ShapeKind::polygon;
    s.vertices = t.vec_list(std::string(keys::shape_vertices.name));
    if (s.vertices.size() < 3) t.fail("vertices", "a polygon needs at least 3 vertices");
  }
  return s;
}

Case read_case(const TomlValue& root, const std::string& origin) {
  Case c;
  TomlValue resolved(TomlValue::table_type{});
  TableReader top(root, "", resolved, origin);
  {
    auto t = top.table("case");
    c.name = t.text(keys::case_name);
    c.description = t.text(keys::case_description);
    c.family = t.text(keys::case_family);
    t.finish();
  }
  {
    auto t = top.table("fluid");
    c.fluid.rho0 = t.number(keys::rho0);
    c.fluid.c_s = t.number(keys::sound_speed);
    c.fluid.gamma = t.number(keys::gamma);
    c.fluid.mu = t.number(keys::mu);
    c.fluid.background_pressure = t.number(keys::background_pressure);
    c.fluid.negative_pressure = t.choice(keys::negative_pressure) == "clamp" ? NegativePressure::clamp : NegativePressure::allow;
    t.finish();
  }
  {
    auto t = top.table("numerics");
    auto& n = c.numerics;
    n.dx = t.number(keys::dx);
    n.h_over_dx = t.number(keys::h_over_dx);
    n.kernel = t.choice(keys::kernel);
    n.density = named(t, keys::density, density_model_names);
    n.density_diffusion = t.number(keys::density_diffusion);
    n.diffusion = t.choice(keys::diffusion_model);
    n.viscosity = t.choice(keys::viscosity);
    n.particle_scale_stabilisation = t.number(keys::particle_scale_stabilisation);
    n.alpha = t.number(keys::artificial_alpha);
    n.beta = t.number(keys::artificial_beta);
    n.artificial_solid_factor = t.number(keys::artificial_solid_factor);
    n.wall = named(t, keys::wall, wall_condition_names);
    n.cfl = t.number(keys::cfl);
    n.cfl_viscous = t.number(keys::cfl_viscous);
    n.cfl_force = t.number(keys::cfl_force);
    n.dt_max = t.number(keys::dt_max);
    n.dt_min = t.number(keys::dt_min);
    t.finish();
  }
  {
    auto t = top.table("physics");
    c.gravity = t.vec(keys::gravity);
    t.finish();
  }
  if (top.has("domain")) {
    auto t = top.table("domain");
    Domain d;
    d.lo = t.vec(keys::domain_lo);
    d.hi = t.vec(keys::domain_hi);
    for (int k = 0; k < dim; ++k)
      if (!(d.hi[k] > d.lo[k])) t.fail("hi", "must exceed 'lo' in every component");
    const auto per = t.bool_list(std::string(keys::domain_periodic.name), std::vector<bool>(dim, false));
    for (int k = 0; k < dim; ++k) d.periodic[k] = per[k];
    c.domain = d;
    t.finish();
  }
  for (auto& t : top.array_of_tables("fluid_region")) {
    FluidRegion r;
    r.shape = read_shape(t, false);
    const std::string init = t.choice(keys::region_initial);
    r.init = init == "hydrostatic"      ? FluidInit::hydrostatic
             : init == "rigid_rotation" ? FluidInit::rigid_rotation
                                        : FluidInit::rest;
    if (r.init == FluidInit::hydrostatic) r.surface = t.number(keys::region_surface);
    if (r.init == FluidInit::rigid_rotation) {
      r.omega = t.number(keys::region_omega);
      r.centre = t.vec(std::string(keys::region_centre_of_rotation.name), r.shape.centroid());
      r.pressure_at_centre = t.number(keys::region_pressure_at_centre);
    }
    r.velocity = t.vec(keys::region_velocity);
    t.finish();
    c.fluid_regions.push_back(r);
  }
  if (c.fluid_regions.empty()) top.fail("fluid_region", "a case needs at least one [[fluid_region]]");
  for (auto& t : top.array_of_tables("wall")) {
    WallSpec w;
    w.shape = read_shape(t, true);
    w.motion = t.choice(keys::wall_motion) == "rotation" ? WallMotion::rotation : WallMotion::fixed;
    if (w.motion == WallMotion::rotation) {
      w.centre = t.vec(std::string(keys::wall_centre_of_rotation.name), w.shape.centroid());
      w.omega = t.number(keys::wall_omega);
    }
    t.finish();
    c.walls.push_back(w);
  }
  int index = 0;
  for (auto& t : top.array_of_tables("body")) {
    BodySpec b;
    b.name = t.text(std::string(keys::body_name.name), "body" + std::to_string(index++));
    b.shape = read_shape(t, false);
    b.density = t.number(keys::body_density);
    b.velocity = t.vec(keys::body_velocity);
    b.angular_velocity = t.number(keys::body_angular_velocity);
    b.fixed = t.boolean(keys::body_fixed);
    b.density_relative_to_fluid = t.boolean(keys::body_density_relative);
    t.finish();
    c.bodies.push_back(b);
  }
  for (auto& t : top.array_of_tables("probe")) {
    ProbeSpec p;
    p.name = t.text(std::string(keys::probe_name.name), "probe" + std::to_string(c.probes.size()));
    const std::string line(keys::probe_line.name), position(keys::probe_position.name);
    if (t.has(line)) {
      if (t.has(position)) t.fail(line, "a probe is a 'position' or a 'line', not both");
      const std::vector<Vec> ends = t.vec_list(line);
      if (ends.size() != 2) t.fail(line, "a line is two points, [[x0, y0], [x1, y1]]");
      p.position = ends[0];
      p.end = ends[1];
      p.points = t.integer(keys::probe_points);
    } else {
      p.position = t.vec(keys::probe_position);
      p.end = p.position;
    }
    p.offset_dx = t.vec(keys::probe_offset_dx);
    p.smoothing = t.number(keys::probe_smoothing);
    p.clip_negative = t.choice(keys::probe_negative) == "clip";
    t.finish();
    c.probes.push_back(p);
  }
  {
    auto t = top.table("contact");
    c.contact.stiffness = t.number(keys::contact_stiffness);
    c.contact.distance = t.number(keys::contact_distance);
    c.contact.restitution = t.number(keys::contact_restitution);
    c.contact.friction = t.number(keys::contact_friction);
    c.contact.wet_film = t.choice(keys::contact_film) == "wet";
    t.finish();
  }
  {
    auto t = top.table("output");
    c.output.end_time = t.number(keys::end_time);
    c.output.interval = t.number(std::string(keys::interval.name), c.output.end_time / 20.0, keys::interval.range);
    c.output.snapshots = t.boolean(keys::snapshots);
    t.finish();
  }
  {
    auto t = top.table("limits");
    c.limits.density_ratio_max = t.number(keys::density_ratio_max);
    c.limits.memory_gb = t.number(keys::memory_gb);
    c.limits.allow_overlaps = t.boolean(keys::allow_overlaps);
    t.finish();
  }
  top.pass_through("verify");
  top.pass_through("levels");
  top.finish();
  literal_strings(resolved);
  c.resolved_toml = toml::format(resolved);
  return c;
}

// Throws CaseError naming where the text stops being UTF-8.
void require_utf8(const std::string& text, const std::string& where, bool with_line) {
  const Utf8Error e = find_invalid_utf8(text);
  if (e.line == 0) return;
  char byte[8];
  std::snprintf(byte, sizeof byte, "0x%02X", e.byte);
  throw CaseError(where + (with_line ? ":" + std::to_string(e.line) : std::string()) + ": not UTF-8 text (byte " + byte +
                  " at column " + std::to_string(e.column) + "); a case file and a --set value must be UTF-8");
}

TomlValue parse_text(const std::string& text, const std::string& name) {
  require_utf8(text, name, true);
  std::istringstream in(text);
  try {
    return toml::parse<toml::discard_comments, std::map, std::vector>(in, name);
  } catch (const toml::syntax_error& e) {
    throw CaseError(std::string("malformed TOML in ") + name + ":\n" + e.what());
  }
}

}  // namespace

void apply_override(TomlValue& root, const std::string& assignment) {
  const auto eq = assignment.find('=');
  if (eq == std::string::npos || eq == 0)
    throw CaseError("--set '" + assignment + "': expected key=value, e.g. numerics.dx=0.01");
  require_utf8(assignment, "--set argument", false);
  const std::string key = assignment.substr(0, eq);
  const std::string text = assignment.substr(eq + 1);
  TomlValue value;
  {
    // the value keeps its --set argument as its origin, for the errors that name it
    const std::string origin = "--set " + assignment;
    std::istringstream in("value = " + text);
    try {
      auto t = toml::parse<toml::discard_comments, std::map, std::vector>(in, origin);
      value = t.as_table().at("value");
    } catch (const std::exception&) {
      // a bare word: a string, e.g. numerics.kernel=quintic_spline
      std::string quoted = "value = \"";
      for (char ch : text) quoted += (ch == '"' || ch == '\\') ? std::string("\\") + ch : std::string(1, ch);
      quoted += "\"";
      std::istringstream bare(quoted);
      try {
        value = toml::parse<toml::discard_comments, std::map, std::vector>(bare, origin).as_table().at("value");
      } catch (const std::exception&) {
        value = TomlValue(text);
      }
    }
  }
  std::vector<std::string> parts;
  std::size_t start = 0;
  while (true) {
    const auto dot = key.find('.', start);
    parts.push_back(key.substr(start, dot - start));
    if (dot == std::string::npos) break;
    start = dot + 1;
  }
  TomlValue* node = &root;
  for (std::size_t i = 0; i < parts.size(); ++i) {
    const std::string& part = parts[i];
    if (part.empty()) throw CaseError("--set '" + assignment + "': empty key segment");
    const bool last = i + 1 == parts.size();
    if (node->is_array()) {
      // Digits only: std::stoul alone would read "0x" or " 0" as index 0.
      const bool digits = std::all_of(part.begin(), part.end(), [](unsigned char ch) { return std::isdigit(ch); });
      std::size_t idx = 0;
      try {
        if (!digits) throw std::invalid_argument(part);
        idx = std::stoul(part);
      } catch (const std::exception&) {
        throw CaseError("--set '" + assignment + "': '" + part + "' must be an array index (0, 1, ...)");
      }
      if (idx >= node->as_array().size())
        throw CaseError("--set '" + assignment + "': index " + part + " out of range (array has " +
                        std::to_string(node->as_array().size()) + " entries)");
      node = &node->as_array()[idx];
      if (last) *node = value;
      continue;
    }
    if (!node->is_table()) throw CaseError("--set '" + assignment + "': '" + part + "' is not inside a table");
    auto& table = node->as_table();
    if (last) {
      table[part] = value;
    } else {
      if (!table.count(part)) table[part] = TomlValue(TomlValue::table_type{});
      node = &table[part];
    }
  }
}

std::string read_case_text(const std::string& path) {
  if (std::filesystem::is_directory(path)) throw CaseError(path + ": is a folder, not a case file (a .toml file)");
  std::ifstream in(path, std::ios::binary);
  if (!in) throw CaseError(path + ": cannot open the case file");
  std::ostringstream text;
  text << in.rdbuf();
  if (text.str().find_first_not_of(" \t\r\n") == std::string::npos) throw CaseError(path + ": the case file is empty");
  return text.str();
}

TomlValue load_case_tree(const std::string& path, const std::vector<std::string>& overrides) {
  TomlValue root = parse_text(read_case_text(path), path);
  for (const auto& o : overrides) apply_override(root, o);
  return root;
}

Case load_case(const std::string& path, const std::vector<std::string>& overrides) {
  Case c = read_case(load_case_tree(path, overrides), path);
  c.source = path;
  return c;
}

Case parse_case(const std::string& toml_text, const std::string& name,
                const std::vector<std::string>& overrides) {
  TomlValue root = parse_text(toml_text, name);
  for (const auto& o : overrides) apply_override(root, o);
  Case c = read_case(root, name);
  c.source = name;
  return c;
}

}  // namespace particula
