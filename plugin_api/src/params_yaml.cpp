#include <algorithm>
#include <vn/error.hpp>
#include <vn/params_yaml.hpp>

namespace vn {
namespace {

template <class T>
bool scalar_as(const YAML::Node& node, T& out) {
  if (!node.IsScalar()) return false;
  try {
    out = node.as<T>();
    return true;
  } catch (const YAML::Exception&) {
    return false;
  }
}

std::string join(const std::string& parent, const std::string& key) {
  return parent.empty() ? key : parent + "." + key;
}

}  // namespace

Assignment parse_assignment(const std::string& text, const std::string& usage) {
  // What messages echo of it: a pasted 100k-character value must not bury them.
  const std::string shown = "--set '" + shorten(text) + "': ";
  const auto equals = text.find('=');
  if (equals == std::string::npos || equals == 0) throw Error(shown + usage);
  Assignment a{text.substr(0, equals), {}};
  try {
    a.value = YAML::Load(text.substr(equals + 1));
  } catch (const YAML::Exception& e) {
    throw Error(shown + "the value is not valid YAML: " + shorten(e.msg));
  }
  return a;
}

Params params_from_assignments(const std::vector<std::string>& assignments, const std::string& option,
                               const Schema& schema, const std::string& owner, const std::string& help) {
  YAML::Node map(YAML::NodeType::Map);
  for (const std::string& text : assignments) {
    auto [key, value] =
        parse_assignment(text, "expected key=value, a parameter of " + owner + " (" + help + " lists them)");
    map[key] = value;
  }
  // "params" makes the messages say "parameter"; the option itself names the bare key.
  const Locate where = [&](const std::string& path) { return option + " " + path.substr(path.find('.') + 1); };
  return params_from_yaml(map, "params", schema, where, owner, help);
}

std::string describe(const YAML::Node& node) {
  if (node.IsMap()) return "a map";
  if (node.IsSequence()) return "a list";
  if (node.IsNull()) return "empty";
  return "'" + shorten(node.Scalar()) + "'";
}

std::string unknown_key_hint(const std::string& key, const std::vector<std::string>& known) {
  const std::string close = closest_match(key, known);
  if (!close.empty()) return "; did you mean '" + close + "'?";
  std::string all;
  for (const auto& k : known) all += (all.empty() ? "" : ", ") + k;
  return all.empty() ? "; it takes no keys" : "; the keys are: " + all;
}

bool value_from_yaml(const YAML::Node& node, ParamType type, ParamValue& out) {
  switch (type) {
    case ParamType::boolean: {
      bool b;
      // yaml-cpp also reads y/n/on/off as booleans; only true/false are unambiguous.
      if (!scalar_as(node, b) || (node.Scalar() != "true" && node.Scalar() != "false")) return false;
      out = b;
      return true;
    }
    case ParamType::integer: {
      std::int64_t i;
      if (!scalar_as(node, i)) return false;
      out = i;
      return true;
    }
    case ParamType::number: {
      double d;
      if (!scalar_as(node, d)) return false;
      out = d;
      return true;
    }
    case ParamType::string:
      if (!node.IsScalar()) return false;
      out = node.Scalar();
      return true;
    case ParamType::integer_list:
    case ParamType::number_list: {
      if (!node.IsSequence()) return false;
      const bool ints = type == ParamType::integer_list;
      IntList int_values;
      NumberList number_values;
      for (const auto& item : node) {
        ParamValue v;
        if (!value_from_yaml(item, ints ? ParamType::integer : ParamType::number, v)) return false;
        if (ints) int_values.push_back(std::get<std::int64_t>(v));
        else number_values.push_back(std::get<double>(v));
      }
      if (ints) out = std::move(int_values);
      else out = std::move(number_values);
      return true;
    }
    case ParamType::integer_table: {
      if (!node.IsSequence()) return false;
      IntTable table;
      for (const auto& row : node) {
        ParamValue v;
        if (!value_from_yaml(row, ParamType::integer_list, v)) return false;
        table.push_back(std::get<IntList>(v));
      }
      out = std::move(table);
      return true;
    }
  }
  return false;
}

Params params_from_yaml(const YAML::Node& node, const std::string& key_path, const Schema& schema,
                        const Locate& where, const std::string& owner, const std::string& help,
                        const std::vector<std::string>& sections) {
  Params params = schema.defaults();
  if (!node.IsDefined() || node.IsNull()) return params;
  if (!node.IsMap()) {
    throw Error(where(key_path) + ": " + key_path + " must be a map of parameters for " + owner + ", not " +
                describe(node));
  }
  for (const auto& entry : node) {
    const std::string key = entry.first.Scalar();
    const std::string path = join(key_path, key);
    if (std::find(sections.begin(), sections.end(), key) != sections.end()) continue;
    const ParamSpec* spec = schema.find(key);
    if (!spec) {
      std::vector<std::string> known = schema.names();
      known.insert(known.end(), sections.begin(), sections.end());
      const char* what = key_path.ends_with("params") ? "parameter" : "key";
      throw Error(where(path) + ": unknown " + what + " '" + shorten(key) + "' at " + shorten(path) + " for " + owner +
                  unknown_key_hint(key, known) + " (" + help + ")");
    }
    ParamValue value;
    if (!value_from_yaml(entry.second, spec->type, value)) {
      throw Error(where(path) + ": " + shorten(path) + " must be of type " + std::string(to_string(spec->type)) + ", not " +
                  describe(entry.second) + " (" + spec->doc + ")");
    }
    if (auto problem = spec->check(value)) {
      throw Error(where(path) + ": " + shorten(path) + " = " + shorten(to_string(value)) + " " + *problem + " (" + spec->doc + ")");
    }
    params.set(key, std::move(value));
  }
  return params;
}

}  // namespace vn
