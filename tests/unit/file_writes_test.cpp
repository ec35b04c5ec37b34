// Checked writes against a full disk, without root or a small file system: the file size
// limit fails a write past it with EFBIG as a full disk fails one with ENOSPC.
#include "files/file_writes.hpp"

#include <gtest/gtest.h>
#include <sys/resource.h>

#include <csignal>
#include <fstream>

#include "plugin_test_support.hpp"

namespace {
namespace fs = std::filesystem;
using vn::test::error_of;

TEST(FileWrites, ALineThatDoesNotFitIsAnErrorNamingTheFileAndTheCause) {
  vn::host::LineFile file("/dev/full", false);
  EXPECT_EQ(error_of([&] { file.write("episode,steps\n"); }), "cannot write /dev/full: No space left on device");
}

TEST(FileWrites, AnAtomicWriteThatDoesNotFitLeavesTheOldFileWhole) {
  // The file size limit stands in for a full disk (a link to /dev/full, which did, is
  // refused now): with SIGXFSZ ignored, a write past it fails with EFBIG as one past a full
  // disk's end fails with ENOSPC.
  const fs::path dir = vn::test::fresh_dir("file_writes");
  const fs::path file = dir / "summary.json";
  vn::host::write_atomically(file, "{\"old\": 1}\n");
  rlimit before{};
  ASSERT_EQ(::getrlimit(RLIMIT_FSIZE, &before), 0);
  const auto handler = std::signal(SIGXFSZ, SIG_IGN);
  const rlimit small{100, before.rlim_max};
  ASSERT_EQ(::setrlimit(RLIMIT_FSIZE, &small), 0);
  const std::string error = error_of([&] { vn::host::write_atomically(file, std::string(1000, 'x')); });
  ::setrlimit(RLIMIT_FSIZE, &before);
  std::signal(SIGXFSZ, handler);
  EXPECT_EQ(error, "cannot write " + (dir / "summary.json.tmp").string() + ": File too large");
  std::ifstream in(file);
  EXPECT_EQ(std::string(std::istreambuf_iterator<char>(in), {}), "{\"old\": 1}\n");
  EXPECT_FALSE(fs::exists(dir / "summary.json.tmp")) << "the temporary goes with the failure";
}

TEST(FileWrites, AFolderInTheWayIsAnErrorNamingIt) {
  const fs::path dir = vn::test::fresh_dir("file_writes");
  fs::create_directories(dir / "checkpoint.bin");
  EXPECT_EQ(error_of([&] { vn::host::write_atomically(dir / "checkpoint.bin", "x"); }),
            "cannot write " + (dir / "checkpoint.bin").string() + ": Is a directory");
}

}  // namespace

#include "outputs/provenance.hpp"

namespace {

// The reference vectors of XXH3-128 (xxHash's own test suite): the empty input, and the
// hash changes with one byte.
TEST(Provenance, FileHashIsXxh3Of128BitsOfTheBytes) {
  const fs::path empty = fs::temp_directory_path() / "vn_empty_file";
  std::ofstream(empty).close();
  EXPECT_EQ(vn::host::file_hash(empty), "99aa06d3014798d86001c324468d497f");
  const fs::path one = fs::temp_directory_path() / "vn_one_byte_file";
  std::ofstream(one) << 'a';
  EXPECT_NE(vn::host::file_hash(one), vn::host::file_hash(empty));
  EXPECT_THROW(vn::host::file_hash(fs::temp_directory_path() / "vn_no_such_file"), vn::Error);
}

}  // namespace
