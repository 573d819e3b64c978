#pragma once
// A checkpoint is the whole State, bit for bit, with the case text and overrides that made it.
#include <filesystem>
#include <string>
#include <vector>

#include "core/state.hpp"

namespace particula {

struct CheckpointMeta {
  std::string case_path;
  std::string case_text;
  std::vector<std::string> overrides;
  std::uint64_t next_sample = 1;  // index of the next sampling time (runner)
  std::uint64_t snapshot_count = 0;
  double largest_mach = 0.0;  // the largest Mach number seen so far (run/mach_watch.hpp)
  std::string revision;  // the binary that wrote it (build_revision())
};

// write_checkpoint adds a checksum (64-bit FNV-1a) over the state, the case text, the overrides
// and the binary's revision; read_checkpoint recomputes it and throws std::runtime_error naming
// the file when it differs (a damaged file, or one edited by hand).

void write_checkpoint(const std::filesystem::path& path, const State& s, const CheckpointMeta& meta);
State read_checkpoint(const std::filesystem::path& path, CheckpointMeta& meta);

}  // namespace particula
