#pragma once
// Names of enum values as a scenario file writes them, one table per enum
// beside the enum, in whatever library declares it: the typed parameters
// (harness/typed_params.hpp) read and declare an enum field through its
// table, so no library writes its own string-to-enum parser.
//
//   enum class Lens { wide, narrow };
//   inline constexpr std::array<Choice<Lens>, 2> kLensNames{{{"43deg", Lens::wide}, {"70deg", Lens::narrow}}};
#include <array>
#include <cstddef>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

namespace oac {

// One entry of an enum's choice table: the name a scenario file writes.
template <class Enum>
struct Choice {
  const char* name;
  Enum value;
};

// The name of `value` in `choices`; logic_error when the table lacks it (a
// bug in the table, found by the declaration of its default at start-up).
template <class Enum, std::size_t N>
const char* choice_name(const std::array<Choice<Enum>, N>& choices, Enum value) {
  for (const auto& c : choices)
    if (c.value == value) return c.name;
  throw std::logic_error("an enum value has no name in its choice table");
}

// The value named `name`, or nullopt.
template <class Enum, std::size_t N>
std::optional<Enum> choice_value(const std::array<Choice<Enum>, N>& choices, const std::string& name) {
  for (const auto& c : choices)
    if (name == c.name) return c.value;
  return std::nullopt;
}

// The names of a choice table, in its order (for messages and declarations).
template <class Enum, std::size_t N>
std::vector<std::string> choice_names(const std::array<Choice<Enum>, N>& choices) {
  std::vector<std::string> names;
  for (const auto& c : choices) names.emplace_back(c.name);
  return names;
}

}  // namespace oac
