// Writing files so that no failed write goes unnoticed: every write is checked, and a
// failure is a vn::Error naming the file and the cause ("cannot write runs/x/episodes.csv:
// No space left on device"). A full disk must stop a run, never leave it looking whole.
#pragma once

#include <cstdio>
#include <filesystem>
#include <functional>
#include <iosfwd>
#include <memory>
#include <string_view>

namespace vn::host {

// Throws a vn::Error when `file` is a symbolic link. vnhost writes only regular files of its
// own: a link planted where a run file belongs (log.txt -> ~/notes.txt) would have it write
// over a file outside the folder. Every write below checks this, and opens without
// following links.
void refuse_link(const std::filesystem::path& file);

// Writes `bytes` to a temporary file beside `file`, flushes it to disk and renames it over
// `file`: `file` is its old self or the whole new text, never half written, even when the
// disk fills or the power goes.
void write_atomically(const std::filesystem::path& file, std::string_view bytes);

// The same for what is too large to hold in memory (a checkpoint): `write` writes the
// content to the stream, which sends it on to the temporary file as it comes. A failed
// write throws from the stream's writes; when `write` throws, the temporary file goes and
// `file` stays as it was.
void write_atomically(const std::filesystem::path& file, const std::function<void(std::ostream&)>& write);

// A file written a line at a time (episodes.csv, log.txt and the like). Each write is
// flushed to the kernel, so a killed run keeps its rows, and checked.
class LineFile {
 public:
  // append: continue the file; otherwise it is truncated.
  LineFile(const std::filesystem::path& file, bool append);
  void write(std::string_view text);
  // On disk, not only in the kernel's cache: before a checkpoint that counts these rows.
  void sync();

 private:
  struct Close {
    void operator()(std::FILE* f) const { std::fclose(f); }
  };
  std::filesystem::path path_;
  std::unique_ptr<std::FILE, Close> file_;
};

}  // namespace vn::host
