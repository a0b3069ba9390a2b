// `rstation interference` (see interference_command.hpp).
#include "app/interference_command.hpp"

#include "app/collision_shapes.hpp"
#include "app/render_commands.hpp"
#include "app/render_scene.hpp"
#include "app/scene_loading.hpp"
#include "app/text_format.hpp"
#include "engine/collide/interference.hpp"
#include "engine/model/motion_io.hpp"
#include "engine/solve/dynamics.hpp"
#include "engine/solve/kinematics.hpp"
#include "render/camera.hpp"
#include "render/context.hpp"
#include "render/image.hpp"
#include "render/renderer.hpp"

#include <nlohmann/json.hpp>

#include <algorithm>
#include <ostream>
#include <limits>
#include <set>
#include <sstream>

namespace rs::app {

namespace {

using json = nlohmann::json;

/// Compiled link index by full name, or UsageError naming it.
int linkIndex(const Model& m, const std::string& name, const std::string& option) {
  for (int k = 0; k < m.nlinks; ++k)
    if (m.link_name[k] == name) return k;
  throw UsageError(option + ": no link '" + name + "' at the levels in force");
}

std::string mm(double metres) { return number(1000.0 * metres, 4) + " mm"; }

/// `text` padded with spaces to `width` characters (at least one space after it).
std::string pad(const std::string& text, size_t width) {
  return text + std::string(text.size() < width ? width - text.size() : 1, ' ');
}

}  // namespace

int runInterference(const InterferenceOptions& o, std::ostream& out, std::ostream& err) {
  return runReportingErrors(err, [&] {
    if (o.margin < 0) throw UsageError("--margin must not be negative, got " + number(o.margin));
    if (!o.motion.empty() && !o.q.empty()) throw UsageError("give --q or --motion, not both");
    const LoadedScene s = loadCompiled(o.scene, parseLevelSets(o.sets));
    const Model& m = s.model;
    Data data(m);

    std::vector<ExcludedPair> allowed;
    for (const std::string& pair : o.allow) {
      const auto colon = pair.find(':');
      if (colon == std::string::npos) throw UsageError("--allow expects LINK_A:LINK_B, got '" + pair + "'");
      allowed.push_back({linkIndex(m, pair.substr(0, colon), "--allow"), linkIndex(m, pair.substr(colon + 1), "--allow"),
                         "allowed by the designer (--allow)"});
    }
    render::MeshCache meshes;
    std::vector<Diagnostic> warnings;
    const InterferenceChecker checker(m, s.graph, collisionShapes(s.graph, m, meshes, warnings), allowed);
    printWarnings(warnings, err);

    std::set<std::string> offending;  // links drawn red
    json report{{"scene", o.scene}, {"margin", o.margin}, {"checked_pairs", checker.checked().size()}};
    json excluded = json::array();
    for (const ExcludedPair& p : checker.excluded())
      excluded.push_back({{"a", m.link_name[p.a]}, {"b", m.link_name[p.b]}, {"reason", p.reason}});
    report["excluded"] = excluded;
    VecX q_shown = m.q_init;

    std::ostringstream text;
    text << "interference: " << o.scene << ", " << checker.checked().size() << " pairs checked, "
         << checker.excluded().size() << " excluded:\n";
    for (const ExcludedPair& p : checker.excluded())
      text << "  " << pad(m.link_name[p.a] + " – " + m.link_name[p.b], 40) << p.reason << "\n";

    if (o.motion.empty()) {
      q_shown = parseConfiguration(m, data, o.q, o.deg);
      forwardKinematics(m, data, q_shown);
      std::vector<PairClearance> pairs = checker.atPose(data);
      std::sort(pairs.begin(), pairs.end(), [](const PairClearance& a, const PairClearance& b) {
        return a.colliding != b.colliding ? a.colliding : a.distance < b.distance;
      });
      json found = json::array();
      int colliding = 0, below = 0;
      text << "\nclearance of every checked pair (nearest first):\n";
      for (const PairClearance& p : pairs) {
        const bool flagged = p.colliding || p.distance < o.margin;
        colliding += p.colliding;
        below += !p.colliding && p.distance < o.margin;
        if (flagged) offending.insert({m.link_name[p.a], m.link_name[p.b]});
        text << "  " << pad(m.link_name[p.a] + " – " + m.link_name[p.b], 40);
        if (p.colliding)
          text << "COLLIDING, depth " << mm(p.depth) << " at (" << number(p.point_a.x(), 4) << ", "
               << number(p.point_a.y(), 4) << ", " << number(p.point_a.z(), 4) << ") m\n";
        else
          text << mm(p.distance) << (p.distance < o.margin ? "  below the margin" : "") << "\n";
        found.push_back({{"a", m.link_name[p.a]}, {"b", m.link_name[p.b]}, {"distance", p.distance},
                         {"colliding", p.colliding}, {"depth", p.depth},
                         {"point_a", {p.point_a.x(), p.point_a.y(), p.point_a.z()}},
                         {"point_b", {p.point_b.x(), p.point_b.y(), p.point_b.z()}}});
      }
      text << "\n" << colliding << " colliding, " << below << " below the margin of " << mm(o.margin) << "\n";
      report["pairs"] = found;
      report["colliding"] = colliding;
      report["below_margin"] = below;
    } else {
      const Motion motion = loadSceneMotion(s.scene, o.motion);
      MotionCheckOptions mo;
      mo.margin = o.margin;
      const MotionInterference r = checker.alongMotion(motion, mo);
      for (const std::string& w : r.warnings) err << "rstation: warning: " << w << "\n";
      report["warnings"] = r.warnings;
      json found = json::array();
      double worst = std::numeric_limits<double>::infinity(), worst_time = motion.start_time();
      text << "\nalong motion '" << o.motion << "': " << r.samples << " samples, no point moving more than "
           << mm(r.step_distance) << " between two (joint speeds × reach of the bodies outboard), "
           << r.narrow_phase_queries << " pair queries after the broad phase (" << r.narrow_phase_skipped
           << " more skipped: the pair too far to come within the margin since its last query)\n";
      if (r.pairs.empty()) text << "  no pair came within " << mm(std::max(o.margin, 0.5 * r.step_distance)) << "\n";
      for (const PairAlongMotion& p : r.pairs) {
        offending.insert({m.link_name[p.a], m.link_name[p.b]});
        text << "  " << pad(m.link_name[p.a] + " – " + m.link_name[p.b], 40) << "first at t = " << number(p.first_time, 4)
             << " s, minimum " << mm(p.min_distance) << " at t = " << number(p.min_time, 4) << " s"
             << (p.max_depth > 0 ? ", penetrating up to " + mm(p.max_depth) : std::string()) << "\n";
        found.push_back({{"a", m.link_name[p.a]}, {"b", m.link_name[p.b]}, {"first_time", p.first_time},
                         {"min_distance", p.min_distance}, {"min_time", p.min_time}, {"max_depth", p.max_depth}});
        if (p.min_distance < worst) worst = p.min_distance, worst_time = p.min_time;
      }
      report["motion"] = o.motion;
      report["samples"] = r.samples;
      report["step_distance"] = r.step_distance;
      report["narrow_phase_queries"] = r.narrow_phase_queries;
      report["narrow_phase_skipped"] = r.narrow_phase_skipped;
      report["pairs"] = found;
      q_shown = inverseDynamicsAt(m, motion, {worst_time}).q_all.front();
    }

    if (!o.output.empty()) {
      int width = 0, height = 0;
      parseSize(o.size, "--size", width, height);
      forwardKinematics(m, data, q_shown);
      RenderSceneOptions so;
      so.highlight.assign(offending.begin(), offending.end());
      std::vector<Diagnostic> render_warnings;
      const RenderSceneBuilder builder(s.graph, m, so, meshes, render_warnings);
      const render::Scene scene = builder.build(data);
      render::OffscreenContext context;
      render::Renderer renderer;
      render::RenderOptions ro;
      ro.width = width;
      ro.height = height;
      const render::Camera camera = render::fitCamera(render::CameraPreset::Iso, render::scenePoints(scene),
                                                      static_cast<float>(width) / static_cast<float>(height));
      render::writePng(renderer.render(scene, camera, ro), o.output);
      text << "wrote " << o.output << " (offending links red)\n";
      report["image"] = o.output;
    }
    if (o.json)
      out << report.dump(2) << "\n";
    else
      out << text.str();
    return kDone;
  }, kAnalysisFailed);
}

}  // namespace rs::app
