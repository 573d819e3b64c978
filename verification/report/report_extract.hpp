#pragma once
// Plot data extracted from a run's files for the gnuplot scripts: particle pictures from the
// HDF5 snapshots (index blocks fluid / wall / body: x y radius value), body outlines in their pose
// of the moment, probe markers, and the body motion columns of series.csv.
#include <filesystem>
#include <string>
#include <vector>

#include "case/case.hpp"
#include "report/report_data.hpp"

namespace particula::report {

struct Particles {
  double time = 0.0;
  std::vector<Vec> fluid_x, fluid_v, wall_x, body_x;
  std::vector<double> fluid_p;
  std::vector<int> body_id;
};
Particles read_particles(const fs::path& snapshot);

enum class Field { sets, pressure, speed };
// The fluid's value of a field (sets: 0).
std::vector<double> field_values(const Particles& p, Field f);

// Appends one panel as three index blocks (fluid, wall, body), each led by an invisible row.
void write_particle_blocks(std::ostream& out, const Particles& p, double radius, Field f);
void write_particles(const fs::path& file, const Particles& p, double radius, Field f);

// A particle picture as images (scripts/plot/particles.gp, animate.gp read them as gnuplot binary
// arrays, x fastest, from the lower left): each particle is a disc of radius `radius` splatted on
// a grid of pixel size `pixel` (the nearest particle wins a pixel). `fluid` holds the field value
// (NaN where no fluid: transparent), `solid` RGBA (walls light grey, bodies dark grey, alpha 0
// elsewhere; for Field::sets every particle is in `solid`: fluid blue, walls grey, bodies
// orange). Much smaller in a PDF than one disc per particle.
struct Raster {
  long nx = 0, ny = 0;
  double x0 = 0.0, y0 = 0.0, pixel = 1.0;  // lower-left corner of the grid, pixel size [m]
  std::vector<float> fluid;
  std::vector<unsigned char> solid;
};
Raster rasterize(const Particles& p, Field f, double xmin, double xmax, double ymin, double ymax, double pixel,
                 double radius);
// Appends the two images to their files (binary, native float / uchar).
void append_raster(std::ostream& fluid, std::ostream& solid, const Raster& r);

// Outlines of the case's bodies at time t (pose from series.csv: <body>.x, .y, .theta), as
// polylines separated by blank lines; appended to `out` (one block, led by an invisible point).
void write_outline_block(std::ostream& out, const Case& c, const Table& series, double t);
void write_outlines(const fs::path& file, const Case& c, const Table& series, double t);

// Probe markers: x y "name" (an invisible row first).
void write_probes(const fs::path& file, const Case& c);

// time, x, y, vx, vy, speed (|V|), sink (-vy), theta, omega of one body from series.csv.
void write_body_motion(const fs::path& file, const Table& series, const std::string& body);

// The p-th quantile (0..1) of the values (NaN for none).
double quantile(std::vector<double> v, double p);

}  // namespace particula::report
