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
