#include "figures/flights.hpp"

#include <array>
#include <utility>

namespace vn::host {
namespace {

constexpr std::array<std::pair<Outcome, std::string_view>, 5> kNames{{{Outcome::reached, "reached"},
                                                                      {Outcome::collided, "collided"},
                                                                      {Outcome::out_of_bounds, "out_of_bounds"},
                                                                      {Outcome::ended, "ended"},
                                                                      {Outcome::timed_out, "timed_out"}}};
}  // namespace

std::string_view to_string(Outcome outcome) {
  for (const auto& [o, name] : kNames)
    if (o == outcome) return name;
  return "ended";
}

std::optional<Outcome> outcome_named(std::string_view name) {
  for (const auto& [o, n] : kNames)
    if (n == name) return o;
  return std::nullopt;
}

std::string_view outcome_label(Outcome outcome) {
  switch (outcome) {
    case Outcome::out_of_bounds:
      return "out of bounds";
    case Outcome::ended:
      return "ended otherwise";
    case Outcome::timed_out:
      return "timed out";
    default:
      return to_string(outcome);
  }
}

}  // namespace vn::host
