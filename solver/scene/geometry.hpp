#pragma once
// Shapes and their particle lattices. A lattice puts one particle at the centre of each dx-sized
// cell of the shape; polar shapes use rings of spacing dx. Each particle carries its volume.
#include <vector>

#include "case/case.hpp"

namespace particula {

struct Lattice {
  std::vector<Vec> x;
  std::vector<double> volume;
  void add(const Vec& p, double v) { x.push_back(p); volume.push_back(v); }
};

// Fills a shape. For a tank, `support_layers` gives the wall thickness when shape.layers is 0.
Lattice fill_shape(const Shape& shape, double dx, int support_layers);

}  // namespace particula
