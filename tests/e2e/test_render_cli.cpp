// `oacbench render` as docs/rendering.md describes it: the defaults in
// --help, --depth's files (the 16-bit PNG is the metric depth in mm, and both
// put the floor where the calibration says it is), the time of each frame,
// the rendered trial being trial 0 of `run`, and the Python block of the docs
// run as written.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <regex>
#include <sstream>
#include <string>
#include <vector>

#include <opencv2/imgcodecs.hpp>

#include "cli_run.hpp"
#include "core/paths.hpp"
#include "render/calibration.hpp"
#include "render/image_io.hpp"
#include "sim/workcell.hpp"

namespace fs = std::filesystem;

namespace {

const fs::path kScenario = fs::path(OACBENCH_TEST_DATA) / "harness" / "settle_small.yaml";
const fs::path kRenderingDoc = fs::path(OACBENCH_SOURCE_DIR) / "docs" / "rendering.md";

// The fenced block of `language` that follows the first line containing `after` in `text`.
std::string fenced_block(const std::string& text, const std::string& after, const std::string& language) {
  const auto start = text.find(after);
  if (start == std::string::npos) return "";
  const std::string fence = "```" + language + "\n";
  const auto open = text.find(fence, start);
  if (open == std::string::npos) return "";
  const auto body = open + fence.size();
  const auto close = text.find("```", body);
  return close == std::string::npos ? "" : text.substr(body, close - body);
}

// One render with --depth of a small settle scene, shared by the tests.
class RenderCli : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    out_ = new fs::path(oac::test::fresh_dir("render_cli", "depth"));
    render_ = new oac::test::CliResult(oac::test::run_cli_captured(
        {"render", kScenario.string(), "--out", out_->string(), "--frames", "3", "--every", "0.05", "--depth"}));
  }
  static void TearDownTestSuite() {
    fs::remove_all(*out_);
    delete out_;
    delete render_;
  }
  static fs::path frames() { return *out_ / "trial0000"; }
  static fs::path* out_;
  static oac::test::CliResult* render_;
};
fs::path* RenderCli::out_ = nullptr;
oac::test::CliResult* RenderCli::render_ = nullptr;

std::string frame_file(int k, const std::string& suffix) {
  char name[64];
  std::snprintf(name, sizeof name, "frame%05d_%s", k, suffix.c_str());
  return name;
}

// Depth along the optical axis of the floor plane seen through pixel (u, v), 0 when the ray misses it.
double floor_depth(const oac::render::CameraModel& cam, int u, int v) {
  const cv::Vec3d ray_cam((u - cam.K(0, 2)) / cam.K(0, 0), (v - cam.K(1, 2)) / cam.K(1, 1), 1.0);
  const cv::Vec3d ray_base = cam.R_base_cam * ray_cam;
  if (ray_base[2] >= 0) return 0;
  return (oac::sim::CellLayout::floor_z - cam.t_base_cam[2]) / ray_base[2];
}

}  // namespace

TEST(RenderCliHelp, ShowsTheDefaultsAndDepth) {
  const auto help = oac::test::run_cli_captured({"render", "--help"});
  ASSERT_EQ(help.exit_code, 0) << help.output;
  EXPECT_TRUE(std::regex_search(help.output, std::regex(R"(--frames[^\n]*=50\b)"))) << help.output;
  EXPECT_TRUE(std::regex_search(help.output, std::regex(R"(--every[^\n]*=0\.1\b)"))) << help.output;
  EXPECT_NE(help.output.find("--depth"), std::string::npos) << help.output;
}

TEST_F(RenderCli, DepthFilesMatchTheMetricDepthAndTheFloor) {
  ASSERT_EQ(render_->exit_code, 0) << render_->output;
  const oac::render::StereoCalibration calib = oac::render::load_calibration(frames() / "calibration.yaml");
  for (int k = 0; k < 3; ++k) {
    for (const std::string side : {"left", "right"}) {
      SCOPED_TRACE(frame_file(k, side));
      ASSERT_TRUE(fs::exists(frames() / frame_file(k, side + ".png")));
      const cv::Mat png = cv::imread((frames() / frame_file(k, side + "_depth.png")).string(), cv::IMREAD_ANYDEPTH);
      ASSERT_FALSE(png.empty());
      ASSERT_EQ(png.type(), CV_16UC1);
      const cv::Mat metric = oac::render::load_depth_metric(frames() / frame_file(k, side + "_depth.yml.gz"));
      ASSERT_EQ(metric.size(), calib.image_size);
      ASSERT_EQ(png.size(), metric.size());
      // The PNG is the metric depth rounded to millimetres, pixel for pixel.
      cv::Mat differs;
      cv::compare(png, oac::render::depth_to_millimetres(metric), differs, cv::CMP_NE);
      EXPECT_EQ(cv::countNonZero(differs), 0);
      // Where the floor is in view, both give its distance along the optical
      // axis from the calibration (measured within 3 um: docs/rendering.md).
      const auto& cam = side == "left" ? calib.left : calib.right;
      int floor_pixels = 0, png_off = 0;
      for (int v = 0; v < metric.rows; ++v)
        for (int u = 0; u < metric.cols; ++u) {
          const double expected = floor_depth(cam, u, v);
          if (expected <= 0 || std::abs(metric.at<float>(v, u) - expected) > 1e-4) continue;
          ++floor_pixels;
          png_off += std::abs(png.at<std::uint16_t>(v, u) - expected * 1000.0) > 0.6;  // rounding + 0.1 mm
        }
      EXPECT_GT(floor_pixels, metric.total() / 5) << "of " << metric.total();
      EXPECT_EQ(png_off, 0);
    }
  }
  EXPECT_FALSE(fs::exists(frames() / frame_file(3, "left_depth.png")));
}

