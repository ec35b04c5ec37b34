#include <dlfcn.h>
#include <elf.h>
#include <fcntl.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <boost/dll/import.hpp>
#include <boost/dll/runtime_symbol_info.hpp>
#include <cerrno>
#include <csignal>
#include <cstdint>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <map>
#include <mutex>
#include <set>
#include <sstream>
#include <vn/loader.hpp>

namespace vn {
namespace fs = std::filesystem;
namespace {

std::string path_list(const std::vector<fs::path>& paths) {
  std::string s;
  for (const auto& p : paths) s += (s.empty() ? "" : ", ") + shorten(p.string(), 120);
  return s.empty() ? "(no folders)" : shorten(s, 400);
}

// "an env", "an agent", "a buffer", "a reward"
std::string a_kind(Kind kind) {
  return std::string(kind == Kind::buffer || kind == Kind::reward ? "a " : "an ") + to_string(kind);
}

std::string file_name(Kind kind, const std::string& name) { return std::string(to_string(kind)) + "_" + name + ".so"; }

// A .so cut short (an interrupted copy or build) is mapped past its end by dlopen, and the
// first touch of such a page kills the process with SIGBUS: no message, and `vnhost
// plugins` lists nothing. Its ELF headers say how long it must be; check that first. A file
// that is not 64-bit ELF is left to dlopen, which says what it is.
// What an ELF file's e_machine names, for the message about a plugin built elsewhere.
std::string machine_name(unsigned machine) {
  switch (machine) {
    case EM_X86_64:
      return "x86-64";
    case EM_386:
      return "32-bit x86";
    case EM_AARCH64:
      return "64-bit ARM (aarch64)";
    case EM_ARM:
      return "32-bit ARM";
    case EM_RISCV:
      return "RISC-V";
    case EM_PPC64:
      return "64-bit POWER";
    case EM_S390:
      return "IBM Z (s390x)";
    default:
      return "ELF machine " + std::to_string(machine);
  }
}

#if defined(__x86_64__)
constexpr unsigned kThisMachine = EM_X86_64;
#elif defined(__aarch64__)
constexpr unsigned kThisMachine = EM_AARCH64;
#else
constexpr unsigned kThisMachine = EM_NONE;  // not checked
#endif

void check_not_truncated(const fs::path& file) {
  std::ifstream in(file, std::ios::binary);
  std::error_code ec;
  const std::uintmax_t size = fs::file_size(file, ec);
  Elf64_Ehdr header;
  if (ec || !in.read(reinterpret_cast<char*>(&header), sizeof header) ||
      std::memcmp(header.e_ident, ELFMAG, SELFMAG) != 0) {
    return;
  }
  // dlopen says only "wrong ELF class" or, for another machine's library, "cannot open
  // shared object file: No such file or directory". e_machine sits at the same place in
  // 32- and 64-bit headers.
  const bool is64 = header.e_ident[EI_CLASS] == ELFCLASS64;
  if (kThisMachine != EM_NONE && (header.e_machine != kThisMachine || !is64)) {
    throw Error(shorten(file.string(), 200) + " is built for " + machine_name(header.e_machine) +
                (is64 ? "" : " (32-bit)") + ", but this vnhost runs on " + machine_name(kThisMachine) +
                ": build the plugin on this machine (or cross-compile it for " + machine_name(kThisMachine) + ")");
  }
  if (header.e_phentsize != sizeof(Elf64_Phdr)) return;
  // A damaged header can hold any offset and length: their sum saturates instead of
  // wrapping around 2^64 to a small end that would pass.
  auto need = [&](std::uint64_t offset, std::uint64_t length, const char* what) {
    const std::uintmax_t end = offset > UINT64_MAX - length ? UINT64_MAX : offset + length;
    if (end > size) {
      throw Error(file.string() + " is cut short: its " + what + " end at byte " + std::to_string(end) +
                  ", but the file has " + std::to_string(size) +
                  " bytes (an interrupted copy or build?); rebuild "
                  "or reinstall it");
    }
  };
  need(header.e_phoff, std::uint64_t{header.e_phnum} * header.e_phentsize, "program headers");
  in.seekg(static_cast<std::streamoff>(header.e_phoff));
  for (int i = 0; i < header.e_phnum; ++i) {
    Elf64_Phdr segment;
    in.read(reinterpret_cast<char*>(&segment), sizeof segment);
    need(segment.p_offset, segment.p_filesz, "segments");
  }
  need(header.e_shoff, std::uint64_t{header.e_shnum} * header.e_shentsize, "section headers");
}

// vn-load-probe, the program that probes a plugin's load: installed in lib/viznav beside the
// plugins folder, and looked up from the binary this code is linked into, in the layouts the
// build and install trees give it: <bin>/vnhost, vn-conform and the tests;
// build/python/viznav/_viznav.so; <prefix>/lib/python3.X/dist-packages/viznav/_viznav.so.
// Another host built against the installed SDK finds it where the SDK was installed.
const fs::path& load_probe_program() {
  static const fs::path program = [] {
    const fs::path here = boost::dll::this_line_location().parent_path().string();
    for (const char* up : {"../lib/viznav", "../../lib/viznav", "../../../viznav", VN_LOAD_PROBE_INSTALLED_DIR}) {
      const fs::path candidate = (here / up / "vn-load-probe").lexically_normal();
      if (std::error_code ec; fs::is_regular_file(candidate, ec)) return candidate;
    }
    return fs::path();
  }();
  return program;
}

// A plugin's static initialisers run inside dlopen, and an exception one throws cannot leave
// it: the process ends in std::terminate whatever catches surround the call. So the file is
// loaded first by another process, vn-load-probe, and one that ends it is refused in one line.
// The probe is spawned, not forked: posix_spawn is safe in a process with threads (a Python
// interpreter; vnhost once OpenBLAS, which OpenCV links, has started its thread pool), where
// a forked child could inherit another thread's locks. Without the program (a bare copy of
// vnhost) the plugin loads unprobed.
void probe_load(const fs::path& file) {
  const fs::path& program = load_probe_program();
  if (program.empty()) return;
  posix_spawn_file_actions_t quiet;
  if (::posix_spawn_file_actions_init(&quiet) != 0) return;
  ::posix_spawn_file_actions_addopen(&quiet, STDOUT_FILENO, "/dev/null", O_WRONLY, 0);
  ::posix_spawn_file_actions_addopen(&quiet, STDERR_FILENO, "/dev/null", O_WRONLY, 0);
  std::string program_arg = program.string(), file_arg = file.string();
  char* argv[] = {program_arg.data(), file_arg.data(), nullptr};
  pid_t pid = 0;
  const int spawned = ::posix_spawn(&pid, program_arg.c_str(), &quiet, nullptr, argv, environ);
  ::posix_spawn_file_actions_destroy(&quiet);
  if (spawned != 0) return;  // no probe: the load itself goes on
  int status = 0;
  while (::waitpid(pid, &status, 0) < 0) {
    if (errno != EINTR) return;
  }
  if (WIFSIGNALED(status) || (WIFEXITED(status) && WEXITSTATUS(status) != 0)) {
    const std::string how =
        WIFSIGNALED(status) ? std::string("a child process that loaded it was killed: ") + ::strsignal(WTERMSIG(status))
                            : std::string("a child process that loaded it caught the exception");
    throw Error(shorten(file.string(), 200) + ": the plugin's global objects throw or abort as it loads (" + how +
                "), which would end this process; it was not loaded: catch the exception inside the plugin, or "
                "move the work out of its global objects");
  }
}

}  // namespace

bool is_plugin_path(const std::string& name) { return name.find('/') != std::string::npos || name.ends_with(".so"); }

const LoadedPlugin& load_plugin(const fs::path& file) {
  static std::mutex mutex;
  static std::map<fs::path, std::unique_ptr<LoadedPlugin>> loaded;
  std::lock_guard lock(mutex);

  std::error_code fs_error;
  const fs::path canonical = fs::canonical(file, fs_error);
  if (fs_error == std::errc::filename_too_long) {
    throw Error("plugin file " + shorten(file.string(), 200) +
                " cannot be looked up: its name is longer than this "
                "system allows (" +
                std::to_string(file.string().size()) + " characters)");
  }
  if (fs_error) throw Error("plugin file " + shorten(file.string(), 200) + " does not exist");
  if (auto it = loaded.find(canonical); it != loaded.end()) return *it->second;

  auto plugin = std::make_unique<LoadedPlugin>();
  plugin->file = canonical;
  check_not_truncated(canonical);
  probe_load(canonical);
  boost::dll::fs::error_code ec;
  dlerror();
  plugin->library.load(canonical.string(), ec, boost::dll::load_mode::rtld_now | boost::dll::load_mode::rtld_local);
  if (ec) {
    const char* why = dlerror();
    throw Error(file.string() + " is not a loadable shared library (" + (why ? why : ec.message()) +
                "); a plugin is a .so built with vn_add_plugin()");
  }
  if (!plugin->library.has("vn_plugin_abi_version") || !plugin->library.has("vn_plugin_descriptor")) {
    throw Error(file.string() +
                " is a shared library but not a VizNav plugin: it exports no plugin descriptor (a plugin "
                "exports itself with VN_PLUGIN(...) from <vn/plugin.hpp>)");
  }
  const int abi = *boost::dll::import_alias<const int>(plugin->library, "vn_plugin_abi_version");
  if (abi != VN_PLUGIN_ABI_VERSION) {
    throw Error(file.string() + " was built against plugin API " + std::to_string(abi) + ", but this vnhost uses " +
                "plugin API " + std::to_string(VN_PLUGIN_ABI_VERSION) + ": rebuild the plugin against plugin API " +
                std::to_string(VN_PLUGIN_ABI_VERSION) + " (the SDK installed with this vnhost)");
  }
  // import_alias gives a boost::shared_ptr in Boost 1.74 and a std::shared_ptr later; both
  // keep the library loaded, and the std::shared_ptr here keeps that one alive.
  auto imported = boost::dll::import_alias<const Descriptor>(plugin->library, "vn_plugin_descriptor");
  plugin->descriptor = std::shared_ptr<const Descriptor>(imported.get(), [imported](const Descriptor*) {});
  const Descriptor& d = *plugin->descriptor;
  if (d.eigen_max_align_bytes != EIGEN_MAX_ALIGN_BYTES) {
    throw Error(file.string() + " was built with Eigen alignment " + std::to_string(d.eigen_max_align_bytes) +
                " bytes, this vnhost with " + std::to_string(EIGEN_MAX_ALIGN_BYTES) +
                ": build the plugin with the SDK's compile options (vn_add_plugin, or the same -march)");
  }
  try {
    plugin->schema = d.schema();
  } catch (const std::exception& e) {
    throw Error(file.string() + ": the schema of plugin '" + d.name + "' is invalid: " + e.what());
  } catch (...) {
    throw Error(file.string() + ": plugin '" + d.name + "': " + non_standard_exception("schema()"));
  }
  return *loaded.emplace(canonical, std::move(plugin)).first->second;
}

PluginFinder::PluginFinder(std::vector<fs::path> search_path) : search_path_(std::move(search_path)) {}

PluginFinder PluginFinder::standard(const std::vector<fs::path>& extra) {
  std::vector<fs::path> path = extra;
  if (const char* env = std::getenv("VN_PLUGIN_PATH")) {
    std::stringstream folders(env);
    for (std::string folder; std::getline(folders, folder, ':');) {
      if (!folder.empty()) path.emplace_back(folder);
    }
  }
  const fs::path exe = boost::dll::program_location().string();
  path.push_back((exe.parent_path().parent_path() / "lib" / "viznav" / "plugins").lexically_normal());
  return PluginFinder(std::move(path));
}

const LoadedPlugin& PluginFinder::find(Kind kind, const std::string& name, const fs::path& base_dir) const {
  const std::string kind_text = to_string(kind);
  const LoadedPlugin* found = nullptr;
  if (is_plugin_path(name)) {
    fs::path file = name;
    if (file.is_relative() && !base_dir.empty()) file = base_dir / file;
    found = &load_plugin(file);
  } else {
    for (const auto& folder : search_path_) {
      const fs::path file = folder / file_name(kind, name);
      if (std::error_code ec; fs::exists(file, ec)) {
        found = &load_plugin(file);
        break;
      }
    }
  }
  if (!found) {
    // Named as the wrong kind?
    for (Kind other : {Kind::env, Kind::agent, Kind::buffer, Kind::reward}) {
      for (const auto& folder : search_path_) {
        const fs::path file = folder / file_name(other, name);
        if (std::error_code ec; other != kind && fs::exists(file, ec)) {
          throw Error("'" + shorten(name) + "' is " + a_kind(other) + " plugin (" + shorten(file.string(), 200) +
                      "), not " + a_kind(kind) + ": name " + a_kind(kind) + " plugin here (vnhost plugins lists them)");
        }
      }
    }
    std::vector<std::string> names;
    for (const LoadedPlugin* p : discover()) {
      if (p->descriptor->kind == kind) names.push_back(p->descriptor->name);
    }
    const std::string close = closest_match(name, names);
    throw Error("no " + kind_text + " plugin named '" + shorten(name) + "': looked for " +
                shorten(file_name(kind, name)) + " in " + path_list(search_path_) +
                (close.empty() ? "" : "; did you mean '" + close + "'?") +
                " (add folders with plugin_path in the config or VN_PLUGIN_PATH)");
  }
  const Descriptor& d = *found->descriptor;
  if (d.kind != kind) {
    throw Error(found->file.string() + " holds " + a_kind(d.kind) + " plugin ('" + d.name + "'), not " + a_kind(kind) +
                ": name " + a_kind(kind) + " plugin here");
  }
  return *found;
}

std::vector<const LoadedPlugin*> PluginFinder::discover(std::vector<std::string>* problems) const {
  std::vector<const LoadedPlugin*> plugins;
  std::set<std::pair<Kind, std::string>> seen;
  for (const auto& folder : search_path_) {
    std::error_code ec;
    if (!fs::is_directory(folder, ec)) continue;
    std::vector<fs::path> files;
    for (const auto& entry : fs::directory_iterator(folder, ec)) {
      if (entry.path().extension() == ".so") files.push_back(entry.path());
    }
    std::sort(files.begin(), files.end());
    for (const auto& file : files) {
      try {
        const LoadedPlugin& p = load_plugin(file);
        if (seen.insert({p.descriptor->kind, p.descriptor->name}).second) plugins.push_back(&p);
      } catch (const std::exception& e) {
        if (problems) problems->push_back(e.what());
      }
    }
  }
  return plugins;
}

}  // namespace vn
