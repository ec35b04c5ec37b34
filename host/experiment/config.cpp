#include "experiment/config.hpp"

#include <fstream>
#include <set>
#include <sstream>
#include <vn/error.hpp>
#include <vn/params_yaml.hpp>

namespace vn::host {
namespace fs = std::filesystem;
namespace {

std::string location(const std::string& file, const YAML::Mark& mark) {
  if (mark.is_null()) return file;
  return file + ":" + std::to_string(mark.line + 1) + ":" + std::to_string(mark.column + 1);
}

YAML::Node parse_yaml(std::string_view text, const std::string& file) {
  try {
    return YAML::Load(std::string(text));
  } catch (const YAML::ParserException& e) {
    // yaml-cpp's message can quote the offending character raw: a NUL, a newline.
    throw Error(location(file, e.mark) + ": YAML syntax error: " + shorten(e.msg));
  }
}

// Maps merge key by key; anything else is replaced.
YAML::Node merge(const YAML::Node& base, const YAML::Node& over) {
  if (!base.IsMap() || !over.IsMap()) return YAML::Clone(over);
  YAML::Node out = YAML::Clone(base);
  for (const auto& entry : over) {
    const std::string key = entry.first.Scalar();
    if (out[key]) out[key] = merge(out[key], entry.second);
    else out[key] = YAML::Clone(entry.second);
  }
  return out;
}

}  // namespace

std::string join_path(std::string_view parent, std::string_view key) {
  return parent.empty() ? std::string(key) : std::string(parent) + "." + std::string(key);
}

void Config::record_origins(const YAML::Node& node, const std::string& path, const std::string& file, int depth) {
  // YAML aliases make a tree a graph: `a: &a [*a]` refers to itself, and nine aliases of
  // ten aliases each ("billion laughs") stand for 10^9 values. A config is a few levels
  // deep and a few hundred values big, so both caps leave real configs far inside.
  if (depth > kMaxDepth) {
    throw Error(location(file, node.Mark()) + ": the config is nested deeper than " + std::to_string(kMaxDepth) +
                " levels at " + shorten(path) + " (does a YAML alias refer to itself?)");
  }
  if (origins_.size() >= kMaxValues) {
    throw Error(location(file, node.Mark()) + ": the config holds more than " + std::to_string(kMaxValues) +
                " values (do YAML aliases repeat each other?)");
  }
  origins_[path] = location(file, node.Mark());
  if (node.IsMap()) {
    std::set<std::string> keys;
    for (const auto& entry : node) {
      const std::string key = entry.first.Scalar();
      // yaml-cpp keeps the first of two equal keys and drops the second without a word.
      if (!keys.insert(key).second) {
        throw Error(location(file, entry.first.Mark()) + ": key '" + shorten(join_path(path, key)) +
                    "' appears twice in this map; keep one");
      }
      record_origins(entry.second, join_path(path, key), file, depth + 1);
    }
  } else if (node.IsSequence()) {
    for (std::size_t i = 0; i < node.size(); ++i) {
      record_origins(node[i], join_path(path, std::to_string(i)), file, depth + 1);
    }
  }
}

Config Config::parse(std::string_view yaml, const fs::path& name) {
  Config config;
  config.file_ = name;
  config.root_ = parse_yaml(yaml, name.string());
  if (config.root_.IsNull()) config.root_ = YAML::Node(YAML::NodeType::Map);
  if (!config.root_.IsMap()) {
    throw Error(location(name.string(), config.root_.Mark()) +
                ": a config is a map of sections (run:, env:, agent:, buffer:, rewards:, ...)");
  }
  config.record_origins(config.root_, "", name.string());
  return config;
}

Config Config::load(const fs::path& file) {
  // The chain of bases, the named file last.
  std::vector<fs::path> chain;
  std::set<fs::path> seen;
  fs::path current = file;
  std::vector<Config> parts;
  for (;;) {
    std::error_code ec;
    const fs::path canonical = fs::weakly_canonical(current, ec);
    if (!fs::is_regular_file(current, ec)) {
      const std::string named_by = chain.empty() ? "" : " (the base of " + chain.back().string() + ")";
      throw Error("config file " + shorten(current.string()) + " not found" + named_by);
    }
    if (!seen.insert(canonical).second) {
      throw Error("config " + chain.back().string() + ": its base chain comes back to " + current.string() +
                  "; a base may not include itself");
    }
    std::ifstream in(current);
    std::stringstream text;
    text << in.rdbuf();
    parts.push_back(parse(text.str(), current));
    chain.push_back(current);
    const YAML::Node base = parts.back().root_["base"];
    if (!base) break;
    if (!base.IsScalar() || base.Scalar().empty()) {
      throw Error(parts.back().where("base") + ": base must name one config file, relative to this one");
    }
    current = (current.parent_path() / base.Scalar()).lexically_normal();
  }

  Config config = std::move(parts.back());
  for (auto part = parts.rbegin() + 1; part != parts.rend(); ++part) {
    config.root_ = merge(config.root_, part->root_);
    for (auto& [path, origin] : part->origins_) config.origins_[path] = origin;
  }
  config.root_.remove("base");
  config.file_ = file;
  return config;
}

void Config::set(std::string_view assignment) {
  const std::string text(assignment);
  const std::string usage = "expected KEY.PATH=VALUE, e.g. --set agent.params.gamma=0.98";
  const auto [key_path, value] = parse_assignment(text, usage);
  const std::string shown = shorten(text);

  std::vector<std::string> keys;
  std::stringstream split(key_path);
  for (std::string key; std::getline(split, key, '.');) {
    if (key.empty()) throw Error("--set '" + shown + "': " + usage);
    keys.push_back(key);
  }
  if (key_path.back() == '.') throw Error("--set '" + shown + "': " + usage);

  // Walk down, making sections that do not exist yet; validation later names any key
  // that the config does not know.
  YAML::Node node = root_;
  std::string walked;
  for (std::size_t i = 0; i < keys.size(); ++i) {
    const std::string& key = keys[i];
    const bool last = i + 1 == keys.size();
    if (node.IsSequence()) {
      std::size_t index = 0;
      try {
        std::size_t used = 0;
        index = std::stoul(key, &used);
        if (used != key.size()) throw std::invalid_argument(key);
      } catch (const std::exception&) {
        throw Error("--set '" + shown + "': " + walked + " is a list; address its entries by position (" +
                    walked + ".0)");
      }
      if (index >= node.size()) {
        throw Error("--set '" + shown + "': " + walked + " has " + std::to_string(node.size()) +
                    " entries, so there is no entry " + key);
      }
      if (last) node[index] = value;
      else node.reset(node[index]);
    } else if (node.IsMap() || node.IsNull()) {
      if (last) node[key] = value;
      else {
        if (!node[key]) node[key] = YAML::Node(YAML::NodeType::Map);
        node.reset(node[key]);
      }
    } else {
      throw Error("--set '" + shown + "': " + walked + " is a value, not a section");
    }
    walked = join_path(walked, key);
  }
  // A --set value has no line: every path in it is credited to the --set itself.
  record_origins(value, key_path, "");
  for (auto& [path, origin] : origins_) {
    if (path == key_path || path.starts_with(key_path + ".")) origin = "--set " + shown;
  }
  // Sections the --set made are credited to it too.
  for (std::string path = key_path; path.find('.') != std::string::npos;) {
    path = path.substr(0, path.rfind('.'));
    origins_.try_emplace(path, "--set " + shown);
  }
}

std::string Config::where(std::string_view key_path) const {
  std::string path(key_path);
  for (;;) {
    if (auto it = origins_.find(path); it != origins_.end()) return it->second;
    if (path.empty()) return file_.string();
    const auto dot = path.rfind('.');
    path = dot == std::string::npos ? "" : path.substr(0, dot);
  }
}

Config load_config(const std::filesystem::path& path, const std::vector<std::string>& sets) {
  std::error_code ec;  // a path too long to look at is, like a missing one, for Config::load to name
  Config config = Config::load(std::filesystem::is_directory(path, ec) ? path / "config.yaml" : path);
  for (const auto& assignment : sets) config.set(assignment);
  return config;
}

}  // namespace vn::host
