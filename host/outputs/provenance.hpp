// What produced a run: this vnhost (its version, from CMake's project(), and the git commit
// of the source tree it was built from) and each plugin it loaded (name, version, file, and
// a hash of the file's bytes, so that two builds of one version tell apart). config.yaml
// carries it as comments at its top, summary.json as its "provenance" object, and
// `vnhost report` lists it per variant and warns where a variant's runs differ.
#pragma once

#include <string>
#include <vector>

#include "experiment/experiment.hpp"

namespace vn::host {

// The git commit of the source tree ("-modified" when its files differed), or "unknown";
// found again at every build (cmake/source_commit.cmake).
const char* source_commit();

struct PluginBuild {
  std::string role;  // env, agent, buffer, exploration.guide, rewards.<i>
  std::string name, version, file;
  std::string xxh3;  // XXH3-128 of the file's bytes, 32 hex digits
};

struct Provenance {
  std::string vnhost_version;  // VN_VERSION
  std::string source_commit;
  std::vector<PluginBuild> plugins;
};

Provenance provenance_of(const Experiment& ex);

// "# made by vnhost 0.1.0 (source 1234abcd5678), plugins:\n#   env neighborhood 1.0.0 ..."
std::string provenance_comment(const Provenance& p);

// XXH3-128 of a file's bytes as 32 hex digits; throws vn::Error when it cannot be read.
std::string file_hash(const std::filesystem::path& file);

}  // namespace vn::host
