// An experiment config: the YAML file, the files it builds on through `base:`, and the
// `--set` overrides, merged into one tree that remembers where every value came from.
#pragma once

#include <yaml-cpp/yaml.h>

#include <filesystem>
#include <map>
#include <string>
#include <string_view>
#include <vector>

namespace vn::host {

class Config {
 public:
  // Reads `file` and, first, the chain of files its `base:` keys name (relative to the
  // file that names them), deep-merged: maps merge key by key, anything else — scalars
  // and lists — is replaced by the file that builds on it. A missing file, a YAML error
  // or a cycle of bases throws vn::Error naming the file and line.
  static Config load(const std::filesystem::path& file);

  // A config from YAML text, for tools and tests; `name` stands for the file in messages.
  static Config parse(std::string_view yaml, const std::filesystem::path& name);

  // Applies one `--set key.path=value`; value is YAML (3, 0.5, true, [400, 300], text).
  // List entries are addressed by position: rewards.0.weight=2.
  void set(std::string_view assignment);

  const YAML::Node& root() const { return root_; }
  const std::filesystem::path& file() const { return file_; }
  std::filesystem::path directory() const { return file_.parent_path(); }

  // Where the value at `key_path` was written: "configs/x.yaml:12:5", or "--set a.b=1".
  // For a key that is not there, where its closest enclosing section was written.
  std::string where(std::string_view key_path) const;

 private:
  Config() = default;
  static constexpr int kMaxDepth = 32;
  static constexpr std::size_t kMaxValues = 100000;
  void record_origins(const YAML::Node& node, const std::string& path, const std::string& file, int depth = 0);

  YAML::Node root_;
  std::filesystem::path file_;
  std::map<std::string, std::string, std::less<>> origins_;
};

// The config a command starts from: a config file with its --set values applied in order,
// or, given a run folder, the config.yaml that run wrote.
Config load_config(const std::filesystem::path& config_or_run_folder, const std::vector<std::string>& sets);

// "a.b" + "c" -> "a.b.c"; "" + "c" -> "c".
std::string join_path(std::string_view parent, std::string_view key);

}  // namespace vn::host
