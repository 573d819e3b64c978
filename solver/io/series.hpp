#pragma once
// The time series of a run: time; each body's position, angle, velocities, force and torque;
// kinetic and potential energy; probe values. Kept in memory, written whole as CSV and HDF5.
#include <filesystem>
#include <string>
#include <vector>

#include "sim/simulation.hpp"

namespace particula {

class Series {
 public:
  // Columns follow from the case's bodies and probes.
  explicit Series(const Simulation& sim);
  void record(const Simulation& sim);
  void write(const std::filesystem::path& dir) const;  // series.csv and series.h5
  const std::vector<std::string>& columns() const { return columns_; }
  const std::vector<std::vector<double>>& rows() const { return rows_; }
  // Drops rows later than t (a restart continues from its checkpoint).
  void truncate_after(double t);
  static Series read_csv(const std::filesystem::path& file);

 private:
  Series() = default;
  std::vector<std::string> columns_;
  std::vector<std::vector<double>> rows_;
};

}  // namespace particula
