#pragma once
// Small case texts shared by the unit tests.
#include <string>

namespace particula::test {

// A dam-break-like scene with every set present: fluid column, tank walls and a falling body.
inline std::string small_scene(const std::string& extra_numerics = "") {
  return R"(
[case]
name = "small_scene"
[fluid]
rho0 = 1000.0
sound_speed = 20.0
mu = 1.0e-3
[numerics]
dx = 0.05
h_over_dx = 1.3
artificial_alpha = 0.05
)" + extra_numerics + R"(
[[fluid_region]]
shape = "rectangle"
lo = [0.0, 0.0]
hi = [0.5, 0.8]
initial = "hydrostatic"
surface = 0.8
[[wall]]
shape = "tank"
lo = [0.0, 0.0]
hi = [1.6, 1.2]
[[body]]
name = "box"
shape = "rectangle"
lo = [1.0, 0.3]
hi = [1.2, 0.5]
density = 2000.0
[[probe]]
name = "P"
position = [1.6, 0.1]
[output]
end_time = 0.2
interval = 0.05
)";
}

}  // namespace particula::test
