#pragma once
// Text of numbers and lists for messages and generated docs, defined once.
#include <array>
#include <charconv>
#include <string>
#include <string_view>
#include <vector>

namespace oac {

// The shortest text that reads back to the same double ("2.5", "1e+05"), as
// validation messages print a value ("got 2.5").
inline std::string num_text(double v) {
  std::array<char, 64> buf{};
  const auto r = std::to_chars(buf.data(), buf.data() + buf.size(), v);
  return std::string(buf.data(), r.ptr);
}

// The items with `separator` between them ("a, b, c"). A separator is written
// only once something has been written, so empty items at the front add none
// (the messages built with it have always read that way).
inline std::string join(const std::vector<std::string>& items, std::string_view separator = ", ") {
  std::string out;
  for (const auto& item : items) {
    if (!out.empty()) out += separator;
    out += item;
  }
  return out;
}

}  // namespace oac
