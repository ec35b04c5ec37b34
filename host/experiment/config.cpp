#include "experiment/config.hpp"

#include <algorithm>
#include <cstdio>
#include <fstream>
#include <set>
#include <sstream>
#include <vector>
#include <vn/error.hpp>
#include <vn/params_yaml.hpp>

namespace vn::host {
namespace fs = std::filesystem;
namespace {

std::string location(const std::string& file, const YAML::Mark& mark) {
  if (mark.is_null()) return file;
  return file + ":" + std::to_string(mark.line + 1) + ":" + std::to_string(mark.column + 1);
}

// How deeply `text` nests, roughly: open brackets outside quotes and comments, plus the
// block levels of its indentation and "- " items. Only asked once yaml-cpp has failed, to
// say why: past a thousand levels or so it gives up with "bad file".
int nesting_depth(std::string_view text) {
  int deepest = 0, flow = 0;
  std::vector<std::size_t> indents;
  std::stringstream lines{std::string(text)};
  for (std::string line; std::getline(lines, line);) {
    std::size_t at = line.find_first_not_of(' ');
    if (at == std::string::npos || line[at] == '#') continue;
    if (flow == 0) {
      while (!indents.empty() && indents.back() >= at) indents.pop_back();
      indents.push_back(at);
      for (; at != std::string::npos && line.compare(at, 2, "- ") == 0; at = line.find_first_not_of(' ', at + 1)) {
        indents.push_back(at + 1);
      }
      if (at == std::string::npos) {  // a line of dashes alone ("- -")
        deepest = std::max(deepest, static_cast<int>(indents.size()));
        continue;
      }
    }
    char quote = 0;
    for (; at < line.size(); ++at) {
      const char c = line[at];
      if (quote) {
        if (c == quote) quote = 0;
      } else if (c == '\'' || c == '"') {
        quote = c;
      } else if (c == '#') {
        break;
      } else if (c == '[' || c == '{') {
        deepest = std::max(deepest, static_cast<int>(indents.size()) + ++flow);
      } else if ((c == ']' || c == '}') && flow > 0) {
        --flow;
      }
    }
    deepest = std::max(deepest, static_cast<int>(indents.size()) + flow);
  }
  return deepest;
}

YAML::Node parse_yaml(std::string_view text, const std::string& file, int max_depth) {
  try {
    return YAML::Load(std::string(text));
  } catch (const YAML::ParserException& e) {
    if (nesting_depth(text) > max_depth) {
      throw Error(location(file, e.mark) + ": the config is nested deeper than " + std::to_string(max_depth) +
                  " levels (a config is a few levels deep; look for runaway brackets or indentation)");
    }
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
    if (out[key])
      out[key] = merge(out[key], entry.second);
    else
      out[key] = YAML::Clone(entry.second);
  }
  return out;
}

// A config's text reaches config.yaml, summary.json and the CSV headers; JSON is UTF-8, and
// a byte that is not (a name typed in Latin-1, $'n\xff') once failed the run's last write
// after every episode had trained. So it is refused where it is read.
std::string not_utf8(std::string_view text) {
  const std::size_t at = first_non_utf8(text);
  if (at == text.size()) return {};
  char byte[8];
  std::snprintf(byte, sizeof byte, "0x%02x", static_cast<unsigned char>(text[at]));
  return std::string("'") + shorten(text) + "' is not UTF-8 text (byte " + byte + " at position " +
         std::to_string(at + 1) + "); a config is UTF-8, as vnhost's JSON outputs are: write it in UTF-8";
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
  if (node.IsScalar()) {
    if (const std::string bad = not_utf8(node.Scalar()); !bad.empty()) {
      throw Error(location(file, node.Mark()) + ": the value at " + shorten(path) + " " + bad);
    }
  }
  if (node.IsMap()) {
    std::set<std::string> keys;
    for (const auto& entry : node) {
      const std::string key = entry.first.Scalar();
      if (const std::string bad = not_utf8(key); !bad.empty()) {
        throw Error(location(file, entry.first.Mark()) + ": the key " + bad);
      }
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
  config.root_ = parse_yaml(yaml, name.string(), kMaxDepth);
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
  const std::string shown = shorten(text);
  if (const std::string bad = not_utf8(text); !bad.empty()) throw Error("--set " + bad);
  const auto [key_path, value] = parse_assignment(text, usage);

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
        throw Error("--set '" + shown + "': " + walked + " is a list; address its entries by position (" + walked +
                    ".0)");
      }
      if (index >= node.size()) {
        throw Error("--set '" + shown + "': " + walked + " has " + std::to_string(node.size()) +
                    " entries, so there is no entry " + key);
      }
      if (last)
        node[index] = value;
      else
        node.reset(node[index]);
    } else if (node.IsMap() || node.IsNull()) {
      if (last)
        node[key] = value;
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
