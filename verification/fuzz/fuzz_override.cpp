// libFuzzer harness: apply_override + parse_case. Each input line is one `--set key=value`
// override, applied to a small valid case (every set present). The contract: a bad override or
// the case it makes throws CaseError; anything else is a bug.
#include <cstdint>
#include <string>
#include <vector>

#include "case/case_parser.hpp"

namespace {
const char* const base_case = R"(
[case]
name = "fuzz_override"
[fluid]
rho0 = 1000.0
sound_speed = 20.0
mu = 1.0e-3
[numerics]
dx = 0.05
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
}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  std::vector<std::string> overrides;
  std::size_t start = 0;
  while (start <= text.size() && overrides.size() < 16) {
    const auto nl = text.find('\n', start);
    overrides.push_back(text.substr(start, nl == std::string::npos ? std::string::npos : nl - start));
    if (nl == std::string::npos) break;
    start = nl + 1;
  }
  try {
    const particula::Case c = particula::parse_case(base_case, "fuzz_override.toml", overrides);
    (void)c;
  } catch (const particula::CaseError&) {
  }
  return 0;
}
