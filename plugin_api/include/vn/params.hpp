// A plugin's parameters: the schema it declares (name, type, default, doc, limits) and the
// validated values it is constructed with.
//
// The host checks a config's `params:` against the schema before the plugin is built:
// unknown keys, wrong types and out-of-range values are errors that name the file, line
// and key path. A misspelled hyperparameter never falls back to its default in silence.
#pragma once

#include <cstdint>
#include <map>
#include <optional>
#include <string>
#include <string_view>
#include <variant>
#include <vector>

namespace vn {

using IntList = std::vector<std::int64_t>;
using NumberList = std::vector<double>;
using IntTable = std::vector<IntList>;  // e.g. conv layers as [[out_channels, kernel, stride], ...]

// Alternatives in the order of ParamType.
using ParamValue = std::variant<bool, std::int64_t, double, std::string, IntList, NumberList, IntTable>;

enum class ParamType { boolean, integer, number, string, integer_list, number_list, integer_table };

std::string_view to_string(ParamType type);
ParamType type_of(const ParamValue& value);
std::string to_string(const ParamValue& value);  // as YAML flow: 0.99, [400, 300], "td3"

// Inclusive limits for integer and number parameters (and the elements of lists).
struct Range {
  std::optional<double> min;
  std::optional<double> max;
};

struct ParamSpec {
  std::string name;
  ParamType type;
  ParamValue default_value;
  std::string doc;
  Range range;
  std::vector<std::string> choices;  // allowed values of a string parameter; empty: any

  // Why `value` is not acceptable for this parameter (type, range, choices), or nothing.
  std::optional<std::string> check(const ParamValue& value) const;
};

class Params;

namespace detail {
[[noreturn]] void param_type_mismatch(std::string_view name, const ParamValue& value, ParamType wanted);
}

// Built with chained calls in a plugin's static schema() function:
//   return vn::Schema{}
//       .number("gamma", 0.99, "discount factor", {.min = 0, .max = 1})
//       .integer("batch_size", 256, "transitions per update", {.min = 1});
class Schema {
 public:
  Schema& boolean(std::string name, bool value, std::string doc);
  Schema& integer(std::string name, std::int64_t value, std::string doc, Range range = {});
  Schema& number(std::string name, double value, std::string doc, Range range = {});
  Schema& string(std::string name, std::string value, std::string doc,
                 std::vector<std::string> choices = {});
  Schema& integer_list(std::string name, IntList value, std::string doc, Range range = {});
  Schema& number_list(std::string name, NumberList value, std::string doc, Range range = {});
  Schema& integer_table(std::string name, IntTable value, std::string doc, Range range = {});

  const std::vector<ParamSpec>& specs() const { return specs_; }
  const ParamSpec* find(std::string_view name) const;
  std::vector<std::string> names() const;
  Params defaults() const;

 private:
  Schema& add(ParamSpec spec);
  std::vector<ParamSpec> specs_;
};

// Validated values, one per schema entry. Reading a name the schema does not declare, or
// with the wrong type, is a programming error in the plugin and throws vn::Error.
class Params {
 public:
  bool boolean(std::string_view name) const { return get<bool>(name); }
  std::int64_t integer(std::string_view name) const { return get<std::int64_t>(name); }
  double number(std::string_view name) const { return get<double>(name); }
  const std::string& string(std::string_view name) const { return get<std::string>(name); }
  const IntList& integer_list(std::string_view name) const { return get<IntList>(name); }
  const NumberList& number_list(std::string_view name) const { return get<NumberList>(name); }
  const IntTable& integer_table(std::string_view name) const { return get<IntTable>(name); }

  void set(std::string name, ParamValue value) { values_[std::move(name)] = std::move(value); }
  bool contains(std::string_view name) const { return values_.find(name) != values_.end(); }
  const std::map<std::string, ParamValue, std::less<>>& values() const { return values_; }

 private:
  template <class T>
  const T& get(std::string_view name) const;
  const ParamValue& at(std::string_view name) const;
  std::map<std::string, ParamValue, std::less<>> values_;
};

template <class T>
const T& Params::get(std::string_view name) const {
  const ParamValue& value = at(name);
  if (const T* typed = std::get_if<T>(&value)) return *typed;
  detail::param_type_mismatch(name, value,
                              static_cast<ParamType>(ParamValue(std::in_place_type<T>).index()));
}

// The closest of `candidates` to `word` (edit distance at most a third of its length,
// at least 2), for "did you mean" hints; empty when none is close.
std::string closest_match(std::string_view word, const std::vector<std::string>& candidates);

}  // namespace vn