TEST_F(RenderCli, FirstFrameIsOneTimestepInAndTheTrialIsRunsTrialZero) {
  ASSERT_EQ(render_->exit_code, 0) << render_->output;
  // frames.csv: frame 0 after the first physics step, then every 0.05 s.
  std::smatch timestep;
  const std::string model = oac::read_text_file(*out_ / "run" / "workcell.xml");
  ASSERT_TRUE(std::regex_search(model, timestep, std::regex(R"re(<option timestep="([0-9.e-]+)")re")));
  const double dt = std::stod(timestep[1]);
  EXPECT_EQ(dt, 0.001);
  std::istringstream csv(oac::read_text_file(frames() / "frames.csv"));
  std::string line;
  std::getline(csv, line);
  EXPECT_EQ(line, "frame,time_s");
  const std::vector<double> expected = {dt, 0.05, 0.1};
  for (int k = 0; k < 3; ++k) {
    ASSERT_TRUE(std::getline(csv, line));
    int frame = -1;
    double time = -1;
    ASSERT_EQ(std::sscanf(line.c_str(), "%d,%lf", &frame, &time), 2) << line;
    EXPECT_EQ(frame, k);
    EXPECT_NEAR(time, expected[k], 1e-9) << line;
  }
  EXPECT_FALSE(std::getline(csv, line));
  // The rendered trial is trial 0 of `run` with the scenario's seed: the same record.
  const fs::path run = oac::test::fresh_dir("render_cli", "run");
  ASSERT_EQ(oac::test::run_cli({"run", kScenario.string(), "--out", run.string(), "--trials", "1", "--jobs", "1"}), 0);
  const auto rendered = oac::test::records(*out_ / "run" / "trials.jsonl", true);
  ASSERT_EQ(rendered.size(), 1u);
  EXPECT_EQ(rendered, oac::test::records(run / "trials.jsonl", true));
  fs::remove_all(run);
}

TEST_F(RenderCli, PythonBlockOfTheDocsRunsAndPrintsWhatTheDocsSay) {
  ASSERT_EQ(render_->exit_code, 0) << render_->output;
  // Debian's interpreter, where python3-opencv installs cv2 (tools/setup.sh).
  if (oac::test::run_shell_captured("/usr/bin/python3 -c 'import cv2, numpy'").exit_code != 0)
    GTEST_SKIP() << "/usr/bin/python3 has no cv2 (Debian's python3-opencv)";
  const std::string doc = oac::read_text_file(kRenderingDoc);
  const std::string code = fenced_block(doc, "### Reading the files in Python", "python");
  ASSERT_FALSE(code.empty()) << "no python block under 'Reading the files in Python' in " << kRenderingDoc;
  const std::string printed = fenced_block(doc, "It prints, for `tests/data/harness/settle_small.yaml`", "");
  ASSERT_FALSE(printed.empty());
  const fs::path script = *out_ / "read_frames.py";
  std::ofstream(script) << code;
  const auto run = oac::test::run_shell_captured("/usr/bin/python3 '" + script.string() + "'", frames());
  ASSERT_EQ(run.exit_code, 0) << run.output;
  EXPECT_EQ(run.output, printed);
}

// A second, shorter render into the same folder leaves only its own frames.
TEST(RenderCliAgain, ReplacesTheEarlierSequence) {
  const fs::path out = oac::test::fresh_dir("render_cli", "again");
  const auto first = oac::test::run_cli_captured(
      {"render", kScenario.string(), "--out", out.string(), "--frames", "3", "--every", "0.05", "--depth"});
  ASSERT_EQ(first.exit_code, 0) << first.output;
  ASSERT_TRUE(fs::exists(out / "trial0000" / frame_file(2, "left.png")));
  fs::create_directories(out / "mine");  // the user's own files in OUT stay
  const auto second = oac::test::run_cli_captured(
      {"render", kScenario.string(), "--out", out.string(), "--frames", "1", "--every", "0.05"});
  ASSERT_EQ(second.exit_code, 0) << second.output;
  EXPECT_TRUE(fs::exists(out / "trial0000" / frame_file(0, "left.png")));
  EXPECT_FALSE(fs::exists(out / "trial0000" / frame_file(1, "left.png")));
  EXPECT_FALSE(fs::exists(out / "trial0000" / frame_file(0, "left_depth.png")));
  EXPECT_TRUE(fs::exists(out / "mine"));
  fs::remove_all(out);
}
