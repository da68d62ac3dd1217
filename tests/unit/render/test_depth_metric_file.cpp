// The metric depth file of `render --depth` (DIR/..._depth.yml.gz): every
// float comes back as written, and a file that cannot be read is named in the
// error (the render command itself: tests/e2e/test_render_cli.cpp).
#include <gtest/gtest.h>

#include <cstring>
#include <filesystem>
#include <fstream>
#include <stdexcept>
#include <string>

#include <opencv2/core.hpp>

#include "cli_run.hpp"
#include "render/image_io.hpp"

namespace fs = std::filesystem;

TEST(DepthMetricFile, KeepsEveryFloatAndNamesTheFileWhenItCannotBeRead) {
  const fs::path dir = oac::test::fresh_dir("render_cli", "metric_file");
  fs::create_directories(dir);
  cv::Mat depth(4, 5, CV_32FC1);
  for (int i = 0; i < 20; ++i) depth.at<float>(i / 5, i % 5) = i == 7 ? 0.0f : 0.9f + 0.0123457f * static_cast<float>(i);
  oac::render::save_depth_metric(depth, dir / "d.yml.gz");
  const cv::Mat back = oac::render::load_depth_metric(dir / "d.yml.gz");
  ASSERT_EQ(back.type(), CV_32FC1);
  ASSERT_EQ(back.size(), depth.size());
  EXPECT_EQ(std::memcmp(back.data, depth.data, depth.total() * sizeof(float)), 0);
  const auto message_of = [](const fs::path& file) {
    try {
      oac::render::load_depth_metric(file);
    } catch (const std::runtime_error& e) {
      return std::string(e.what());
    }
    return std::string("no error");
  };
  EXPECT_NE(message_of(dir / "missing.yml.gz").find("missing.yml.gz"), std::string::npos);
  std::ofstream(dir / "other.yml") << "%YAML:1.0\n---\nsomething: 1\n";
  const std::string no_key = message_of(dir / "other.yml");
  EXPECT_NE(no_key.find("other.yml"), std::string::npos) << no_key;
  EXPECT_NE(no_key.find("depth"), std::string::npos) << no_key;
  EXPECT_THROW(oac::render::save_depth_metric(cv::Mat(2, 2, CV_16UC1), dir / "x.yml.gz"), std::invalid_argument);
  fs::remove_all(dir);
}
