// The editor's Analyse and Export actions as a designer uses them, headless and scripted: the IK
// target dragged in the viewport (the tool frame follows: FK of the final pose equals the
// target), a motion played and scrubbed (the pose equals the motion's q(t)), interference at a
// folded pose (the pair listed and drawn red) and along a motion, the workspace picture, the
// CSV and plot exports, framing the selection, an unreachable IK target solved once (not every
// frame) and leaving playback and sliders alone, and a soak run of a fixed number of mixed
// actions in which no edit is lost. No verdict depends on the machine's speed: loops are bound
// by counts, times are only printed. Skipped without an OSMesa context.
#include "editor_test_util.hpp"

#include "app/editor/analysis_panel.hpp"
#include "app/editor/document.hpp"
#include "app/editor/editor.hpp"
#include "app/editor/ik_drag.hpp"
#include "app/editor/script.hpp"
#include "engine/model/motion_io.hpp"
#include "engine/solve/kinematics.hpp"

#include <gtest/gtest.h>

#include <unistd.h>

#include <chrono>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>

namespace {

namespace fs = std::filesystem;
using rs::test::scenePath;
using rs::test::Session;

/// Where the tests leave their files (looked at by a person, not compared).
std::string outDir() { return rs::test::outputDir("editor_analysis_test"); }

/// A planar arm of three 1 m bars about z (capsules of radius 5 cm), limits ±175°, with a
/// motion that folds it to 170°/170°, where L3 crosses L1.
std::string threeBarScene() {
  // A folder of this process's own: CTest runs this file's tests as parallel processes, and one
  // rewriting fold.yaml while another's Play reads it failed the soak test once.
  const fs::path dir = fs::path(outDir()) / ("arm3_" + std::to_string(::getpid()));
  fs::create_directories(dir);
  std::ofstream(dir / "fold.yaml") << "joints: [j1, j2, j3]\nstart_deg: [0, 0, 0]\n"
                                      "segments:\n  - {to_deg: [20, 170, 170], duration: 2.0}\n";
  std::ostringstream s;
  s << "module: arm3\nground: ground\nlevel: high\nlinks:\n"
       "  - name: ground\n    ports:\n      - {name: A, xyz: [0, 0, 0], rpy: [0, 0, 0]}\n"
       "      - {name: stand, xyz: [0, 0, -0.4], rpy: [0, 0, 0]}\n";  // a post under the arm, no base plate
  for (int k = 1; k <= 3; ++k)
    s << "  - name: L" << k << "\n    mass: 1.0\n    com: [0.5, 0, 0]\n    inertia: [0.001, 0.08, 0.08, 0, 0, 0]\n"
      << "    ports:\n      - {name: " << (k == 3 ? "tip" : "end") << ", xyz: [1, 0, 0], rpy: [0, 0, 0]}\n";
  s << "joints:\n";
  const char* parents[] = {"ground.A", "L1.end", "L2.end"};
  for (int k = 1; k <= 3; ++k)
    s << "  - {name: j" << k << ", type: revolute, parent: " << parents[k - 1] << ", child: L" << k
      << ", axis: [0, 0, 1], actuation: direct, limits: {lower_deg: -175, upper_deg: 175}}\n";
  s << "motions:\n  - {name: fold, file: fold.yaml}\n";
  std::ofstream(dir / "arm3.yaml") << s.str();
  return (dir / "arm3.yaml").string();
}

/// The scene is expected to open in every test here.
constexpr rs::test::SessionOptions kLoads{.expect_loads = true};

/// Pixels close to the highlight red inside the viewport (red text elsewhere not counted).
int redPixels(Session& s) {
  const rs::render::Image img = s.target.read();
  const rs::app::editor::WidgetInfo* v = s.editor->widget("Viewport");
  if (!v) return 0;
  int n = 0;
  for (int y = std::max(0, int(v->y0)); y < std::min(img.height, int(v->y1)); ++y)
    for (int x = std::max(0, int(v->x0)); x < std::min(img.width, int(v->x1)); ++x) {
      const std::uint8_t* p = &img.rgba[(std::size_t(y) * std::size_t(img.width) + std::size_t(x)) * 4];
      if (p[0] > 150 && p[1] < 90 && p[2] < 90 && p[0] > 2 * p[1]) ++n;
    }
  return n;
}

TEST(EditorAnalysis, DraggingTheIkTargetMovesTheToolFrameOntoIt) {
  RSTATION_REQUIRE_GL();
  Session s(scenePath("puma560.yaml"), kLoads);
  ASSERT_EQ(s.run("menu \"Analyse/IK target\"\nexpect \"Status\" contains \"IK target on\"\n"), "");
  const rs::app::editor::IkDrag& ik = s.editor->ikTarget();
  ASSERT_TRUE(ik.active());
  const rs::Vec3 before = ik.target().p;
  ASSERT_EQ(s.run("drag \"Viewport\" 50 -30 shift\nframes 5\nexpect \"Status\" contains \"IK converged\"\n"), "");
  const rs::Vec3 moved = ik.target().p;
  EXPECT_GT((moved - before).norm(), 0.01) << "the target follows the pointer in the camera's plane";
  rs::Data data(s.model());
  rs::forwardKinematics(s.model(), data, s.editor->pose());
  const rs::SE3 T = rs::framePose(s.model(), data, ik.frame());
  EXPECT_LT((T.p - moved).norm(), 1e-6) << "FK of the final pose is on the target";
  EXPECT_LT((T.R.transpose() * ik.target().R - rs::Mat3::Identity()).norm(), 1e-6) << "orientation held";
  EXPECT_FALSE(s.doc.canUndo()) << "a pose is view state, not an edit";
  EXPECT_FALSE(s.doc.dirty());
  std::printf("IK drag (PUMA 560, 6 joints, full pose): %d solves, mean %.3f ms, worst %.3f ms per frame\n", ik.solves(),
              1e3 * ik.totalSeconds() / std::max(1, ik.solves()), 1e3 * ik.worstSeconds());
  EXPECT_LE(ik.last().iterations, 40) << "a frame's solve stays within its iteration bound";
  rs::render::writePng(s.target.read(), outDir() + "/ik_drag.png");
}

TEST(EditorAnalysis, IkOnAPlanarArmFollowsThePositionOnly) {
  RSTATION_REQUIRE_GL();
  Session s(threeBarScene(), kLoads);
  ASSERT_EQ(s.run("slide \"Pose/j2\" 40\nslide \"Pose/j3\" 40\nmenu \"Analyse/IK target\"\nmenu \"View/Top\"\nframes 2\n"
                  "drag \"Viewport\" -40 -25 shift\nframes 5\n"), "");
  const rs::app::editor::IkDrag& ik = s.editor->ikTarget();
  ASSERT_TRUE(ik.active());
  EXPECT_TRUE(ik.last().position_only);
  rs::Data data(s.model());
  rs::forwardKinematics(s.model(), data, s.editor->pose());
  EXPECT_LT((rs::framePose(s.model(), data, ik.frame()).p - ik.target().p).norm(), 1e-6);
  EXPECT_EQ(s.model().frame_name[std::size_t(ik.frame())], "L3.tip") << "the default tool frame";
  std::printf("IK drag (3-bar planar arm, position only): %d solves, mean %.3f ms, worst %.3f ms per frame\n",
              ik.solves(), 1e3 * ik.totalSeconds() / std::max(1, ik.solves()), 1e3 * ik.worstSeconds());
}

/// The distance of the tip's target from the 3-bar arm's base [m] (its reach is 3 m).
double targetDistance(const rs::app::editor::IkDrag& ik) { return ik.target().p.head<2>().norm(); }

TEST(EditorAnalysis, AnUnreachableIkTargetIsSolvedOnceAndLeavesPlaybackAndSlidersAlone) {
  RSTATION_REQUIRE_GL();
  Session s(threeBarScene(), kLoads);
  ASSERT_EQ(s.run("slide \"Pose/j2\" 40\nslide \"Pose/j3\" 40\nmenu \"Analyse/IK target\"\nmenu \"View/Top\"\nframes 2\n"), "");
  const rs::app::editor::IkDrag& ik = s.editor->ikTarget();
  ASSERT_TRUE(ik.active());
  // Drag the target well beyond the arm's 3 m reach.
  for (int k = 0; k < 8 && targetDistance(ik) < 4.0; ++k) ASSERT_EQ(s.run("drag \"Viewport\" 150 0 shift\n"), "");
  ASSERT_GT(targetDistance(ik), 3.5) << "the target is out of reach";
  const int solves_after_drag = ik.solves();
  constexpr int kFrames = 20;  // a solve repeated every frame would be 20, not ≤ 3
  ASSERT_EQ(s.run("frames " + std::to_string(kFrames) + "\n"
                  "expect \"Status\" contains \"IK: target out of reach, closest\"\n"
                  "expect \"Viewport/IK\" contains \"target out of reach\"\n"), "");
  const int solves = ik.solves() - solves_after_drag;
  std::printf("unreachable IK target (%.3f m from the base, reach 3 m): %d solves in the %d frames after the drag\n",
              targetDistance(ik), solves, kFrames);
  EXPECT_LE(solves, 3) << "a stalled solve is not repeated every frame";
  EXPECT_TRUE(ik.stalled());
  // The pose is the closest reached: the arm stretched towards the target, |target| − 3 m short.
  rs::Data data(s.model());
  rs::forwardKinematics(s.model(), data, s.editor->pose());
  const double gap = (rs::framePose(s.model(), data, ik.frame()).p - ik.target().p).norm();
  EXPECT_NEAR(gap, ik.last().error_position, 1e-9) << "the residual said is the pose's";
  EXPECT_NEAR(gap, targetDistance(ik) - 3.0, 0.01) << "stretched out towards the target";
  char said[64];
  std::snprintf(said, sizeof said, "closest %.1f mm", 1e3 * gap);
  ASSERT_EQ(s.run(std::string("expect \"Status\" contains \"") + said + "\"\n"), "");

  // Playback afterwards: the pose stays where playback leaves it, the status bar its own.
  ASSERT_EQ(s.run("menu \"Analyse/Play\"\nwait\nclick \"Play/Play\"\nframes 10\nclick \"Play/Play\"\nframes 1\n"), "");
  ASSERT_FALSE(s.editor->analysis().playing());
  const rs::VecX paused = s.editor->pose();
  const std::string status = s.editor->status();
  const int solves_before_playback = ik.solves();
  ASSERT_EQ(s.run("frames " + std::to_string(kFrames) + "\n"), "");
  EXPECT_EQ(s.editor->pose(), paused) << "the IK target does not pull the pose back";
  EXPECT_EQ(s.editor->status(), status) << "nor does it overwrite the status bar";
  EXPECT_EQ(ik.solves(), solves_before_playback);
  ASSERT_EQ(s.run("expect \"Viewport/IK\" missing\n"), "") << "the closest pose is no longer shown";
  // A slider the same.
  ASSERT_EQ(s.run("slide \"Pose/j1\" 30\nframes " + std::to_string(kFrames) + "\n"), "");
  const int j1 = s.model().findCoordinate("j1");
  EXPECT_NEAR(s.editor->pose()[j1], 30.0 * M_PI / 180.0, 1e-6);
  EXPECT_EQ(ik.solves(), solves_before_playback);
  // Moving the target back within reach solves again, and converges.
  for (int k = 0; k < 16 && targetDistance(ik) > 2.0; ++k) ASSERT_EQ(s.run("drag \"Viewport\" -150 0 shift\n"), "");
  ASSERT_LT(targetDistance(ik), 2.9);
  ASSERT_EQ(s.run("frames 5\nexpect \"Status\" contains \"IK converged\"\n"), "");
  EXPECT_FALSE(ik.stalled());
  EXPECT_FALSE(s.doc.dirty()) << "poses are view state";
}

TEST(EditorAnalysis, PlayingAMotionToHalfTimeShowsItsPoseThere) {
  RSTATION_REQUIRE_GL();
  Session s(scenePath("puma560.yaml"), kLoads);
  ASSERT_EQ(s.run("menu \"Analyse/Play\"\nwait\nexpect \"Play/time\" exists\n"), "");
  const auto& track = s.editor->analysis().track();
  ASSERT_TRUE(track.has_value());
  ASSERT_TRUE(track->error.empty()) << track->error;
  const double half = track->start + 0.5 * track->duration;
  char value[64];
  std::snprintf(value, sizeof value, "%.17g", half);
  ASSERT_EQ(s.run(std::string("slide \"Play/time\" ") + value + "\n"), "");
  EXPECT_DOUBLE_EQ(s.editor->analysis().playTime(), half);
  const rs::Motion motion = rs::loadSceneMotion(*s.doc.scene(), "");
  Eigen::VectorXd q, qd, qdd;
  motion.sample(half, q, qd, qdd);
  for (std::size_t c = 0; c < motion.joints().size(); ++c) {
    const int i = s.model().findCoordinate(motion.joints()[c]);
    ASSERT_GE(i, 0);
    EXPECT_NEAR(s.editor->pose()[i], q[Eigen::Index(c)], 1e-9) << motion.joints()[c];
  }
  rs::render::writePng(s.target.read(), outDir() + "/play_half.png");
  // Play runs the clock on; the pose moves with it.
  const rs::VecX at_half = s.editor->pose();
  ASSERT_EQ(s.run("click \"Play/Play\"\nframes 20\n"), "");
  EXPECT_TRUE(s.editor->analysis().playing());
  EXPECT_GT(s.editor->analysis().playTime(), half + 0.2);
  EXPECT_GT((s.editor->pose() - at_half).norm(), 1e-3);
  EXPECT_FALSE(s.doc.canUndo()) << "playing is not an edit";
}

TEST(EditorAnalysis, InterferenceAtAFoldedPoseListsThePairAndDrawsItRed) {
  RSTATION_REQUIRE_GL();
  Session s(threeBarScene(), kLoads);
  ASSERT_EQ(s.run("slide \"Pose/j2\" 170\nslide \"Pose/j3\" 170\nmenu \"View/Top\"\nframes 2\n"), "");
  const int red_before = redPixels(s);
  ASSERT_EQ(s.run("menu \"Analyse/Interference\"\nwait\nframes 2\n"
                  "expect \"Interference/0\" contains \"L1 – L3: colliding\"\n"
                  "expect \"Status\" contains \"1 colliding\"\n"
                  "expect \"Interference/margin\" equals \"10\"\n"  // kDefaultDesignMargin, as the CLI's
                  "screenshot " + outDir() + "/interference_folded.png\n"), "");
  const auto& r = s.editor->analysis().interference();
  ASSERT_TRUE(r.has_value());
  ASSERT_EQ(r->pairs.size(), 1u);
  EXPECT_TRUE(r->pairs[0].colliding);
  EXPECT_EQ(r->pairs[0].a + "/" + r->pairs[0].b, "L1/L3");
  const int red_after = redPixels(s);
  EXPECT_GT(red_after, red_before + 2000) << "the colliding links are drawn red";
  // Moving the pose on: the highlight goes (it was for the pose checked).
  ASSERT_EQ(s.run("slide \"Pose/j2\" 90\nframes 2\n"), "");
  EXPECT_LT(redPixels(s), red_before + 200);
}

TEST(EditorAnalysis, InterferenceAlongTheMotionSaysWhichPairsAndWhen) {
  RSTATION_REQUIRE_GL();
  Session s(threeBarScene(), kLoads);
  ASSERT_EQ(s.run("menu \"Analyse/Interference along motion\"\nwait\nframes 1\n"
                  "expect \"Interference/0\" contains \"collides\"\n"), "");
  const auto& r = s.editor->analysis().interference();
  ASSERT_TRUE(r.has_value());
  ASSERT_TRUE(r->along_motion);
  // L3 folds back over the post under the base (ground) and then across L1.
  const auto l1l3 = std::find_if(r->pairs.begin(), r->pairs.end(),
                                 [](const auto& p) { return p.a == "L1" && p.b == "L3"; });
  ASSERT_NE(l1l3, r->pairs.end());
  EXPECT_TRUE(l1l3->colliding);
  EXPECT_GT(l1l3->first_time, 0.5) << "the arm starts straight";
  EXPECT_LE(l1l3->first_time, l1l3->min_time);
  EXPECT_LE(l1l3->min_time, 2.0);
  EXPECT_GT(r->samples, 50);
}

TEST(EditorAnalysis, WorkspaceIsDrawnInThePanel) {
  RSTATION_REQUIRE_GL();
  Session s(threeBarScene(), kLoads);
  ASSERT_EQ(s.run("menu \"Analyse/Workspace\"\nwait\nframes 2\nexpect \"Workspace/image\" exists\n"
                  "expect \"Status\" contains \"area\"\nscreenshot " + outDir() + "/workspace.png\n"), "");
  EXPECT_GT(s.editor->analysis().workspaceVoxels(), 100);
  EXPECT_EQ(s.editor->analysis().workspaceImageWidth(), 1200);
}

TEST(EditorAnalysis, ExportWritesTheDynamicsCsvsAndThePlot) {
  RSTATION_REQUIRE_GL();
  Session s(scenePath("puma560.yaml"), kLoads);
  const std::string csv = outDir() + "/puma_dynamics.csv", png = outDir() + "/puma_torques.png";
  fs::remove(csv);
  fs::remove(png);
  ASSERT_EQ(s.run("menu \"Analyse/Dynamics\"\nwait\nframes 1\nmenu \"Export/CSV\"\nset \"Dialog/path\" \"" + csv +
                  "\"\nexpect \"Status\" contains \"exported\"\nmenu \"Export/Plots\"\nset \"Dialog/path\" \"" + png +
                  "\"\nexpect \"Status\" contains \"torque plot\"\n"), "");
  std::ifstream in(csv);
  ASSERT_TRUE(in) << csv;
  std::string header;
  std::getline(in, header);
  // The columns of `rstation dynamics --csv`, each with its unit.
  EXPECT_EQ(header.rfind("t [s],q_j1 [rad],qd_j1 [rad/s],qdd_j1 [rad/s²],tau_j1 [N·m],q_j2 [rad],", 0), 0u) << header;
  EXPECT_NE(header.find(",tau_j6 [N·m]"), std::string::npos) << header;
  int rows = 0;
  for (std::string line; std::getline(in, line);) rows += line.empty() ? 0 : 1;
  EXPECT_EQ(rows, 101) << "the samples of the editor's dynamics run";
  EXPECT_TRUE(fs::exists(outDir() + "/puma_dynamics_all_high.csv"));
  EXPECT_TRUE(fs::exists(outDir() + "/puma_dynamics_all_low.csv"));
  const rs::render::Image plot = rs::render::readPng(png);
  EXPECT_EQ(plot.width, 1200);
}

TEST(EditorAnalysis, FrameSelectionFitsTheCameraToTheSelectedLink) {
  RSTATION_REQUIRE_GL();
  // The forearm L3, small in the view of the whole arm (with its mesh, the upper arm L2 already
  // fills about as much of the view as its bounding sphere does framed).
  Session s(scenePath("puma560.yaml"), kLoads);
  ASSERT_EQ(s.run("click \"Tree/puma560/L3\"\nframes 2\n"), "");
  const int red_before = redPixels(s);  // the selected link is drawn red
  ASSERT_GT(red_before, 0);
  ASSERT_EQ(s.run("menu \"View/Frame selection\"\nframes 2\n"
                  "expect \"Status\" contains \"framed L3\"\nscreenshot " + outDir() + "/framed_L3.png\n"), "");
  EXPECT_GT(redPixels(s), 3 * red_before / 2) << "the selected link fills more of the view";
}

/// A soak run: a fixed number of seeded random actions (orbit, select, slide, edit, undo/redo,
/// play, IK drag, zoom), thousands of frames. The document afterwards holds exactly the masses the
/// edits, undos and redos describe. Bound by the count of actions, never by the clock.
TEST(EditorAnalysis, SoakOfMixedInputLosesNoEdit) {
  RSTATION_REQUIRE_GL();
  // 150 steps: every action comes about 15 times (30 for edits). 800×500 is the smallest frame
  // whose layout shows the Play panel's buttons.
  Session s(threeBarScene(), {.width = 800, .height = 500, .expect_loads = true});
  constexpr int kSteps = 150;
  const auto start = std::chrono::steady_clock::now();  // printed only
  using Masses = std::map<std::string, double>;
  std::vector<Masses> history{{{"L1", 1.0}, {"L2", 1.0}, {"L3", 1.0}}};
  std::size_t at = 0;
  std::uint64_t state = 12345;
  auto next = [&state](int n) {
    state = state * 6364136223846793005ull + 1442695040888963407ull;
    return int((state >> 33) % std::uint64_t(n));
  };
  int value = 0, steps = 0;
  int kinds[9] = {};  // how many of each action
  std::string script;
  while (steps < kSteps) {
    std::ostringstream cmd;
    const std::string link = "L" + std::to_string(1 + next(3));
    int pick = next(10);
    if (pick == 9) pick = 3;  // edits twice as often
    ++kinds[pick];
    switch (pick) {
      case 0: cmd << "drag \"Viewport\" " << next(80) - 40 << " " << next(60) - 30 << "\n"; break;
      case 1: cmd << "click \"Tree/arm3/" << link << "\"\n"; break;
      case 2: cmd << "slide \"Pose/j" << 1 + next(3) << "\" " << next(300) - 150 << "\n"; break;
      case 3: {
        const double mass = 2.0 + 0.25 * ++value;
        cmd << "click \"Tree/arm3/" << link << "\"\nset \"Inspector/mass\" " << mass << "\n";
        Masses m = history[at];
        m[link] = mass;
        history.resize(at + 1);
        history.push_back(m);
        ++at;
        break;
      }
      case 4:
        cmd << "key ctrl+z\n";
        if (at > 0) --at;
        break;
      case 5:
        cmd << "key ctrl+y\n";
        if (at + 1 < history.size()) ++at;
        break;
      case 6: cmd << "menu \"Analyse/Play\"\nwait\nclick \"Play/Play\"\nframes " << next(10) << "\n"; break;
      case 7: cmd << "menu \"Analyse/IK target\"\ndrag \"Viewport\" " << next(60) - 30 << " " << next(60) - 30 << " shift\n"; break;
      case 8: cmd << "scroll \"Viewport\" " << (next(2) ? 1 : -1) << "\nframes 1\n"; break;
    }
    script = cmd.str();
    ASSERT_EQ(s.run(script), "") << "step " << steps << ":\n" << script;
    ++steps;
    ASSERT_EQ(s.doc.canUndo(), at > 0) << "step " << steps << ":\n" << script;
  }
  const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  std::printf("soak: %d frames, %d scripted steps, %zu edits in the history, %.1f s (%.1f ms per frame)\n", s.frames,
              steps, history.size() - 1, seconds, 1e3 * seconds / s.frames);
  for (int k = 0; k < 9; ++k) EXPECT_GT(kinds[k], 5) << "action " << k << ": the mix covers every action";
  const rs::Module* top = rs::app::editor::findModule(*s.doc.scene(), "");
  for (const rs::Link& l : top->links)
    if (history[at].count(l.name)) {
      EXPECT_DOUBLE_EQ(l.inertia.mass, history[at].at(l.name)) << l.name;
    }
  EXPECT_EQ(s.doc.dirty(), at > 0 && history[at] != history[0]);
}

}  // namespace
