#pragma once
// Field by field comparison of two compiled models, generic over mjModel
// through mjxmacro.h: every size, option, statistic and array. For the
// models now built as specs against the MJCF text they replaced (compiled
// inside the test only).
#include <mujoco/mujoco.h>
#include <mujoco/mjxmacro.h>

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <string>
#include <type_traits>
#include <vector>

namespace oac::test {

struct ModelDifference {
  std::string field;
  bool integral = true;       // int or char (or a size): any difference is a structural one
  // Floating fields: the largest |a - b| / max(|a|, |b|, 1e-6), relative but
  // for values near 0 (a bounding box edge at 1e-18 instead of 0).
  double max_relative = 0;
  double max_absolute = 0;
};

template <typename T>
void compare_field(const char* name, const T* a, const T* b, std::size_t count, std::vector<ModelDifference>& out) {
  if (std::memcmp(a, b, count * sizeof(T)) == 0) return;
  ModelDifference d{name, !std::is_floating_point_v<T>, 0, 0};
  if constexpr (std::is_floating_point_v<T>) {
    for (std::size_t i = 0; i < count; ++i) {
      const double x = a[i], y = b[i];
      if (x == y || (std::isnan(x) && std::isnan(y))) continue;
      const double abs = std::abs(x - y);
      d.max_absolute = std::max(d.max_absolute, abs);
      d.max_relative = std::max(d.max_relative, abs / std::max({std::abs(x), std::abs(y), 1e-6}));
    }
    if (d.max_absolute == 0) return;  // only NaNs, or -0 against 0
  }
  out.push_back(d);
}

// Every field in which the models differ; empty if they are bit-equal. The
// arrays are compared only when the sizes agree.
inline std::vector<ModelDifference> model_differences(const mjModel* a, const mjModel* b) {
  std::vector<ModelDifference> out;
#define X(name) \
  if (a->name != b->name) out.push_back({#name, true, 0, 0});
  MJMODEL_SIZES
#undef X
  // The sizes MJMODEL_SIZES leaves out that the arrays below count in.
#define X(type, name, nr, nc) \
  if (a->nr != b->nr) out.push_back({"size " #nr " of " #name, true, 0, 0});
  MJMODEL_POINTERS
#undef X
  if (!out.empty()) return out;
#define X(type, name, n) compare_field(#name, &a->opt.name, &b->opt.name, 1, out);
#define XVEC(type, name, n) compare_field(#name, a->opt.name, b->opt.name, n, out);
  MJOPTION_FIELDS
#undef X
#undef XVEC
#define X(name, n) compare_field("stat." #name, &a->stat.name, &b->stat.name, 1, out);
#define XVEC(name, n) compare_field("stat." #name, a->stat.name, b->stat.name, n, out);
  MJSTATISTIC_FIELDS
#undef X
#undef XVEC
#define X(type, name, n) compare_field("vis.global." #name, &a->vis.global.name, &b->vis.global.name, 1, out);
  MJVISUAL_GLOBAL_FIELDS
#undef X
#define X(type, name, n) compare_field("vis.map." #name, &a->vis.map.name, &b->vis.map.name, 1, out);
  MJVISUAL_MAP_FIELDS
#undef X
#define X(type, name, n) compare_field("vis.headlight." #name, &a->vis.headlight.name, &b->vis.headlight.name, 1, out);
#define XVEC(type, name, n) compare_field("vis.headlight." #name, a->vis.headlight.name, b->vis.headlight.name, n, out);
  MJVISUAL_HEADLIGHT_FIELDS
#undef X
#undef XVEC
  MJMODEL_POINTERS_PREAMBLE(a)
#define X(type, name, nr, nc) \
  compare_field(#name, a->name, b->name, static_cast<std::size_t>(a->nr) * static_cast<std::size_t>(nc), out);
  MJMODEL_POINTERS
#undef X
  return out;
}

inline std::string describe(const std::vector<ModelDifference>& differences) {
  std::string text;
  for (const auto& d : differences) {
    char numbers[96] = "";
    if (!d.integral) std::snprintf(numbers, sizeof numbers, " (max abs %.3g, max rel %.3g)", d.max_absolute, d.max_relative);
    text += "  " + d.field + numbers + "\n";
  }
  return text;
}

// The model built as a spec against the one compiled from the text it
// replaced: bit-equal in every size, option and array.
inline void expect_same_model(const mjModel* from_text, const mjModel* from_spec) {
  const auto differences = model_differences(from_text, from_spec);
  EXPECT_TRUE(differences.empty()) << "the models differ in:\n" << describe(differences);
}

}  // namespace oac::test
