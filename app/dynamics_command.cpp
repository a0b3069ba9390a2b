// `rstation dynamics`: inverse dynamics along a motion at the chosen levels.
#include "app/dynamics_command.hpp"

#include "app/atomic_file.hpp"
#include "app/scene_loading.hpp"
#include "app/text_format.hpp"
#include "engine/model/motion_io.hpp"
#include "engine/model/scene_io.hpp"
#include "engine/solve/dynamics.hpp"

#include <nlohmann/json.hpp>

#include <cmath>
#include <iostream>
#include <sstream>

namespace rs::app {

namespace {

using nlohmann::json;

/// Peak and RMS of a coordinate's generalised force, named by what it is: {"quantity":
/// "torque", "unit": "N·m", "peak_torque", "rms_torque"} or the same with "force", "N".
json effortJson(const Model& model, const std::string& name, double peak, double rms) {
  const CoordinateUnits u = coordinateUnits(model, name);
  const std::string q = u.effort_name;
  return {{"quantity", q}, {"unit", u.effort}, {"peak_" + q, peak}, {"rms_" + q, rms}};
}

}  // namespace

CoordinateUnits coordinateUnits(JointType type) {
  if (type == JointType::Prismatic) return {"m", "m/s", "m/s²", "N", "force"};
  return {"rad", "rad/s", "rad/s²", "N·m", "torque"};
}

CoordinateUnits coordinateUnits(const Model& model, const std::string& name) {
  const int i = model.findCoordinate(name);
  return coordinateUnits(i >= 0 ? model.q_type[i] : JointType::Revolute);
}

std::string effortLabel(const Model& model, const std::string& name) {
  const CoordinateUnits u = coordinateUnits(model, name);
  return std::string(u.effort_name) + " [" + u.effort + "]";
}

std::string dynamicsCsv(const DynamicsRun& run, const Model& model) {
  std::ostringstream s;
  s.precision(12);
  s << "t [s]";
  for (const auto& j : run.main_joints) {
    const CoordinateUnits u = coordinateUnits(model, j);
    s << ",q_" << j << " [" << u.position << "],qd_" << j << " [" << u.velocity << "],qdd_" << j << " ["
      << u.acceleration << "],tau_" << j << " [" << u.effort << "]";
  }
  std::vector<int> motors;
  for (size_t c = 0; c < run.actuators.size(); ++c)
    if (model.q_actuation[model.independent[c]] == Actuation::Motor) {
      motors.push_back(static_cast<int>(c));
      s << ",tau_motor_" << run.actuators[c] << " [" << coordinateUnits(model, run.actuators[c]).effort << "]";
    }
  for (const auto& g : run.gateways)
    for (const char* c : {"mx", "my", "mz", "fx", "fy", "fz"}) s << ",F_" << g << "_" << c << (c[0] == 'm' ? " [N·m]" : " [N]");
  s << "\n";
  for (size_t k = 0; k < run.t.size(); ++k) {
    s << run.t[k];
    for (size_t j = 0; j < run.main_joints.size(); ++j)
      s << "," << run.q[k][j] << "," << run.qd[k][j] << "," << run.qdd[k][j] << "," << run.tau[k][j];
    for (int c : motors) s << "," << run.tau_actuator[k][c];
    for (const Vec6& F : run.gateway_wrench[k])
      for (int i = 0; i < 6; ++i) s << "," << F[i];
    s << "\n";
  }
  return s.str();
}

int runDynamics(const DynamicsOptions& o, std::ostream& out, std::ostream& err) {
  return runReportingErrors(err, [&] {
    const int sources = !o.motion.empty() + !o.traj.empty() + !o.profile.empty();
    if (sources != 1) throw UsageError("dynamics needs exactly one of --motion NAME, --traj FILE.csv, --profile FILE.yaml");
    if (o.samples < 2) throw UsageError("--samples must be at least 2");
    const Scene scene = loadScene(o.scene);
    LevelOverrides levels;
    if (!o.level.empty()) {
      const auto l = parseLevel(o.level);
      if (!l) throw UsageError("--level: unknown level '" + o.level + "' (one of kinematic, high, intermediate, low)");
      levels = uniformLevel(flatten(scene), *l);
    }
    for (const auto& [path, l] : parseLevelSets(o.sets)) levels[path] = l;
    const FlatGraph graph = flatten(scene, levels);
    const Model model = compile(graph);
    for (const Diagnostic& d : graph.warnings) err << "rstation: warning: " << d.str() << "\n";
    const Motion motion = !o.motion.empty() ? loadSceneMotion(scene, o.motion)
                          : o.traj.empty()  ? loadMotionProfile(o.profile)
                                            : loadMotionCsv(o.traj);
    const DynamicsRun run = inverseDynamicsAlong(model, motion, o.samples);
    if (!o.csv.empty()) writeFileAtomically(o.csv, dynamicsCsv(run, model));

    // Peak and RMS per main joint and per actuator.
    auto stats = [&](const std::vector<VecX>& series, size_t j, double& peak, double& rms) {
      const PeakRms s = peakAndRms(series, j);
      peak = s.peak;
      rms = s.rms;
    };
    json levels_json = json::object();
    for (size_t m = 0; m < graph.modules.size(); ++m)
      levels_json[graph.modules[m].path.empty() ? scene.top.name : graph.modules[m].path] =
          toString(graph.modules[m].level);
    if (o.json) {
      json joints = json::object(), actuators = json::object();
      for (size_t j = 0; j < run.main_joints.size(); ++j) {
        double peak, rms;
        stats(run.tau, j, peak, rms);
        joints[run.main_joints[j]] = effortJson(model, run.main_joints[j], peak, rms);
      }
      for (size_t c = 0; c < run.actuators.size(); ++c) {
        double peak, rms;
        stats(run.tau_actuator, c, peak, rms);
        actuators[run.actuators[c]] = effortJson(model, run.actuators[c], peak, rms);
      }
      json gateways = json::object();
      for (size_t g = 0; g < run.gateways.size(); ++g) {
        double fmax = 0, mmax = 0;
        for (const auto& sample : run.gateway_wrench) {
          fmax = std::max(fmax, sample[g].tail<3>().norm());
          mmax = std::max(mmax, sample[g].head<3>().norm());
        }
        gateways[run.gateways[g]] = {{"peak_force", fmax}, {"peak_moment", mmax}};
      }
      out << json{{"scene", o.scene},
                  {"gateways", gateways},
                  {"actuation", model.actuated == Actuated::Redundant ? "redundant: minimum-norm torques (pseudo-inverse)"
                                : model.actuated == Actuated::Under  ? "under-actuated"
                                                                     : "exact"},
                  {"levels", levels_json},
                  {"samples", run.t.size()},
                  {"duration", motion.duration()},
                  {"main_joints", joints},
                  {"actuators", actuators},
                  {"seconds_per_sample", run.seconds_per_sample}}
                 .dump(2)
          << "\n";
      return kDone;
    }
    out << "levels:";
    for (const auto& [name, level] : levels_json.items()) out << " " << name << "=" << level.get<std::string>();
    if (model.actuated == Actuated::Redundant)
      out << "\nactuation: redundant (" << model.independent.size() << " actuators for " << model.dof
          << " degrees of freedom): the minimum-norm actuator torques, through the pseudo-inverse";
    out << "\n" << run.t.size() << " samples over " << number(motion.duration()) << " s, "
        << number(run.seconds_per_sample * 1e6, 3) << " µs of dynamics per sample\n\n";
    // Each row's quantity by its joint type: torque [N·m], or force [N] for a prismatic joint.
    std::vector<std::vector<std::string>> rows{{"main joint", "quantity", "peak", "RMS"}};
    for (size_t j = 0; j < run.main_joints.size(); ++j) {
      double peak, rms;
      stats(run.tau, j, peak, rms);
      rows.push_back({run.main_joints[j], effortLabel(model, run.main_joints[j]), number(peak, 6), number(rms, 6)});
    }
    out << table(rows);
    if (run.actuators != run.main_joints) {
      std::vector<std::vector<std::string>> arows{{"actuator", "quantity", "peak", "RMS"}};
      for (size_t c = 0; c < run.actuators.size(); ++c) {
        double peak, rms;
        stats(run.tau_actuator, c, peak, rms);
        arows.push_back({run.actuators[c], effortLabel(model, run.actuators[c]), number(peak, 6), number(rms, 6)});
      }
      out << "\n" << table(arows);
    }
    if (!run.gateways.empty()) {
      std::vector<std::vector<std::string>> grows{{"gateway (bearing load)", "peak force [N]", "peak moment [N·m]"}};
      for (size_t g = 0; g < run.gateways.size(); ++g) {
        double fmax = 0, mmax = 0;
        for (const auto& sample : run.gateway_wrench) {
          fmax = std::max(fmax, sample[g].tail<3>().norm());
          mmax = std::max(mmax, sample[g].head<3>().norm());
        }
        grows.push_back({run.gateways[g], number(fmax, 6), number(mmax, 6)});
      }
      out << "\n" << table(grows);
    }
    if (!o.csv.empty()) out << "\nwrote " << o.csv << "\n";
    return kDone;
  }, kAnalysisFailed);
}

}  // namespace rs::app
