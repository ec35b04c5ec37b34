#include "outputs/provenance.hpp"

#include <fmt/format.h>
#include <xxhash.h>

#include <fstream>
#include <memory>
#include <vn/error.hpp>

namespace vn::host {

std::string file_hash(const std::filesystem::path& file) {
  std::ifstream in(file, std::ios::binary);
  if (!in) throw Error("cannot read " + file.string() + " to hash it");
  const std::unique_ptr<XXH3_state_t, decltype(&XXH3_freeState)> state(XXH3_createState(), &XXH3_freeState);
  XXH3_128bits_reset(state.get());
  std::vector<char> chunk(1 << 20);
  while (in.read(chunk.data(), static_cast<std::streamsize>(chunk.size())) || in.gcount() > 0) {
    XXH3_128bits_update(state.get(), chunk.data(), static_cast<std::size_t>(in.gcount()));
  }
  const XXH128_hash_t h = XXH3_128bits_digest(state.get());
  return fmt::format("{:016x}{:016x}", h.high64, h.low64);
}

Provenance provenance_of(const Experiment& ex) {
  Provenance p{VN_VERSION, source_commit(), {}};
  for (const auto& [role, plugin] : plugins_by_role(ex.spec)) {
    const Descriptor& d = *plugin->descriptor;
    p.plugins.push_back({role, d.name, d.version, plugin->file.string(), file_hash(plugin->file)});
  }
  return p;
}

std::string provenance_comment(const Provenance& p) {
  std::string text = fmt::format("# made by vnhost {} (source {}) with the plugins:\n", p.vnhost_version, p.source_commit);
  for (const auto& b : p.plugins) {
    text += fmt::format("#   {}: {} {}, {}, xxh3 {}\n", b.role, b.name, b.version, b.file, b.xxh3);
  }
  return text;
}

}  // namespace vn::host
