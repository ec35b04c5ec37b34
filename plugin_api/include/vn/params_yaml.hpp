// Plugin parameters from YAML: how a program that hosts plugins reads a `params:` map
// against a plugin's schema (vnhost for configs, vn-conform for --set), with messages that
// say where the bad value was written.
#pragma once

#include <yaml-cpp/yaml.h>

#include <functional>
#include <string>
#include <vector>
#include <vn/params.hpp>

namespace vn {

// Where the value at a key path was written, e.g. "configs/x.yaml:12:5" or "--set a.b=1".
using Locate = std::function<std::string(const std::string& key_path)>;

// Reads the map `node`, found at `key_path`, into Params: every key must be in `schema`
// (else an error with a "did you mean"), every value of its declared type and range;
// missing keys keep their defaults. `owner` names what the map configures ("agent 'td3'"),
// `help` where to read the schema ("vnhost plugins show td3"). Keys in `sections` are
// sub-maps read on their own and skipped here. Problems throw vn::Error.
Params params_from_yaml(const YAML::Node& node, const std::string& key_path, const Schema& schema,
                        const Locate& where, const std::string& owner, const std::string& help,
                        const std::vector<std::string>& sections = {});

// One `--set KEY=VALUE`, as vnhost, `vnhost plugins show` and vn-conform all take it: the
// key and the value read as YAML (3, 0.5, true, [400, 300], text). No '=', an empty key, or
// a value that is not YAML throws vn::Error naming the assignment (shortened); `usage`
// ends the first message, saying what is expected ("expected KEY.PATH=VALUE, e.g. ...").
struct Assignment {
  std::string key;
  YAML::Node value;
};
Assignment parse_assignment(const std::string& text, const std::string& usage);

// A plugin's params from `option KEY=VALUE` assignments (vnhost plugins show's and
// vn-conform's --set, vn-conform's --env-set), each key one param, checked as
// params_from_yaml checks a params: map; messages locate a value as "--set KEY".
Params params_from_assignments(const std::vector<std::string>& assignments, const std::string& option,
                               const Schema& schema, const std::string& owner, const std::string& help);

// `node` as a value of `type`; false when it is not one. Booleans are true/false only.
bool value_from_yaml(const YAML::Node& node, ParamType type, ParamValue& out);

// A YAML value in a message: "a map", "a list", "empty", "'two'".
std::string describe(const YAML::Node& node);

// "; did you mean 'gamma'?", or the list of known keys when none is close.
std::string unknown_key_hint(const std::string& key, const std::vector<std::string>& known);

}  // namespace vn
