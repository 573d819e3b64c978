#include "io/snapshot.hpp"

#include <sstream>

#include "io/atomic_file.hpp"
#include "io/h5.hpp"

namespace particula {

SnapshotEntry write_snapshot(const std::filesystem::path& dir, const std::string& file, const State& s,
                             const std::string& status) {
  const auto path = dir / file;
  std::filesystem::create_directories(path.parent_path());
  AtomicFile out(path);
  {
    H5Writer h(out.temp_path());
    h.attribute("time", s.time);
    h.attribute("step", static_cast<std::uint64_t>(s.step));
    h.attribute("status", status);
    h.group("fluid");
    h.write("fluid/x", s.fluid.x);
    h.write("fluid/v", s.fluid.v);
    h.write("fluid/rho", s.fluid.rho);
    h.write("fluid/p", s.fluid.p);
    h.write("fluid/m", s.fluid.m);
    h.write("fluid/id", s.fluid.id);
    h.group("wall");
    h.write("wall/x", s.walls.x);
    h.write("wall/v", s.walls.v);
    h.write("wall/rho", s.walls.rho);
    h.write("wall/p", s.walls.p);
    h.group("body");
    h.write("body/x", s.body_particles.x);
    h.write("body/v", s.body_particles.v);
    h.write("body/rho", s.body_particles.rho);
    h.write("body/p", s.body_particles.p);
    h.write("body/body_id", s.body_particles.body);
    h.close();
  }
  out.commit();
  return {s.time, file, s.fluid.size(), s.walls.size(), s.body_particles.size()};
}

namespace {
void grid(std::ostringstream& x, const SnapshotEntry& e, const char* set, std::size_t n, const char* int_field) {
  if (n == 0) return;
  x << "        <Grid Name=\"" << set << "\" GridType=\"Uniform\">\n"
    << "          <Topology TopologyType=\"Polyvertex\" NumberOfElements=\"" << n << "\"/>\n"
    << "          <Geometry GeometryType=\"XY\">\n"
    << "            <DataItem Dimensions=\"" << n << " 2\" NumberType=\"Float\" Precision=\"8\" Format=\"HDF\">"
    << e.file << ":/" << set << "/x</DataItem>\n"
    << "          </Geometry>\n";
  auto attr = [&](const char* name, const char* type, const std::string& dims, const char* number) {
    x << "          <Attribute Name=\"" << name << "\" AttributeType=\"" << type << "\" Center=\"Node\">\n"
      << "            <DataItem Dimensions=\"" << dims << "\" NumberType=\"" << number << "\" Precision=\""
      << (std::string(number) == "Int" ? 4 : 8) << "\" Format=\"HDF\">" << e.file << ":/" << set << "/" << name
      << "</DataItem>\n          </Attribute>\n";
  };
  attr("rho", "Scalar", std::to_string(n), "Float");
  attr("p", "Scalar", std::to_string(n), "Float");
  attr("v", "Vector", std::to_string(n) + " 2", "Float");
  if (int_field) attr(int_field, "Scalar", std::to_string(n), "Int");
  x << "        </Grid>\n";
}
}  // namespace

void write_xdmf(const std::filesystem::path& dir, const std::vector<SnapshotEntry>& entries) {
  std::ostringstream x;
  x.precision(17);
  x << "<?xml version=\"1.0\" ?>\n<Xdmf Version=\"3.0\">\n  <Domain>\n"
    << "    <Grid Name=\"particles\" GridType=\"Collection\" CollectionType=\"Temporal\">\n";
  for (const auto& e : entries) {
    x << "      <Grid Name=\"t\" GridType=\"Collection\" CollectionType=\"Spatial\">\n"
      << "        <Time Value=\"" << e.time << "\"/>\n";
    grid(x, e, "fluid", e.fluid, "id");
    grid(x, e, "wall", e.walls, nullptr);
    grid(x, e, "body", e.bodies, "body_id");
    x << "      </Grid>\n";
  }
  x << "    </Grid>\n  </Domain>\n</Xdmf>\n";
  write_text_atomically(dir / "snapshots.xdmf", x.str());
}

}  // namespace particula
