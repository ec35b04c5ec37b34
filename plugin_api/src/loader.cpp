#include <dlfcn.h>
#include <elf.h>
#include <fcntl.h>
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

std::size_t thread_count() {
  std::error_code ec;
  std::size_t n = 0;
  for (auto it = fs::directory_iterator("/proc/self/task", ec); !ec && it != fs::directory_iterator();
       it.increment(ec)) {
    ++n;
  }
  return n;
}

// A plugin's static initialisers run inside dlopen, and an exception one throws cannot leave
// it: the process ends in std::terminate whatever catches surround the call. So the file is
// loaded first by a child process, and one that ends its child is refused in one line. Only
// while this process has one thread (vnhost, vn-conform as they load their plugins): the fork
// of a threaded process (a Python interpreter) could inherit another thread's locks, and
// there the plugin loads unprobed.
void probe_load(const fs::path& file) {
  if (thread_count() != 1) return;
  const pid_t pid = ::fork();
  if (pid < 0) return;  // no probe: the load itself goes on
  if (pid == 0) {
    if (const int null = ::open("/dev/null", O_WRONLY); null >= 0) {
      ::dup2(null, STDOUT_FILENO);
      ::dup2(null, STDERR_FILENO);
    }
    // Whether the exception ends the process inside dlopen or comes out of it depends on
    // the unwinder's path through the loader; the child never goes back to the caller.
    constexpr int kThrew = 113;
    try {
      ::dlopen(file.c_str(), RTLD_NOW | RTLD_LOCAL);
    } catch (...) {
      ::_exit(kThrew);
    }
    ::_exit(0);
  }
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
