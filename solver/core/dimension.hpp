#pragma once
// The one place where the spatial dimension is fixed. Everything else uses Vec/Mat and
// `dim`; a 3D build changes this file (and the few 2D-only helpers below) only.
#include <Eigen/Core>

namespace particula {

inline constexpr int dim = 2;
using Vec = Eigen::Matrix<double, dim, 1>;
using Mat = Eigen::Matrix<double, dim, dim>;

// 2D rotation: the angle is a scalar and angular velocity points along z.
using Angle = double;
using AngularVelocity = double;

// (omega e_z) x r
inline Vec cross_z(double omega, const Vec& r) { return Vec(-omega * r.y(), omega * r.x()); }
// (a x b)_z
inline double cross_scalar(const Vec& a, const Vec& b) { return a.x() * b.y() - a.y() * b.x(); }
inline Vec rotate(const Vec& r, double angle) {
  const double c = std::cos(angle), s = std::sin(angle);
  return Vec(c * r.x() - s * r.y(), s * r.x() + c * r.y());
}

}  // namespace particula
