// The commands of the `rstation` executable: info, check (the scene and every motion it names), fk, ik.
#include "app/commands.hpp"

#include "app/scene_loading.hpp"
#include "app/text_format.hpp"
#include "engine/model/motion_io.hpp"
#include "engine/solve/ik.hpp"
#include "engine/solve/kinematics.hpp"
#include "engine/solve/loops.hpp"

#include <nlohmann/json.hpp>

#include <algorithm>
#include <array>
#include <future>
#include <cmath>
#include <functional>
#include <iostream>
#include <optional>

namespace rs::app {

namespace {

using nlohmann::json;

constexpr double kDeg = M_PI / 180.0;

/// Significant digits of the poses `fk` prints (and of the coordinates fk and ik print).
constexpr int kPastedDigits = 12;

/// Runs a command body; every failure, bad input or not, exits 2 for these commands.
int guarded(std::ostream& err, const std::function<int()>& body) { return runReportingErrors(err, body, kBadInput); }

json warningsJson(const LoadedScene& s) {
  json w = json::array();
  for (const Diagnostic& d : s.graph.warnings) w.push_back(d.str());
  return w;
}

/// What is present in a compiled model: bodies, joints, ports, transmission elements (links,
/// joints and gear meshes).
struct Counts {
  int links = 0, joints = 0, movable = 0, ports = 0, transmission = 0, meshes = 0;
};

Counts countModel(const FlatGraph& g, const Model& m) {
  Counts c;
  c.links = m.nlinks - 1;
  c.movable = m.nq;
  c.joints = static_cast<int>(g.joints.size()) - m.dropped_joints;
  for (int k = 0; k < m.nlinks; ++k) {
    const FlatLink& l = g.links[m.link_flat[k]];
    c.ports += static_cast<int>(l.ports.size());
    c.transmission += l.role == Role::Transmission ? 1 : 0;
  }
  // Present joints: the tree joint of every link but the ground, and the cut joints.
  for (int k = 1; k < m.nlinks; ++k) c.transmission += g.joints[m.link_joint[k]].role == Role::Transmission ? 1 : 0;
  for (const CutJoint& cut : m.cuts) c.transmission += g.joints[cut.joint].role == Role::Transmission ? 1 : 0;
  c.meshes = m.ngear;  // every mesh present is a gear loop
  c.transmission += c.meshes;
  return c;
}

json countsJson(const Counts& c) {
  return {{"links", c.links}, {"joints", c.joints}, {"movable_joints", c.movable}, {"ports", c.ports},
          {"transmission_elements", c.transmission}, {"gear_meshes", c.meshes}};
}

const char* toString(Actuated a) {
  switch (a) {
    case Actuated::Exact: return "exact";
    case Actuated::Under: return "under-actuated";
    case Actuated::Redundant: return "redundant";
  }
  return "?";
}

std::vector<std::string> coordinateNames(const Model& m, const std::vector<int>& idx) {
  std::vector<std::string> out;
  for (int i : idx) out.push_back(m.q_name[i]);
  return out;
}

std::string joinNames(const std::vector<std::string>& names) {
  std::string s;
  for (const auto& n : names) s += (s.empty() ? "" : ", ") + n;
  return s.empty() ? "(none)" : s;
}

/// Degrees for revolute and screw coordinates, unchanged for prismatic ones.
double angleScale(const Model& m, int i, bool deg) { return deg && m.q_type[i] != JointType::Prismatic ? kDeg : 1.0; }

json poseJson(const SE3& T, bool deg) {
  const Vec3 rpy = rpyFromRotation(T.R) / (deg ? kDeg : 1.0);
  json mat = json::array();
  const Mat4 M = T.matrix();
  for (int r = 0; r < 4; ++r) mat.push_back({M(r, 0), M(r, 1), M(r, 2), M(r, 3)});
  return {{"position", {T.p.x(), T.p.y(), T.p.z()}}, {"rpy", {rpy.x(), rpy.y(), rpy.z()}}, {"matrix", mat}};
}

json coordinatesJson(const Model& m, const VecX& q, bool deg) {
  json out = json::object();
  for (int i = 0; i < m.nq; ++i) out[m.q_name[i]] = q[i] / angleScale(m, i, deg);
  return out;
}

std::string coordinatesText(const Model& m, const VecX& q, bool deg) {
  std::vector<std::vector<std::string>> rows{{"joint", deg ? "value [deg or m]" : "value [rad or m]", "role"}};
  for (int i = 0; i < m.nq; ++i)
    rows.push_back({m.q_name[i], number(q[i] / angleScale(m, i, deg), kPastedDigits),
                    std::find(m.independent.begin(), m.independent.end(), i) != m.independent.end() ? "independent"
                                                                                                    : "dependent"});
  return table(rows);
}

void printModuleTree(const FlatGraph& g, int module, int depth, std::ostream& out) {
  const FlatModule& m = g.modules[module];
  const std::string name = m.path.empty() ? "(top)" : m.path.substr(m.path.rfind('/') + 1);
  out << std::string(2 + 2 * depth, ' ') << name << "  [" << toString(m.level) << "]";
  if (!m.gateways.empty()) out << "  gateways: " << joinNames(m.gateways);
  out << "\n";
  for (size_t c = 0; c < g.modules.size(); ++c)
    if (g.modules[c].parent == module) printModuleTree(g, static_cast<int>(c), depth + 1, out);
}

/// Samples per second of motion for the limit checks, and the bounds on their count: 1 ms
/// steps find a quintic segment's peak speed 1.875 Δq/T to within 1e-5 of it for T ≥ 0.1 s.
constexpr int kLimitSamplesPerSecond = 1000, kMinLimitSamples = 1001, kMaxLimitSamples = 100001;

/// What checking a scene's motions found: errors (bad input), warnings, and one JSON object
/// per motion.
struct MotionChecks {
  std::vector<Diagnostic> errors, warnings;
  json report = json::array();
};

/// A position or speed with its unit: rad (and degrees) for a turning joint, m for a sliding one.
std::string quantityText(double value, JointType type, bool speed) {
  if (type == JointType::Prismatic) return number(value, 4) + (speed ? " m/s" : " m");
  return number(value, 4) + (speed ? " rad/s (" : " rad (") + number(value / kDeg, 4) + (speed ? "°/s)" : "°)");
}

const char* toString(LimitKind kind) {
  switch (kind) {
    case LimitKind::Velocity: return "velocity";
    case LimitKind::Lower: return "lower";
    case LimitKind::Upper: return "upper";
  }
  return "?";
}

/// Loads every motion the scene names: one that does not load or names a joint the scene has
/// not is an error at its file's line; a joint that is no coordinate at the levels in force,
/// and a speed or position past a joint's limits (sampled every millisecond, bounded by
/// count), are warnings at the joint's name in the motion file.
MotionChecks checkMotions(const LoadedScene& s) {
  MotionChecks out;
  for (const Scene::NamedMotion& nm : s.scene.motions) {
    json entry = {{"name", nm.name}, {"file", nm.resolved}};
    Motion motion;
    try {
      motion = loadSceneMotion(s.scene, nm.name);
    } catch (const SceneError& e) {
      json errors = json::array();
      for (const Diagnostic& d : e.diagnostics()) {
        out.errors.push_back(d);
        errors.push_back(d.str());
      }
      entry["ok"] = false;
      entry["errors"] = errors;
      out.report.push_back(entry);
      continue;
    }
    const std::string element = "motion '" + nm.name + "'";
    std::vector<JointLimits> limits;
    std::vector<JointType> types;
    for (size_t c = 0; c < motion.joints().size(); ++c) {
      const std::string& name = motion.joints()[c];
      const auto j = std::find_if(s.graph.joints.begin(), s.graph.joints.end(),
                                  [&](const FlatJoint& f) { return f.name == name; });
      limits.push_back(j->limits);  // loadSceneMotion found every joint in the scene
      types.push_back(j->type);
      if (s.model.findCoordinate(name) < 0)
        out.warnings.push_back({motion.jointMark(c), element,
                                "joint '" + name + "' is not a coordinate at the levels in force: dynamics along the "
                                "motion needs it at another level"});
    }
    const int samples = std::clamp(static_cast<int>(std::ceil(motion.duration() * kLimitSamplesPerSecond)) + 1,
                                   kMinLimitSamples, kMaxLimitSamples);
    json excesses = json::array();
    for (const LimitExcess& e : limitExcesses(motion, limits, samples)) {
      const std::string& name = motion.joints()[e.joint];
      const JointType type = types[e.joint];
      const bool speed = e.kind == LimitKind::Velocity;
      const std::string what = speed ? "speed" : "position";
      const std::string past = speed ? "over its velocity limit" : e.kind == LimitKind::Lower ? "below its lower limit"
                                                                                               : "above its upper limit";
      out.warnings.push_back({motion.jointMark(e.joint), element,
                              "joint '" + name + "' " + what + " reaches " + quantityText(e.peak, type, speed) +
                                  " at t = " + number(e.peak_time, 4) + " s, " + past + " " +
                                  quantityText(e.limit, type, speed) + "; first past it at t = " +
                                  number(e.first_time, 4) + " s"});
      excesses.push_back({{"joint", name},
                          {"limit", toString(e.kind)},
                          {"limit_value", e.limit},
                          {"peak", e.peak},
                          {"peak_time", e.peak_time},
                          {"first_time", e.first_time},
                          {"units", type == JointType::Prismatic ? (speed ? "m/s" : "m") : (speed ? "rad/s" : "rad")}});
    }
    entry["ok"] = true;
    entry["joints"] = motion.joints();
    entry["duration"] = motion.duration();
    entry["samples"] = samples;
    entry["limit_excesses"] = excesses;
    out.report.push_back(entry);
  }
  return out;
}

}  // namespace

int runInfo(const SceneOptions& o, std::ostream& out, std::ostream& err) {
  return guarded(err, [&] {
    const LoadedScene s = loadCompiled(o.scene, parseLevelSets(o.sets));
    const Model& m = s.model;
    printWarnings(s.graph.warnings, err);
    const Counts now = countModel(s.graph, m);

    // The same scene with every module at one level, for the per-level table.
    json per_level = json::object();
    std::vector<std::vector<std::string>> rows{
        {"level", "links", "joints", "movable", "ports", "transmission", "loops", "gears", "dof"}};
    // Each level flattened and compiled on its own thread (a large model takes a tenth of a
    // second a level), the rows then filled in order.
    struct LevelCounts {
      std::optional<Counts> counts;
      int loops = 0, gear_loops = 0, dof = 0;
      std::optional<Diagnostic> error;
    };
    const std::array<Level, 4> levels{Level::Kinematic, Level::High, Level::Intermediate, Level::Low};
    std::array<std::future<LevelCounts>, 4> pending;
    for (size_t i = 0; i < levels.size(); ++i)
      pending[i] = std::async(std::launch::async, [&s, level = levels[i]] {
        LevelCounts out;
        try {
          const FlatGraph g = flatten(s.scene, uniformLevel(s.graph, level));
          const Model ml = compile(g);
          out.counts = countModel(g, ml);
          out.loops = ml.ncut;
          out.gear_loops = ml.ngear;
          out.dof = ml.dof;
        } catch (const SceneError& e) {
          out.error = e.diagnostics().front();
        }
        return out;
      });
    for (size_t i = 0; i < levels.size(); ++i) {
      const Level level = levels[i];
      const LevelCounts r = pending[i].get();
      if (r.error) {
        per_level[toString(level)] = {{"error", r.error->str()}};
        rows.push_back({toString(level), "error: " + r.error->message});
        continue;
      }
      const Counts& c = *r.counts;
      json j = countsJson(c);
      j["loops"] = r.loops;
      j["gear_loops"] = r.gear_loops;
      j["dof"] = r.dof;
      per_level[toString(level)] = j;
      rows.push_back({toString(level), std::to_string(c.links), std::to_string(c.joints), std::to_string(c.movable),
                      std::to_string(c.ports), std::to_string(c.transmission), std::to_string(r.loops),
                      std::to_string(r.gear_loops), std::to_string(r.dof)});
    }

    json loops = json::array();
    for (const LoopMap& l : m.loops) loops.push_back({{"cut_joint", s.graph.joints[m.cuts[l.cut].joint].name},
                                                      {"coordinates", coordinateNames(m, l.q)}});
    json gear_loops = json::array();
    for (const GearLoop& gl : m.gear_loops)
      gear_loops.push_back(
          {{"mesh", gl.name}, {"carrier", m.link_name[gl.carrier]}, {"coordinates", coordinateNames(m, gl.q)}});
    if (o.json) {
      json modules = json::array();
      for (const FlatModule& fm : s.graph.modules)
        modules.push_back({{"path", fm.path},
                           {"parent", fm.parent < 0 ? json(nullptr) : json(s.graph.modules[fm.parent].path)},
                           {"level", toString(fm.level)},
                           {"gateways", fm.gateways}});
      json j = {{"scene", o.scene},
                {"modules", modules},
                {"counts", countsJson(now)},
                {"levels", per_level},
                {"loops", loops},
                {"gear_loops", gear_loops},
                {"dof", m.dof},
                {"constraint_rank", m.rank},
                {"independent", coordinateNames(m, m.independent)},
                {"dependent", coordinateNames(m, m.dependent)},
                {"actuation", toString(m.actuated)},
                {"q_order", {{"all", positionalOrder(m).all}, {"independent", positionalOrder(m).independent}}},
                {"warnings", warningsJson(s)}};
      out << j.dump(2) << "\n";
      return kDone;
    }
    out << "scene: " << o.scene << "\n";
    out << "modules:\n";
    printModuleTree(s.graph, 0, 0, out);
    out << "at the levels in force: " << now.links << " links (ground not counted), " << now.joints << " joints ("
        << now.movable << " movable), " << now.ports << " ports, " << now.transmission
        << " transmission elements (" << now.meshes << " gear meshes)\n";
    out << "\nwith every module at one level:\n" << table(rows);
    out << "\nloops: " << m.ncut << "\n";
    for (const LoopMap& l : m.loops)
      out << "  cut joint " << s.graph.joints[m.cuts[l.cut].joint].name << ", closing "
          << joinNames(coordinateNames(m, l.q)) << "\n";
    out << "gear loops: " << m.ngear << (m.ngear > 0 ? " (rstation gears lists them)" : "") << "\n";
    for (const GearLoop& gl : m.gear_loops)
      out << "  mesh " << gl.name << " on carrier " << m.link_name[gl.carrier] << ", coupling "
          << joinNames(coordinateNames(m, gl.q)) << "\n";
    out << "degrees of freedom: " << m.dof;
    if (m.nc > 0) out << " (" << m.nq << " coordinates − rank " << m.rank << " of the constraint Jacobian)";
    out << "\nindependent coordinates: " << joinNames(coordinateNames(m, m.independent)) << "\n";
    out << "dependent coordinates: " << joinNames(coordinateNames(m, m.dependent)) << "\n";
    out << "actuation: " << toString(m.actuated) << "\n";
    const PositionalOrder order = positionalOrder(m);
    out << "--q by position: every coordinate (" << order.all.size() << "): " << joinNames(order.all)
        << "\n                 or the independent ones (" << order.independent.size()
        << "): " << joinNames(order.independent) << "\n--q by name: \"NAME=VALUE ...\" (full names as above, or their last part), the rest at the assembly pose\n";
    return kDone;
  });
}

int runCheck(const SceneOptions& o, std::ostream& out, std::ostream& err) {
  return guarded(err, [&] {
    const LoadedScene s = loadCompiled(o.scene, parseLevelSets(o.sets));
    printWarnings(s.graph.warnings, err);
    const Counts c = countModel(s.graph, s.model);
    const MotionChecks motions = checkMotions(s);
    printWarnings(motions.warnings, err);
    for (const Diagnostic& d : motions.errors) err << "rstation: error: " << d.str() << "\n";
    const bool ok = motions.errors.empty();
    const size_t warnings = s.graph.warnings.size() + motions.warnings.size();
    if (o.json) {
      json w = warningsJson(s), e = json::array();
      for (const Diagnostic& d : motions.warnings) w.push_back(d.str());
      for (const Diagnostic& d : motions.errors) e.push_back(d.str());
      out << json{{"scene", o.scene}, {"ok", ok},          {"counts", countsJson(c)},
                  {"warnings", w},    {"errors", e},       {"motions", motions.report}}
                     .dump(2)
          << "\n";
    } else if (ok) {
      out << o.scene << ": ok (" << c.links << " links, " << c.joints << " joints, " << s.model.dof
          << " degrees of freedom, " << motions.report.size() << (motions.report.size() == 1 ? " motion, " : " motions, ")
          << warnings << " warnings)\n";
    }
    return ok ? kDone : kBadInput;
  });
}

int runFk(const FkOptions& o, std::ostream& out, std::ostream& err) {
  return guarded(err, [&] {
    const LoadedScene s = loadCompiled(o.scene, parseLevelSets(o.sets));
    const Model& m = s.model;
    Data data(m);
    const VecX q = parseConfiguration(m, data, o.q, o.deg, "--q");
    forwardKinematics(m, data, q);
    std::vector<int> frames;
    if (!o.frame.empty()) {
      frames.push_back(resolveFrame(s, o.frame));
    } else {
      for (int f = 0; f < static_cast<int>(m.frame_name.size()); ++f) frames.push_back(f);
    }
    if (o.json) {
      json fr = json::array();
      for (int f : frames) {
        json p = poseJson(framePose(m, data, f), o.deg);
        p["name"] = m.frame_name[f];
        fr.push_back(p);
      }
      out << json{{"q", coordinatesJson(m, q, o.deg)}, {"angles", o.deg ? "deg" : "rad"}, {"frames", fr}}.dump(2)
          << "\n";
      return kDone;
    }
    out << coordinatesText(m, q, o.deg) << "\n";
    std::vector<std::vector<std::string>> rows{
        {"frame", "x [m]", "y [m]", "z [m]", o.deg ? "roll [deg]" : "roll [rad]", "pitch", "yaw"}};
    for (int f : frames) {
      const SE3 T = framePose(m, data, f);
      const Vec3 rpy = rpyFromRotation(T.R) / (o.deg ? kDeg : 1.0);
      // 12 significant digits: a pose pasted into `ik --target` is within 1e-12 (relative) of
      // the computed one, well inside ik's 1e-10 m / 1e-10 rad tolerance for a reach of metres.
      rows.push_back({m.frame_name[f], number(T.p.x(), kPastedDigits), number(T.p.y(), kPastedDigits),
                      number(T.p.z(), kPastedDigits), number(rpy.x(), kPastedDigits), number(rpy.y(), kPastedDigits),
                      number(rpy.z(), kPastedDigits)});
    }
    out << table(rows);
    return kDone;
  });
}

int runIk(const IkCommandOptions& o, std::ostream& out, std::ostream& err) {
  return guarded(err, [&] {
    const LoadedScene s = loadCompiled(o.scene, parseLevelSets(o.sets));
    const Model& m = s.model;
    Data data(m);
    if (o.frame.empty()) throw UsageError("ik needs --frame");
    if (o.position_only && o.full_pose) throw UsageError("give --position-only or --full-pose, not both");
    const int frame = resolveFrame(s, o.frame);
    const std::vector<double> t = parseNumbers(o.target, "--target");
    const int chain_dof = chainDegreesOfFreedom(m, data, frame);
    const bool position_only = o.position_only || (!o.full_pose && chain_dof < 6);
    // A position-only target may give the position alone.
    if (t.size() != 6 && !(position_only && t.size() == 3))
      throw UsageError("--target expects 6 numbers \"x y z roll pitch yaw\"" +
                       std::string(position_only ? " (or 3, \"x y z\", with the position only)" : "") + ", got " +
                       std::to_string(t.size()));
    const double a = o.deg ? kDeg : 1.0;
    const Vec3 rpy = t.size() == 6 ? Vec3(Vec3(t[3], t[4], t[5]) * a) : Vec3(Vec3::Zero());
    const SE3 target = poseFromXyzRpy(Vec3(t[0], t[1], t[2]), rpy);
    VecX q = parseConfiguration(m, data, o.seed, o.deg, "--seed");
    IkOptions options;
    options.restarts = o.restarts;
    options.record_history = true;
    IkResult r;
    // Position only by default on a short chain; when the target gives an orientation, the
    // full pose is tried first, so that a pose pasted from fk comes back as that pose (a SCARA
    // reaches one point with either elbow, and only one of them has fk's yaw).
    bool orientation_reached = false;
    if (position_only && !o.position_only && t.size() == 6) {
      VecX q_full = q;
      const IkResult full = solveIk(m, data, frame, target, q_full, options);
      if (full.converged) r = full, q = q_full, orientation_reached = true;
    }
    if (!orientation_reached) {
      options.position_only = position_only;
      r = solveIk(m, data, frame, target, q, options);
    }
    std::string mode_note;
    if (position_only)
      mode_note = "position only: " + (o.position_only ? std::string("--position-only; ") : std::string()) +
                  "the chain to " + o.frame + " has " + std::to_string(chain_dof) + " degree" +
                  (chain_dof == 1 ? "" : "s") + " of freedom" +
                  (o.position_only        ? std::string()
                   : orientation_reached ? std::string(" (fewer than 6); the orientation given is reachable too, and reached")
                                         : std::string(" (fewer than 6): the orientation is left free; --full-pose asks for both"));
    if (!mode_note.empty() && !o.json) err << "rstation: note: " << mode_note << "\n";
    if (o.json) {
      json j{{"converged", r.converged},
             {"iterations", r.iterations},
             {"attempts", r.attempts},
             {"mode", position_only ? "position" : "pose"},
             {"chain_dof", chain_dof},
             {"error_position", r.error_position},
             {"error_rotation", r.error_rotation},
             {"angles", o.deg ? "deg" : "rad"},
             {"q", coordinatesJson(m, q, o.deg)}};
      if (!mode_note.empty()) j["note"] = mode_note;
      out << j.dump(2) << "\n";
    } else {
      out << (r.converged ? "converged" : "did not converge") << " in " << r.iterations << " iterations ("
          << r.attempts << " attempt" << (r.attempts == 1 ? "" : "s") << "), position error "
          << number(r.error_position, 3) << " m, rotation error " << number(r.error_rotation, 3) << " rad"
          << (position_only ? " (orientation left free)" : "") << "\n";
      out << coordinatesText(m, q, o.deg);
    }
    if (!r.converged) {
      err << "rstation: error: inverse kinematics of '" << o.frame << "' did not converge (position error "
          << number(r.error_position, 3) << " m"
          << (position_only ? std::string() : ", rotation error " + number(r.error_rotation, 3) + " rad")
          << "); the target may be out of reach or outside the joint limits\n";
      return kAnalysisFailed;
    }
    return kDone;
  });
}

}  // namespace rs::app
