// Fuzz target: a config as vnhost reads it, from the text to the resolved config.yaml.
//
// The input is a config's YAML; its lines "#--set KEY=VALUE" (comments to YAML) are --set
// assignments, applied in order, so a corpus file is also a config to give vnhost:
//   vnhost run FILE --set KEY=VALUE ...
// Good: the config resolves, and its config.yaml resolves again to the same text (what
// --resume compares). Also good: one vn::Error, a one-line message. Anything else fails:
// another exception, a crash, a sanitizer report, a message that is many lines or buries
// the screen, a hang (--timeout).
#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <string>
#include <string_view>
#include <vector>
#include <vn/error.hpp>

#include "experiment/config.hpp"
#include "experiment/experiment.hpp"

namespace {

constexpr std::size_t kLongestMessage = 1000;

[[noreturn]] void fail(const std::string& what) {
  std::fprintf(stderr, "fuzz_config: %s\n", what.c_str());
  std::abort();
}

std::string resolved_text(const vn::host::Config& config) {
  YAML::Emitter out;
  out << vn::host::resolved_config(vn::host::read_spec(config));
  if (!out.good()) fail("the resolved config cannot be written as YAML: " + out.GetLastError());
  return out.c_str();
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string_view text(reinterpret_cast<const char*>(data), size);
  std::vector<std::string> sets;
  for (std::size_t at = 0; at < text.size();) {
    const std::size_t end = std::min(text.find('\n', at), text.size());
    const std::string_view line = text.substr(at, end - at);
    if (line.starts_with("#--set ")) sets.emplace_back(line.substr(7));
    at = end + 1;
  }

  std::string resolved;
  try {
    vn::host::Config config = vn::host::Config::parse(text, "fuzz.yaml");
    for (const auto& assignment : sets) config.set(assignment);
    for (const auto& assignment : sets) config.where(assignment.substr(0, assignment.find('=')));
    resolved = resolved_text(config);
  } catch (const vn::Error& e) {
    const std::string_view message = e.what();
    if (message.find('\n') != std::string_view::npos) fail("a message of several lines: " + std::string(message));
    if (message.size() > kLongestMessage) {
      fail("a message of " + std::to_string(message.size()) + " bytes: " + std::string(message.substr(0, 300)));
    }
    return 0;
  }
  try {
    const std::string again = resolved_text(vn::host::Config::parse(resolved, "config.yaml"));
    if (again != resolved) fail("config.yaml resolves to another config:\n" + resolved + "\n---\n" + again);
  } catch (const vn::Error& e) {
    fail(std::string("the config resolved, but its config.yaml is refused: ") + e.what() + "\n" + resolved);
  }
  return 0;
}
