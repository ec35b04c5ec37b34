// vn-load-probe FILE: loads one plugin file and exits, so that the process that hosts plugins
// learns whether the file's global objects end the process that loads them (vn/loader.hpp,
// load_plugin). Exit 0: loaded, or dlopen refused it (the host's own load says why);
// non-zero: an exception came out of dlopen; a signal (SIGABRT from std::terminate, a crash):
// the load ended the process.
#include <dlfcn.h>

namespace {
constexpr int kThrew = 113;
}

int main(int argc, char** argv) {
  if (argc != 2) return 2;
  try {
    ::dlopen(argv[1], RTLD_NOW | RTLD_LOCAL);
  } catch (...) {
    return kThrew;
  }
  return 0;
}
