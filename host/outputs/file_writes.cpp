#include "outputs/file_writes.hpp"

#include <fcntl.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <vn/error.hpp>

namespace vn::host {
namespace fs = std::filesystem;
namespace {

[[noreturn]] void cannot_write(const fs::path& file, int error) {
  throw Error("cannot write " + file.string() + ": " + std::strerror(error));
}

}  // namespace

void write_atomically(const fs::path& file, std::string_view bytes) {
  const fs::path temporary = file.string() + ".tmp";
  const int fd = ::open(temporary.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0644);
  if (fd < 0) cannot_write(temporary, errno);
  for (std::size_t done = 0; done < bytes.size();) {
    const ssize_t n = ::write(fd, bytes.data() + done, bytes.size() - done);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) {
      const int error = n < 0 ? errno : EIO;
      ::close(fd);
      cannot_write(temporary, error);
    }
    done += static_cast<std::size_t>(n);
  }
  // On disk before the rename, so a power cut cannot leave a renamed but empty file. A
  // file system that cannot sync (a pipe, /dev/null) says EINVAL: nothing to wait for.
  if (::fsync(fd) != 0 && errno != EINVAL && errno != EROFS) {
    const int error = errno;
    ::close(fd);
    cannot_write(temporary, error);
  }
  if (::close(fd) != 0) cannot_write(temporary, errno);
  if (::rename(temporary.c_str(), file.c_str()) != 0) cannot_write(file, errno);
}

LineFile::LineFile(const fs::path& file, bool append) : path_(file), file_(std::fopen(file.c_str(), append ? "a" : "w")) {
  if (!file_) cannot_write(path_, errno);
}

void LineFile::write(std::string_view text) {
  // The stream's state after the flush: a full disk shows here, not at fwrite.
  if (std::fwrite(text.data(), 1, text.size(), file_.get()) != text.size() || std::fflush(file_.get()) != 0) {
    cannot_write(path_, errno);
  }
}

void LineFile::sync() {
  if (std::fflush(file_.get()) != 0) cannot_write(path_, errno);
  if (::fsync(::fileno(file_.get())) != 0 && errno != EINVAL && errno != EROFS) cannot_write(path_, errno);
}

}  // namespace vn::host
