// libFuzzer harness: parse_case on arbitrary case text. The contract (case/case_parser.hpp) is
// that a bad case throws CaseError; any other exception, a crash or a sanitizer report is a bug.
#include <cstdint>
#include <cstdlib>
#include <exception>
#include <string>

#include "case/case_parser.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  try {
    const particula::Case c = particula::parse_case(text, "fuzz.toml");
    (void)c;
  } catch (const particula::CaseError&) {
  }
  return 0;
}
