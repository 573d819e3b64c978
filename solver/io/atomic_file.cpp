#include "io/atomic_file.hpp"

#include <fcntl.h>
#include <unistd.h>

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <stdexcept>

namespace particula {

AtomicFile::AtomicFile(std::filesystem::path final_path) : final_(std::move(final_path)) {
  temp_ = final_.string() + ".part" + std::to_string(::getpid());
}

AtomicFile::~AtomicFile() {
  if (!committed_) std::remove(temp_.c_str());
}

void AtomicFile::commit() {
  const int fd = ::open(temp_.c_str(), O_RDONLY);
  if (fd < 0) throw std::runtime_error(final_.string() + ": cannot reopen the temporary file: " + std::strerror(errno));
  const int rc = ::fsync(fd);
  const int err = errno;
  ::close(fd);
  if (rc != 0) throw std::runtime_error(final_.string() + ": cannot flush to disk: " + std::strerror(err));
  if (std::rename(temp_.c_str(), final_.c_str()) != 0)
    throw std::runtime_error(final_.string() + ": cannot rename the finished file into place: " + std::strerror(errno));
  committed_ = true;
}

void write_text_atomically(const std::filesystem::path& path, const std::string& text) {
  AtomicFile f(path);
  std::FILE* out = std::fopen(f.temp_path().c_str(), "wb");
  if (!out) throw std::runtime_error(path.string() + ": cannot write: " + std::strerror(errno));
  const std::size_t written = std::fwrite(text.data(), 1, text.size(), out);
  const bool ok = written == text.size() && std::fflush(out) == 0;
  const int err = errno;
  if (std::fclose(out) != 0 || !ok)
    throw std::runtime_error(path.string() + ": write failed (disk full?): " + std::strerror(err));
  f.commit();
}

}  // namespace particula
