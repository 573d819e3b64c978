#pragma once
// Output files are written whole or not at all: each is written to a temporary name in the same
// folder, flushed to disk, then renamed over the final name (rename is atomic on POSIX).
#include <filesystem>
#include <string>

namespace particula {

class AtomicFile {
 public:
  explicit AtomicFile(std::filesystem::path final_path);
  ~AtomicFile();  // removes the temporary file unless committed
  AtomicFile(const AtomicFile&) = delete;
  AtomicFile& operator=(const AtomicFile&) = delete;

  const std::string& temp_path() const { return temp_; }
  // fsync the temporary file, rename it over the final path. Throws std::runtime_error.
  void commit();

 private:
  std::filesystem::path final_;
  std::string temp_;
  bool committed_ = false;
};

void write_text_atomically(const std::filesystem::path& path, const std::string& text);

}  // namespace particula
