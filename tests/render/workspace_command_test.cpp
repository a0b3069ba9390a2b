// `rstation workspace` as the command line runs it: JSON numbers of the planar two-link arm's
// annulus, bad input (unknown frame, samples ≤ 0, a revolute joint without limits) with exit
// status 2 or a warning, the traced singular curves, and the four-panel picture with them drawn.
#include "app/workspace_command.hpp"
#include "render/image.hpp"
#include "render_test_util.hpp"

#include <nlohmann/json.hpp>

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>

namespace {

using namespace rs::app;

std::string src(const std::string& rel) { return std::string(RSTATION_SOURCE_DIR) + "/" + rel; }

std::string outDir() {
  const std::string d = std::string(RSTATION_BINARY_DIR) + "/workspace_command_test";
  std::filesystem::create_directories(d);
  return d;
}

WorkspaceCommandOptions twoLink() {
  WorkspaceCommandOptions o;
  o.scene = src("tests/engine/solve/data/two_link_planar.yaml");
  o.samples = 200000;
  o.threads = 2;
  return o;
}

// l1 = 1, l2 = 0.6: area π((l1 + l2)² − (l1 − l2)²), within perimeter × voxel; reach l1 + l2.
TEST(WorkspaceCommand, JsonGivesTheAnnulus) {
  WorkspaceCommandOptions o = twoLink();
  o.json = true;
  std::ostringstream out, err;
  ASSERT_EQ(runWorkspace(o, out, err), kDone) << err.str();
  const auto j = nlohmann::json::parse(out.str());
  const double v = j.at("voxel_size");
  EXPECT_NEAR(j.at("area").get<double>(), 2.4 * M_PI, 2.0 * M_PI * 2.0 * v);
  EXPECT_NEAR(j.at("reach").get<double>(), 1.6, v);
  EXPECT_EQ(j.at("samples").get<long long>(), 200000);
  EXPECT_GT(j.at("samples_per_second").get<double>(), 0.0);
  EXPECT_GT(j.at("singular_points").get<int>(), 0);
  // The singular set traced by continuation: the circle r = l1 + l2 (q2 = 0) and r = l1 − l2
  // (q2 = π and q2 = −π, on the limits).
  EXPECT_GE(j.at("singular_curves").get<int>(), 2);
  EXPECT_GT(j.at("singular_curve_points").get<long long>(), j.at("singular_curves").get<long long>());
  EXPECT_GE(j.at("continuation_steps").get<long long>(), j.at("singular_curve_points").get<long long>() - 2 * j.at("singular_curves").get<long long>());
  EXPECT_GE(j.at("continuation_seconds").get<double>(), 0.0);
  EXPECT_EQ(j.at("frame"), "L2.tool");
}

TEST(WorkspaceCommand, BadInputExitsTwoWithAMessage) {
  struct Bad {
    std::function<void(WorkspaceCommandOptions&)> change;
    std::string says;
  };
  const Bad bad[] = {
      {[](WorkspaceCommandOptions& o) { o.frame = "L2.tol"; }, "no frame 'L2.tol'"},
      {[](WorkspaceCommandOptions& o) { o.samples = 0; }, "--samples must be positive"},
      {[](WorkspaceCommandOptions& o) { o.samples = -3; }, "--samples must be positive"},
      {[](WorkspaceCommandOptions& o) { o.level = "medium"; }, "unknown level 'medium'"},
  };
  for (const Bad& b : bad) {
    WorkspaceCommandOptions o = twoLink();
    b.change(o);
    std::ostringstream out, err;
    EXPECT_EQ(runWorkspace(o, out, err), kBadInput) << b.says;
    EXPECT_NE(err.str().find(b.says), std::string::npos) << err.str();
  }
  WorkspaceCommandOptions o = twoLink();
  o.frame = "L2.tol";
  std::ostringstream out, err;
  runWorkspace(o, out, err);
  EXPECT_NE(err.str().find("did you mean 'L2.tool'"), std::string::npos) << err.str();
}

TEST(WorkspaceCommand, RevoluteWithoutLimitsWarnsOfPlusMinusPi) {
  const std::string path = outDir() + "/no_limits.yaml";
  std::ofstream(path) << R"(module: arm
ground: base
links:
  - name: base
  - name: L1
    ports:
      - {name: tip, xyz: [1.0, 0, 0]}
joints:
  - {name: j1, type: revolute, parent: base, child: L1, axis: [0, 0, 1]}
)";
  WorkspaceCommandOptions o;
  o.scene = path;
  o.samples = 10000;
  o.frame = "L1.tip";
  std::ostringstream out, err;
  ASSERT_EQ(runWorkspace(o, out, err), kDone) << err.str();
  EXPECT_NE(err.str().find("rstation: warning: joint 'j1' has no finite limits: sampled over ±π"), std::string::npos)
      << err.str();
}

// The picture: four panels; the xy section (top right) shows the annulus in the colours of the
// manipulability bins — its centre (the hole) is background, a point at r = 1 m is coloured.
TEST(WorkspaceCommand, PictureHasTheAnnulusInTheXySection) {
  RSTATION_REQUIRE_GL();
  WorkspaceCommandOptions o = twoLink();
  o.size = "800x600";
  o.output = outDir() + "/two_link.png";
  std::ostringstream out, err;
  ASSERT_EQ(runWorkspace(o, out, err), kDone) << err.str();
  const rs::render::Image img = rs::render::readPng(o.output);
  ASSERT_EQ(img.width, 800);
  ASSERT_EQ(img.height, 600);
  EXPECT_NE(out.str().find("wrote"), std::string::npos);
  // Count strongly coloured (saturated) pixels in the top-right panel: the annulus's bins.
  int coloured = 0;
  for (int y = 0; y < 300; ++y)
    for (int x = 400; x < 800; ++x) {
      const auto* p = img.at(x, y);
      const int mx = std::max({p[0], p[1], p[2]}), mn = std::min({p[0], p[1], p[2]});
      coloured += mx - mn > 80 ? 1 : 0;
    }
  EXPECT_GT(coloured, 400 * 300 / 10);
  // The traced singular circles are drawn dark over the annulus: near-black pixels right of the
  // legend (the right quarter of the panel, where only the annulus's right side is).
  int dark = 0;
  for (int y = 0; y < 300; ++y)
    for (int x = 700; x < 800; ++x) {
      const auto* p = img.at(x, y);
      dark += std::max({p[0], p[1], p[2]}) < 50 ? 1 : 0;
    }
  EXPECT_GT(dark, 60) << "dark pixels of the traced singular curves in the xy section";
}

}  // namespace
