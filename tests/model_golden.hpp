#pragma once
// A compiled model's fingerprint kept in a file under tests/data/: every size,
// option, statistic and array of mjModel (mjxmacro.h), each array as its
// length and a 64-bit FNV-1a hash of its bytes. For models whose former MJCF
// text is gone: the golden file was written once from the model that text
// compiled to, and the model built now must match it bit for bit, field by
// field. Writing a golden: run the test with OACBENCH_WRITE_MODEL_GOLDEN=1,
// which writes the file instead of comparing (only for a model changed on
// purpose, and say so in the commit).
#include <mujoco/mjxmacro.h>
#include <mujoco/mujoco.h>

#include <gtest/gtest.h>

#include <cstdint>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <map>
#include <sstream>
#include <string>
#include <utility>
#include <vector>

namespace oac::test {

inline std::uint64_t fnv1a(const void* data, std::size_t bytes) {
  std::uint64_t h = 1469598103934665603ull;
  const auto* p = static_cast<const unsigned char*>(data);
  for (std::size_t i = 0; i < bytes; ++i) h = (h ^ p[i]) * 1099511628211ull;
  return h;
}

// Field name -> "count hash" (sizes: their value).
inline std::vector<std::pair<std::string, std::string>> model_fingerprint(const mjModel* m) {
  std::vector<std::pair<std::string, std::string>> out;
  auto add = [&out](const std::string& name, const void* data, std::size_t count, std::size_t element) {
    std::ostringstream v;
    v << count << " " << std::hex << fnv1a(data, count * element);
    out.emplace_back(name, v.str());
  };
  // Left out: the asset files' paths (mjModel.paths, npaths), which name
  // where the checkout lies, not what the model is.
#define X(name) \
  if (std::strcmp(#name, "npaths") != 0) out.emplace_back("size." #name, std::to_string(m->name));
  MJMODEL_SIZES
#undef X
#define X(type, name, n) add("opt." #name, &m->opt.name, 1, sizeof(type));
#define XVEC(type, name, n) add("opt." #name, m->opt.name, n, sizeof(type));
  MJOPTION_FIELDS
#undef X
#undef XVEC
#define X(name, n) add("stat." #name, &m->stat.name, 1, sizeof(mjtNum));
#define XVEC(name, n) add("stat." #name, m->stat.name, n, sizeof(mjtNum));
  MJSTATISTIC_FIELDS
#undef X
#undef XVEC
#define X(type, name, n) add("vis.global." #name, &m->vis.global.name, 1, sizeof(type));
  MJVISUAL_GLOBAL_FIELDS
#undef X
#define X(type, name, n) add("vis.map." #name, &m->vis.map.name, 1, sizeof(type));
  MJVISUAL_MAP_FIELDS
#undef X
#define X(type, name, n) add("vis.headlight." #name, &m->vis.headlight.name, 1, sizeof(type));
#define XVEC(type, name, n) add("vis.headlight." #name, m->vis.headlight.name, n, sizeof(type));
  MJVISUAL_HEADLIGHT_FIELDS
#undef X
#undef XVEC
  MJMODEL_POINTERS_PREAMBLE(m)
#define X(type, name, nr, nc) \
  if (std::strcmp(#name, "paths") != 0)  \
    add(#name, m->name, static_cast<std::size_t>(m->nr) * static_cast<std::size_t>(nc), sizeof(type));
  MJMODEL_POINTERS
#undef X
  return out;
}

// The model against the golden file `file` (see the top of this header).
inline void expect_model_matches_golden(const mjModel* m, const std::filesystem::path& file) {
  const auto fingerprint = model_fingerprint(m);
  if (const char* write = std::getenv("OACBENCH_WRITE_MODEL_GOLDEN"); write && std::string(write) == "1") {
    std::ofstream out(file);
    out << "# mjModel fingerprint (tests/model_golden.hpp): field, element count and FNV-1a of its bytes\n"
        << "# MuJoCo " << mj_versionString() << "\n";
    for (const auto& [name, value] : fingerprint) out << name << " " << value << "\n";
    ASSERT_TRUE(out.good()) << "could not write " << file;
    std::cout << "wrote " << file << "\n";
    return;
  }
  std::ifstream in(file);
  ASSERT_TRUE(in.good()) << "no golden file " << file;
  std::map<std::string, std::string> golden;
  for (std::string line; std::getline(in, line);) {
    if (line.empty() || line[0] == '#') continue;
    const auto space = line.find(' ');
    golden[line.substr(0, space)] = line.substr(space + 1);
  }
  std::string differences;
  std::size_t matched = 0;
  for (const auto& [name, value] : fingerprint) {
    const auto it = golden.find(name);
    if (it == golden.end()) {
      differences += "  " + name + ": not in the golden file\n";
      continue;
    }
    ++matched;
    if (it->second != value) differences += "  " + name + ": " + value + ", golden " + it->second + "\n";
  }
  if (matched != golden.size()) differences += "  the golden file has fields this MuJoCo's mjModel has not\n";
  EXPECT_TRUE(differences.empty()) << "the model differs from " << file.filename() << " in:\n" << differences;
}

}  // namespace oac::test
