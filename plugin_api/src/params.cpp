#include <vn/params.hpp>

#include <algorithm>
#include <cmath>
#include <sstream>
#include <vn/error.hpp>

namespace vn {
namespace {

std::string number_text(double x) {
  std::ostringstream out;
  out.precision(15);
  out << x;
  std::string s = out.str();
  // A number keeps a decimal point, so it reads back as a number, not an integer.
  if (s.find_first_of(".eEn") == std::string::npos) s += ".0";
  return s;
}

template <class List>
std::string list_text(const List& list) {
  std::string s = "[";
  for (std::size_t i = 0; i < list.size(); ++i) {
    if (i) s += ", ";
    if constexpr (std::is_same_v<typename List::value_type, double>) s += number_text(list[i]);
    else if constexpr (std::is_same_v<typename List::value_type, IntList>) s += list_text(list[i]);
    else s += std::to_string(list[i]);
  }
  return s + "]";
}

// For messages: 1 rather than 1.0.
std::string limit_text(double x) {
  std::ostringstream out;
  out.precision(15);
  out << x;
  return out.str();
}

std::optional<std::string> check_range(double x, const Range& range) {
  if (!std::isfinite(x)) return "must be a finite number";
  if (range.min && x < *range.min) return "must be >= " + limit_text(*range.min);
  if (range.max && x > *range.max) return "must be <= " + limit_text(*range.max);
  return std::nullopt;
}

}  // namespace

std::string_view to_string(ParamType type) {
  switch (type) {
    case ParamType::boolean: return "bool";
    case ParamType::integer: return "int";
    case ParamType::number: return "number";
    case ParamType::string: return "string";
    case ParamType::integer_list: return "list of int";
    case ParamType::number_list: return "list of number";
    case ParamType::integer_table: return "list of int lists";
  }
  return "unknown";
}

ParamType type_of(const ParamValue& value) { return static_cast<ParamType>(value.index()); }

std::string to_string(const ParamValue& value) {
  return std::visit(
      [](const auto& v) -> std::string {
        using T = std::decay_t<decltype(v)>;
        if constexpr (std::is_same_v<T, bool>) return v ? "true" : "false";
        else if constexpr (std::is_same_v<T, std::int64_t>) return std::to_string(v);
        else if constexpr (std::is_same_v<T, double>) return number_text(v);
        else if constexpr (std::is_same_v<T, std::string>) return '"' + v + '"';
        else return list_text(v);
      },
      value);
}

std::optional<std::string> ParamSpec::check(const ParamValue& value) const {
  if (type_of(value) != type) {
    return "must be of type " + std::string(to_string(type)) + ", not " +
           std::string(to_string(type_of(value)));
  }
  return std::visit(
      [this](const auto& v) -> std::optional<std::string> {
        using T = std::decay_t<decltype(v)>;
        if constexpr (std::is_same_v<T, std::int64_t> || std::is_same_v<T, double>) {
          return check_range(static_cast<double>(v), range);
        } else if constexpr (std::is_same_v<T, std::string>) {
          if (choices.empty() || std::find(choices.begin(), choices.end(), v) != choices.end()) {
            return std::nullopt;
          }
          std::string all;
          for (const auto& c : choices) all += (all.empty() ? "" : ", ") + c;
          return "must be one of: " + all;
        } else if constexpr (std::is_same_v<T, IntTable>) {
          for (const auto& row : v)
            for (auto x : row)
              if (auto problem = check_range(static_cast<double>(x), range)) return "entries " + *problem;
          return std::nullopt;
        } else if constexpr (std::is_same_v<T, IntList> || std::is_same_v<T, NumberList>) {
          for (auto x : v)
            if (auto problem = check_range(static_cast<double>(x), range)) return "entries " + *problem;
          return std::nullopt;
        } else {
          return std::nullopt;
        }
      },
      value);
}

Schema& Schema::add(ParamSpec spec) {
  if (find(spec.name)) throw Error("schema declares parameter '" + spec.name + "' twice");
  if (auto problem = spec.check(spec.default_value)) {
    throw Error("schema default of '" + spec.name + "' " + *problem);
  }
  specs_.push_back(std::move(spec));
  return *this;
}

Schema& Schema::boolean(std::string name, bool value, std::string doc) {
  return add({std::move(name), ParamType::boolean, value, std::move(doc), {}, {}});
}
Schema& Schema::integer(std::string name, std::int64_t value, std::string doc, Range range) {
  return add({std::move(name), ParamType::integer, value, std::move(doc), range, {}});
}
Schema& Schema::number(std::string name, double value, std::string doc, Range range) {
  return add({std::move(name), ParamType::number, value, std::move(doc), range, {}});
}
Schema& Schema::string(std::string name, std::string value, std::string doc,
                       std::vector<std::string> choices) {
  return add({std::move(name), ParamType::string, std::move(value), std::move(doc), {}, std::move(choices)});
}
Schema& Schema::integer_list(std::string name, IntList value, std::string doc, Range range) {
  return add({std::move(name), ParamType::integer_list, std::move(value), std::move(doc), range, {}});
}
Schema& Schema::number_list(std::string name, NumberList value, std::string doc, Range range) {
  return add({std::move(name), ParamType::number_list, std::move(value), std::move(doc), range, {}});
}
Schema& Schema::integer_table(std::string name, IntTable value, std::string doc, Range range) {
  return add({std::move(name), ParamType::integer_table, std::move(value), std::move(doc), range, {}});
}

const ParamSpec* Schema::find(std::string_view name) const {
  auto it = std::find_if(specs_.begin(), specs_.end(), [&](const ParamSpec& s) { return s.name == name; });
  return it == specs_.end() ? nullptr : &*it;
}

std::vector<std::string> Schema::names() const {
  std::vector<std::string> names;
  for (const auto& s : specs_) names.push_back(s.name);
  return names;
}

Params Schema::defaults() const {
  Params params;
  for (const auto& s : specs_) params.set(s.name, s.default_value);
  return params;
}

const ParamValue& Params::at(std::string_view name) const {
  auto it = values_.find(name);
  if (it == values_.end()) {
    throw Error("plugin reads parameter '" + std::string(name) + "', which its schema does not declare");
  }
  return it->second;
}

namespace detail {
void param_type_mismatch(std::string_view name, const ParamValue& value, ParamType wanted) {
  throw Error("plugin reads parameter '" + std::string(name) + "' as " + std::string(to_string(wanted)) +
              ", but its schema declares it " + std::string(to_string(type_of(value))));
}
}  // namespace detail

std::string closest_match(std::string_view word, const std::vector<std::string>& candidates) {
  // Levenshtein distance, two rows.
  auto distance = [](std::string_view a, std::string_view b) {
    std::vector<std::size_t> prev(b.size() + 1), cur(b.size() + 1);
    for (std::size_t j = 0; j <= b.size(); ++j) prev[j] = j;
    for (std::size_t i = 1; i <= a.size(); ++i) {
      cur[0] = i;
      for (std::size_t j = 1; j <= b.size(); ++j) {
        cur[j] = std::min({prev[j] + 1, cur[j - 1] + 1, prev[j - 1] + (a[i - 1] != b[j - 1])});
      }
      std::swap(prev, cur);
    }
    return prev[b.size()];
  };
  const std::size_t limit = std::max<std::size_t>(2, word.size() / 3);
  std::string best;
  std::size_t best_distance = limit + 1;
  for (const auto& c : candidates) {
    const std::size_t d = distance(word, c);
    if (d < best_distance) {
      best = c;
      best_distance = d;
    }
  }
  return best;
}

}  // namespace vn
