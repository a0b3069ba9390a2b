// `rstation render` and `rstation plot` as the command line runs them (options in, exit
// status and messages out): files written at the asked size, numbered sequences, errors as
// "rstation: error: FILE:LINE:COL: ..." with exit 2, a stand-in on request, exit 1 only when
// rendering itself fails.
#include "app/render_commands.hpp"
#include "render/image.hpp"
#include "render_test_util.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <functional>
#include <fstream>
#include <regex>
#include <sstream>

namespace {

using namespace rs::app;

std::string src(const std::string& rel) { return std::string(RSTATION_SOURCE_DIR) + "/" + rel; }

std::string outDir() {
  const std::string d = std::string(RSTATION_BINARY_DIR) + "/render_commands_test";
  std::filesystem::create_directories(d);
  return d;
}

RenderCommandOptions renderOptions(const std::string& scene, const std::string& out) {
  RenderCommandOptions o;
  o.scene = src(scene);
  o.size = "160x120";
  o.output = outDir() + "/" + out;
  return o;
}

TEST(RenderCommand, WritesAPngOfTheAskedSize) {
  RSTATION_REQUIRE_GL();
  RenderCommandOptions o = renderOptions("scenes/puma560.yaml", "puma.png");
  o.q = "10 -20 30 0 40 0";
  o.deg = true;
  o.show = {"frames,ports"};
  o.camera = "2 -2 1.5 0 0 0.6";
  std::ostringstream out, err;
  ASSERT_EQ(runRender(o, out, err), kDone) << err.str();
  const rs::render::Image img = rs::render::readPng(o.output);
  EXPECT_EQ(img.width, 160);
  EXPECT_EQ(img.height, 120);
  EXPECT_NE(out.str().find("wrote"), std::string::npos);
}

TEST(RenderCommand, SeveralPosesMakeANumberedSequence) {
  RSTATION_REQUIRE_GL();
  RenderCommandOptions o = renderOptions("scenes/fourbar.yaml", "fourbar.png");
  o.q = "0; 1.0; 2.0";  // the crank, the independent coordinate; loops closed per frame
  std::ostringstream out, err;
  ASSERT_EQ(runRender(o, out, err), kDone) << err.str();
  for (int i = 0; i < 3; ++i) EXPECT_TRUE(std::filesystem::exists(rs::render::numberedPath(o.output, i))) << i;
  EXPECT_NE(rs::render::readPng(rs::render::numberedPath(o.output, 0)).rgba,
            rs::render::readPng(rs::render::numberedPath(o.output, 2)).rgba);
}

TEST(RenderCommand, AMotionOfTheSceneMakesANumberedSequenceOfMovingFrames) {
  RSTATION_REQUIRE_GL();
  RenderCommandOptions o = renderOptions("scenes/parallelogram_arm.yaml", "lift.png");
  o.motion = "lift";
  o.frames = 4;
  o.level = "low";  // the crank and rod drawn, the loop closed at every frame
  std::ostringstream out, err;
  ASSERT_EQ(runRender(o, out, err), kDone) << err.str();
  for (int i = 0; i < 4; ++i) EXPECT_TRUE(std::filesystem::exists(rs::render::numberedPath(o.output, i))) << i;
  EXPECT_NE(rs::render::readPng(rs::render::numberedPath(o.output, 0)).rgba,
            rs::render::readPng(rs::render::numberedPath(o.output, 2)).rgba);
}

TEST(RenderCommand, BadOptionsExitTwoWithAMessage) {
  struct Bad {
    const char* what;
    std::function<void(RenderCommandOptions&)> change;
    const char* message;
  };
  const Bad cases[] = {
      {"camera", [](RenderCommandOptions& o) { o.camera = "diagonal"; }, "--camera expects"},
      {"camera numbers", [](RenderCommandOptions& o) { o.camera = "1 2 3"; }, "6 numbers"},
      {"size", [](RenderCommandOptions& o) { o.size = "640by480"; }, "--size expects WIDTHxHEIGHT"},
      {"show", [](RenderCommandOptions& o) { o.show = {"axes"}; }, "unknown item 'axes'"},
      {"colour", [](RenderCommandOptions& o) { o.color_by = "mass"; }, "--color-by"},
      {"q count", [](RenderCommandOptions& o) { o.q = "1 2"; }, "--q has 2 values"},
      {"highlight", [](RenderCommandOptions& o) { o.highlight = {"L7"}; }, "no link 'L7'"},
  };
  for (const Bad& b : cases) {
    RenderCommandOptions o = renderOptions("scenes/puma560.yaml", "bad.png");
    b.change(o);
    std::ostringstream out, err;
    EXPECT_EQ(runRender(o, out, err), kBadInput) << b.what;
    EXPECT_NE(err.str().find("rstation: error: "), std::string::npos) << b.what;
    EXPECT_NE(err.str().find(b.message), std::string::npos) << b.what << ": " << err.str();
  }
}

TEST(RenderCommand, AMissingMeshNamesTheFileTheLinkAndWhere) {
  RenderCommandOptions o = renderOptions("tests/render/data/missing_mesh.yaml", "missing.png");
  std::ostringstream out, err;
  EXPECT_EQ(runRender(o, out, err), kBadInput);
  EXPECT_TRUE(std::regex_search(err.str(), std::regex("rstation: error: .*missing_mesh\\.yaml:[0-9]+:[0-9]+: ")))
      << err.str();
  EXPECT_NE(err.str().find("no_such_hand.stl"), std::string::npos) << err.str();
  EXPECT_NE(err.str().find("hand"), std::string::npos) << err.str();
}

TEST(RenderCommand, AMissingMeshRendersTheRestWithAStandInOnlyWhenAsked) {
  RSTATION_REQUIRE_GL();
  RenderCommandOptions o = renderOptions("tests/render/data/missing_mesh.yaml", "missing_standin.png");
  o.stand_in = true;
  std::ostringstream out, err;
  ASSERT_EQ(runRender(o, out, err), kDone) << err.str();
  EXPECT_NE(err.str().find("rstation: warning: "), std::string::npos) << err.str();
  EXPECT_NE(err.str().find("no_such_hand.stl"), std::string::npos) << err.str();
  EXPECT_TRUE(std::filesystem::exists(o.output));
}

TEST(RenderCommand, ABrokenMeshFailsUnlessStandInIsAsked) {
  RSTATION_REQUIRE_GL();
  RenderCommandOptions o = renderOptions("tests/render/data/broken_mesh.yaml", "broken.png");
  std::filesystem::remove(o.output);
  std::ostringstream out, err;
  EXPECT_EQ(runRender(o, out, err), kBadInput);
  EXPECT_TRUE(std::regex_search(err.str(), std::regex("rstation: error: .*broken_mesh\\.yaml:[0-9]+:[0-9]+: hand: ")))
      << err.str();
  EXPECT_NE(err.str().find("broken.stl"), std::string::npos) << err.str();
  EXPECT_FALSE(std::filesystem::exists(o.output));
  o.stand_in = true;
  std::ostringstream out2, err2;
  EXPECT_EQ(runRender(o, out2, err2), kDone) << err2.str();
  EXPECT_NE(err2.str().find("rstation: warning: "), std::string::npos);
  EXPECT_TRUE(std::filesystem::exists(o.output));
}

TEST(RenderCommand, AnUnwritableOutputExitsOne) {
  RSTATION_REQUIRE_GL();
  RenderCommandOptions o = renderOptions("scenes/fourbar.yaml", "x.png");
  o.output = "/nonexistent/dir/out.png";
  std::ostringstream out, err;
  EXPECT_EQ(runRender(o, out, err), kAnalysisFailed);
  EXPECT_NE(err.str().find("/nonexistent/dir/out.png"), std::string::npos) << err.str();
}

std::string writeCsv(const std::string& name, const std::string& text) {
  const std::string p = outDir() + "/" + name;
  std::ofstream(p) << text;
  return p;
}

TEST(PlotCommand, PlotsColumnsWithUnits) {
  RSTATION_REQUIRE_GL();
  std::string csv = "# a comment line\nt [s],q1 [rad],q2 [rad],tau1 [N·m]\n";
  for (int i = 0; i <= 50; ++i) {
    const double t = i * 0.02;
    csv += std::to_string(t) + "," + std::to_string(std::sin(t)) + "," + std::to_string(std::cos(t)) + "," +
           std::to_string(10 * t) + "\n";
  }
  PlotCommandOptions o;
  o.csv = writeCsv("joints.csv", csv);
  o.y = "q1,q2 [rad]";
  o.y2 = "tau1";
  o.title = "test";
  o.size = "400x300";
  o.output = outDir() + "/joints.png";
  std::ostringstream out, err;
  ASSERT_EQ(runPlot(o, out, err), kDone) << err.str();
  const rs::render::Image img = rs::render::readPng(o.output);
  EXPECT_EQ(img.width, 400);
  EXPECT_EQ(img.height, 300);
}

TEST(PlotCommand, CsvErrorsNameFileLineAndColumn) {
  const std::string path = writeCsv("bad.csv", "t,q1\n0,1\n0.1,abc\n");
  try {
    readCsv(path);
    FAIL();
  } catch (const rs::SceneError& e) {
    EXPECT_EQ(e.diagnostics()[0].str(), path + ":3:5: 'abc' in column 'q1' is not a number");
  }
  PlotCommandOptions o;
  o.csv = path;
  o.y = "q1";
  o.output = outDir() + "/bad.png";
  std::ostringstream out, err;
  EXPECT_EQ(runPlot(o, out, err), kBadInput);
  EXPECT_NE(err.str().find("rstation: error: " + path + ":3:5: "), std::string::npos) << err.str();

  const std::string ragged = writeCsv("ragged.csv", "t,q1\n0,1,2\n");
  EXPECT_THROW(readCsv(ragged), rs::SceneError);
  o.csv = writeCsv("good.csv", "t,q1\n0,1\n1,2\n");
  o.y = "q2";
  std::ostringstream out2, err2;
  EXPECT_EQ(runPlot(o, out2, err2), kBadInput);
  EXPECT_NE(err2.str().find("no column 'q2'"), std::string::npos) << err2.str();
  EXPECT_NE(err2.str().find("did you mean 'q1'"), std::string::npos) << err2.str();
}

TEST(PlotCommand, CsvCellsAndUnits) {
  const CsvTable t = readCsv(writeCsv("units.csv", "t [s], \"x [m]\" ,flag\n0, 1.5,\n1,nan,3\n"));
  ASSERT_EQ(t.names.size(), 3u);
  EXPECT_EQ(t.names[1], "x");
  EXPECT_EQ(t.units[1], "m");
  EXPECT_EQ(t.units[2], "");
  EXPECT_EQ(t.find("x [m]"), 1);
  EXPECT_EQ(t.find("x"), 1);
  EXPECT_TRUE(std::isnan(t.columns[2][0]));
  EXPECT_TRUE(std::isnan(t.columns[1][1]));
  EXPECT_DOUBLE_EQ(t.columns[2][1], 3);
}

}  // namespace
