// Checked writes against a full disk: /dev/full fails every write with ENOSPC, as a full
// disk does, without root or a small file system.
#include "outputs/file_writes.hpp"

#include <gtest/gtest.h>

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
  const fs::path dir = vn::test::fresh_dir("file_writes");
  const fs::path file = dir / "summary.json";
  vn::host::write_atomically(file, "{\"old\": 1}\n");
  fs::create_symlink("/dev/full", dir / "summary.json.tmp");
  EXPECT_EQ(error_of([&] { vn::host::write_atomically(file, "{\"new\": 2}\n"); }),
            "cannot write " + (dir / "summary.json.tmp").string() + ": No space left on device");
  std::ifstream in(file);
  EXPECT_EQ(std::string(std::istreambuf_iterator<char>(in), {}), "{\"old\": 1}\n");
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
