// Fuzz target: load_plugin's check that a .so is whole, before dlopen maps it.
//
// dlopen trusts an ELF file: a cut-short one is mapped past its end (SIGBUS at the first
// touch), and a damaged one can crash the dynamic loader itself. load_plugin promises only
// the first: a file whose headers reach past its end (program headers, segments, section
// headers) is refused, naming the file, before dlopen. So the mutator here (also libFuzzer's,
// through LLVMFuzzerCustomMutator) makes exactly that damage to the seeds: truncations, and
// offsets, sizes and counts in the headers that end past the file or wrap around 2^64.
//
// Good: such a file is refused with "is cut short"; a file whose headers stay inside it
// (the seeds) loads or is refused, with a one-line message. Anything else fails: a crash, a
// sanitizer report, a damaged file that got past the check.
#include <elf.h>
#include <unistd.h>

#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <random>
#include <string>
#include <vn/error.hpp>
#include <vn/loader.hpp>

extern "C" std::size_t LLVMFuzzerMutate(std::uint8_t* data, std::size_t size, std::size_t max_size);

namespace {
namespace fs = std::filesystem;

[[noreturn]] void fail(const std::string& what) {
  std::fprintf(stderr, "fuzz_plugin_file: %s\n", what.c_str());
  std::abort();
}

template <class T>
T read_at(const std::uint8_t* data, std::size_t offset) {
  T value;
  std::memcpy(&value, data + offset, sizeof value);
  return value;
}

// [offset, offset + length) ends past `size`, computed without wrapping around.
bool past(std::uint64_t offset, std::uint64_t length, std::uint64_t size) {
  return offset > size || length > size - offset;
}

// Whether the headers of this 64-bit ELF file name bytes past its end. The check's own
// scope: a file that is not 64-bit ELF with standard program headers is dlopen's to judge.
bool reaches_past_end(const std::uint8_t* data, std::size_t size) {
  if (size < sizeof(Elf64_Ehdr) || std::memcmp(data, ELFMAG, SELFMAG) != 0 || data[EI_CLASS] != ELFCLASS64) {
    return false;
  }
  const auto h = read_at<Elf64_Ehdr>(data, 0);
  if (h.e_phentsize != sizeof(Elf64_Phdr)) return false;
  if (past(h.e_phoff, std::uint64_t{h.e_phnum} * h.e_phentsize, size)) return true;
  for (std::uint64_t i = 0; i < h.e_phnum; ++i) {
    const auto p = read_at<Elf64_Phdr>(data, h.e_phoff + i * sizeof(Elf64_Phdr));
    if (past(p.p_offset, p.p_filesz, size)) return true;
  }
  return past(h.e_shoff, std::uint64_t{h.e_shnum} * h.e_shentsize, size);
}

const fs::path& scratch() {
  static const fs::path dir = [] {
    const fs::path d = fs::temp_directory_path() / ("vn_fuzz_plugin_file_" + std::to_string(getpid()));
    fs::create_directories(d);
    std::atexit([] { fs::remove_all(scratch()); });
    return d;
  }();
  return dir;
}

}  // namespace

// Damage of the kind the check is for, `seed` choosing which: cut the file short, or move
// one header field (an offset, a size, a count) so that what it names ends past the end.
extern "C" std::size_t LLVMFuzzerCustomMutator(std::uint8_t* data, std::size_t size, std::size_t max_size,
                                               unsigned int seed) {
  std::mt19937_64 rng(seed);
  auto below = [&](std::uint64_t n) { return n == 0 ? 0 : std::uniform_int_distribution<std::uint64_t>(0, n - 1)(rng); };
  const bool elf = size >= sizeof(Elf64_Ehdr) && std::memcmp(data, ELFMAG, SELFMAG) == 0 &&
                   data[EI_CLASS] == ELFCLASS64 && read_at<Elf64_Ehdr>(data, 0).e_phentsize == sizeof(Elf64_Phdr);
  if (!elf) return LLVMFuzzerMutate(data, size, max_size);
  if (below(3) == 0) return below(size);  // cut short

  // Where the fields are: the ELF header's, and each program header's that lies inside.
  struct Field {
    std::size_t at, width;
  };
  std::vector<Field> fields = {{offsetof(Elf64_Ehdr, e_phoff), 8}, {offsetof(Elf64_Ehdr, e_phnum), 2},
                               {offsetof(Elf64_Ehdr, e_shoff), 8}, {offsetof(Elf64_Ehdr, e_shnum), 2},
                               {offsetof(Elf64_Ehdr, e_shentsize), 2}};
  const auto h = read_at<Elf64_Ehdr>(data, 0);
  for (std::uint64_t i = 0; i < h.e_phnum; ++i) {
    const std::uint64_t at = h.e_phoff + i * sizeof(Elf64_Phdr);
    if (past(at, sizeof(Elf64_Phdr), size)) break;
    fields.push_back({at + offsetof(Elf64_Phdr, p_offset), 8});
    fields.push_back({at + offsetof(Elf64_Phdr, p_filesz), 8});
  }
  const Field f = fields[below(fields.size())];
  std::uint64_t old = 0;
  std::memcpy(&old, data + f.at, f.width);
  const std::uint64_t max = f.width == 8 ? ~std::uint64_t{0} : 0xffff;
  // Past the end by a little or a lot, or wrapped around 2^64 back inside the file.
  const std::uint64_t candidates[] = {size, size + 1 + below(4096), old + size, max, max - below(size + 1),
                                      max - old + 1 + below(size + 1), old | (std::uint64_t{1} << 63)};
  const std::uint64_t value = candidates[below(std::size(candidates))] & max;
  std::memcpy(data + f.at, &value, f.width);
  if (reaches_past_end(data, size)) return size;
  // Masked to 16 bits, or wrapped exactly back: undo it and cut the file short instead, so
  // that every input made here is one the check must refuse.
  std::memcpy(data + f.at, &old, f.width);
  return below(size);
}

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  // load_plugin keeps every library it loaded by path: one path per input.
  static std::uint64_t count = 0;
  const fs::path file = scratch() / ("agent_fuzz_" + std::to_string(count++) + ".so");
  {
    std::ofstream out(file, std::ios::binary);
    out.write(reinterpret_cast<const char*>(data), static_cast<std::streamsize>(size));
    if (!out.flush()) fail("cannot write " + file.string());
  }
  const bool damaged = reaches_past_end(data, size);
  try {
    vn::load_plugin(file);
    if (damaged) fail(file.string() + " reaches past its end and was loaded");
  } catch (const vn::Error& e) {
    const std::string message = e.what();
    if (message.find('\n') != std::string::npos) fail("a message of several lines: " + message);
    if (damaged && message.find("is cut short") == std::string::npos) {
      fail("a file whose headers reach past its end got past the check to dlopen: " + message);
    }
  }
  fs::remove(file);
  return 0;
}
