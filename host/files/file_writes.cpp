#include "files/file_writes.hpp"

#include <fcntl.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <ostream>
#include <vector>
#include <vn/error.hpp>

namespace vn::host {
namespace fs = std::filesystem;
namespace {

[[noreturn]] void cannot_write(const fs::path& file, int error) {
  throw Error("cannot write " + file.string() + ": " + std::strerror(error));
}

// A stream's buffer over a file descriptor whose every failed write throws, naming the file.
class FileOut final : public std::streambuf {
 public:
  FileOut(const fs::path& file, int fd) : file_(file), fd_(fd), buffer_(std::size_t{64} << 10) {
    setp(buffer_.data(), buffer_.data() + buffer_.size());
  }

 protected:
  int_type overflow(int_type c) override {
    send_buffer();
    if (!traits_type::eq_int_type(c, traits_type::eof())) sputc(traits_type::to_char_type(c));
    return traits_type::not_eof(c);
  }
  // Writes as large as the buffer go straight to the file.
  std::streamsize xsputn(const char* s, std::streamsize n) override {
    if (static_cast<std::size_t>(n) < buffer_.size()) return std::streambuf::xsputn(s, n);
    send_buffer();
    send(s, static_cast<std::size_t>(n));
    return n;
  }
  int sync() override {
    send_buffer();
    return 0;
  }

 private:
  void send_buffer() {
    send(pbase(), static_cast<std::size_t>(pptr() - pbase()));
    setp(buffer_.data(), buffer_.data() + buffer_.size());
  }
  void send(const char* data, std::size_t size) {
    for (std::size_t done = 0; done < size;) {
      const ssize_t n = ::write(fd_, data + done, size - done);
      if (n < 0 && errno == EINTR) continue;
      if (n <= 0) cannot_write(file_, n < 0 ? errno : EIO);
      done += static_cast<std::size_t>(n);
    }
  }
  fs::path file_;
  int fd_;
  std::vector<char> buffer_;
};

[[noreturn]] void refuse_written_link(const fs::path& file) {
  std::error_code ec;
  const fs::path target = fs::read_symlink(file, ec);
  throw Error(file.string() + " is a symbolic link" + (ec ? "" : " (to " + target.string() + ")") +
              ": vnhost writes only regular files of its own, never through a link; remove the link, or name "
              "another folder");
}

}  // namespace

void refuse_link(const fs::path& file) {
  std::error_code ec;
  if (fs::is_symlink(fs::symlink_status(file, ec))) refuse_written_link(file);
}

void write_atomically(const fs::path& file, std::string_view bytes) {
  write_atomically(file,
                   [&](std::ostream& out) { out.write(bytes.data(), static_cast<std::streamsize>(bytes.size())); });
}

void write_atomically(const fs::path& file, const std::function<void(std::ostream&)>& write) {
  refuse_link(file);
  // The temporary is made new, never opened through what is there: a stale one (or a link
  // by its name) is removed first, and O_EXCL | O_NOFOLLOW refuse anything that appears
  // in between.
  const fs::path temporary = file.string() + ".tmp";
  if (::unlink(temporary.c_str()) != 0 && errno != ENOENT) cannot_write(temporary, errno);
  const int fd = ::open(temporary.c_str(), O_WRONLY | O_CREAT | O_EXCL | O_NOFOLLOW | O_CLOEXEC, 0644);
  if (fd < 0) cannot_write(temporary, errno);
  try {
    FileOut buffer(temporary, fd);
    std::ostream out(&buffer);
    out.exceptions(std::ios::badbit);
    write(out);
    if (!out.flush()) cannot_write(temporary, EIO);
    // On disk before the rename, so a power cut cannot leave a renamed but empty file. A
    // file system that cannot sync (a pipe, /dev/null) says EINVAL: nothing to wait for.
    if (::fsync(fd) != 0 && errno != EINVAL && errno != EROFS) cannot_write(temporary, errno);
  } catch (...) {
    ::close(fd);
    ::unlink(temporary.c_str());
    throw;
  }
  if (::close(fd) != 0) cannot_write(temporary, errno);
  if (::rename(temporary.c_str(), file.c_str()) != 0) cannot_write(file, errno);
}

LineFile::LineFile(const fs::path& file, bool append) : path_(file) {
  const int fd =
      ::open(file.c_str(), O_WRONLY | O_CREAT | O_NOFOLLOW | O_CLOEXEC | (append ? O_APPEND : O_TRUNC), 0644);
  if (fd < 0 && errno == ELOOP) refuse_written_link(file);
  if (fd < 0) cannot_write(path_, errno);
  file_.reset(::fdopen(fd, append ? "a" : "w"));
  if (!file_) {
    const int error = errno;
    ::close(fd);
    cannot_write(path_, error);
  }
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
