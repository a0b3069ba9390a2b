// `rstation dynamics`: inverse dynamics along a motion at the chosen levels.
#include "app/dynamics_command.hpp"

#include "app/atomic_file.hpp"
#include "app/limit_checks.hpp"
#include "app/scene_loading.hpp"
#include "app/text_format.hpp"
#include "engine/model/motion_io.hpp"
#include "engine/model/scene_io.hpp"
#include "engine/solve/dynamics.hpp"

#include <nlohmann/json.hpp>

#include <cmath>
#include <iostream>
#include <sstream>
#include <tuple>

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

/// One power of a PowerFlow over the run: its peak, its mean over time and its energy
/// (trapezoids over the samples).
struct PowerSummary {
  double peak = 0.0, mean = 0.0, energy = 0.0;
};

PowerSummary summarize(const DynamicsRun& run, double PowerFlow::*member) {
  PowerSummary s;
  for (size_t k = 0; k < run.power.size(); ++k) {
    const double p = run.power[k].*member;
    if (std::abs(p) > std::abs(s.peak)) s.peak = p;
    if (k > 0) s.energy += 0.5 * (run.power[k - 1].*member + p) * (run.t[k] - run.t[k - 1]);
  }
  const double span = run.t.empty() ? 0.0 : run.t.back() - run.t.front();
  s.mean = span > 0.0 ? s.energy / span : 0.0;
  return s;
}

/// What the motion carries when, as (payload index, from, to) [s].
std::vector<std::tuple<int, double, double>> payloadSpans(const Model& model, const Motion& motion) {
  std::vector<std::tuple<int, double, double>> spans;
  for (const PayloadSpan& span : motion.payloads())
    if (const int p = model.findPayload(span.payload); p >= 0) spans.emplace_back(p, span.begin, span.end);
  return spans;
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
  for (const auto& j : run.main_joints) s << ",tau_friction_" << j << " [" << coordinateUnits(model, j).effort << "]";
  s << ",P_input [W],P_friction [W],P_transmission [W],P_damper [W],payload_mass [kg]";
  s << "\n";
  for (size_t k = 0; k < run.t.size(); ++k) {
    s << run.t[k];
    for (size_t j = 0; j < run.main_joints.size(); ++j)
      s << "," << run.q[k][j] << "," << run.qd[k][j] << "," << run.qdd[k][j] << "," << run.tau[k][j];
    for (int c : motors) s << "," << run.tau_actuator[k][c];
    for (const Vec6& F : run.gateway_wrench[k])
      for (int i = 0; i < 6; ++i) s << "," << F[i];
    for (size_t j = 0; j < run.main_joints.size(); ++j) s << "," << run.tau_friction[k][j];
    const PowerFlow& p = run.power[k];
    s << "," << p.input << "," << p.friction << "," << p.transmission << "," << p.damper << ","
      << (run.payload[k] >= 0 ? model.payloads[run.payload[k]].body.mass : 0.0);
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
    printWarnings(graph.warnings, err);
    Motion motion = !o.motion.empty() ? loadSceneMotion(scene, o.motion)
                    : o.traj.empty()  ? loadMotionProfile(o.profile)
                                      : loadMotionCsv(o.traj);
    if (!o.payload.empty()) {
      // --payload: one of the scene's payloads over the whole motion, or none.
      if (o.payload != "none" && model.findPayload(o.payload) < 0) {
        std::vector<std::string> names;
        for (const PayloadBody& p : model.payloads) names.push_back(p.name);
        const std::string hint = didYouMean(o.payload, names);
        throw UsageError("--payload: the scene has no payload '" + o.payload + "'" +
                         (hint.empty() ? std::string() : " (did you mean '" + hint + "'?)") +
                         (names.empty() ? "; it lists none (`payloads:`)" : ""));
      }
      motion.carryThroughout(o.payload == "none" ? "" : o.payload);
    }
    DynamicsRequest request;
    request.gear_forces = model.ngear > 0;  // the meshes' tooth forces at the low level
    const DynamicsRun run = inverseDynamicsAlong(model, motion, o.samples, request);
    const bool friction = hasFriction(model);
    // Peak |tangential tooth force|, peak |torque on b| and the mean loss of each mesh.
    struct MeshSummary {
      double tangential = 0.0, torque_b = 0.0, loss_energy = 0.0;
    };
    std::vector<MeshSummary> meshes(run.gear_forces.empty() ? 0 : model.ngear);
    for (size_t k = 0; k < run.gear_forces.size(); ++k)
      for (size_t g = 0; g < meshes.size(); ++g) {
        const GearMeshForce& f = run.gear_forces[k][g];
        meshes[g].tangential = std::max(meshes[g].tangential, f.tangential);
        meshes[g].torque_b = std::max(meshes[g].torque_b, std::abs(f.torque_b));
        if (k > 0) meshes[g].loss_energy += 0.5 * (run.gear_forces[k - 1][g].loss + f.loss) * (run.t[k] - run.t[k - 1]);
      }
    const std::vector<std::pair<const char*, double PowerFlow::*>> powers = {
        {"input", &PowerFlow::input}, {"friction", &PowerFlow::friction},
        {"transmission", &PowerFlow::transmission}, {"dampers", &PowerFlow::damper}};
    if (!o.csv.empty()) writeFileAtomically(o.csv, dynamicsCsv(run, model));
    // Limits: the joints' own and the drives' catalogue motors, on every sample; each one
    // exceeded is a warning (the JSON lists them under `violations`).
    const std::vector<LimitViolation> violations = checkRunLimits(scene, model, run);
    for (const LimitViolation& v : violations) err << "rstation: warning: limit exceeded: " << describe(v, model) << "\n";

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
        if (friction) {
          const CoordinateUnits u = coordinateUnits(model, run.main_joints[j]);
          joints[run.main_joints[j]]["peak_friction_" + std::string(u.effort_name)] = peakAndRms(run.tau_friction, j).peak;
        }
      }
      json power = json::object();
      for (const auto& [name, member] : powers) {
        const PowerSummary p = summarize(run, member);
        power[name] = {{"peak", p.peak}, {"mean", p.mean}, {"energy", p.energy}};
      }
      json payloads = json::array();
      for (const auto& [p, from, to] : payloadSpans(model, motion))
        payloads.push_back({{"name", model.payloads[p].name}, {"mass", model.payloads[p].body.mass},
                            {"port", model.payloads[p].port_name}, {"from", from}, {"to", to}});
      json mesh_json = json::object();
      for (size_t g = 0; g < meshes.size(); ++g)
        mesh_json[model.gear_loops[g].name] = {{"peak_tangential_force", meshes[g].tangential},
                                               {"peak_torque_b", meshes[g].torque_b},
                                               {"energy_lost", meshes[g].loss_energy}};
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
                  {"power", power},
                  {"payloads", payloads},
                  {"gear_meshes", mesh_json},
                  {"violations", violationsJson(violations, model)},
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
        << number(run.seconds_per_sample * 1e6, 3) << " µs of dynamics per sample\n";
    for (const auto& [p, from, to] : payloadSpans(model, motion))
      out << "payload: " << model.payloads[p].name << " (" << number(model.payloads[p].body.mass) << " kg at "
          << model.payloads[p].port_name << ") from " << number(from) << " s to " << number(to) << " s\n";
    out << "\n";
    // Each row's quantity by its joint type: torque [N·m], or force [N] for a prismatic joint;
    // with friction, the peak of the bearing friction each joint's torque includes.
    std::vector<std::vector<std::string>> rows{{"main joint", "quantity", "peak", "RMS"}};
    if (friction) rows[0].push_back("friction peak");
    for (size_t j = 0; j < run.main_joints.size(); ++j) {
      double peak, rms;
      stats(run.tau, j, peak, rms);
      rows.push_back({run.main_joints[j], effortLabel(model, run.main_joints[j]), number(peak, 6), number(rms, 6)});
      if (friction) rows.back().push_back(number(peakAndRms(run.tau_friction, j).peak, 6));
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
    // Where the power goes: what the actuators give, and what friction, the transmission and the
    // dampers take (the rest changes the robot's energy).
    if (friction || meshesLosePower(model) || trainsLumpedAtJoints(model) || !model.springs.empty()) {
      std::vector<std::vector<std::string>> prows{{"power", "peak [W]", "mean [W]", "energy [J]"}};
      for (const auto& [name, member] : powers) {
        const PowerSummary p = summarize(run, member);
        prows.push_back({name, number(p.peak, 6), number(p.mean, 6), number(p.energy, 6)});
      }
      out << "\n" << table(prows);
    }
    if (!meshes.empty()) {
      std::vector<std::vector<std::string>> mrows{
          {"gear mesh", "peak tooth force [N]", "peak torque on b [N·m]", "energy lost [J]"}};
      for (size_t g = 0; g < meshes.size(); ++g)
        mrows.push_back({model.gear_loops[g].name, number(meshes[g].tangential, 6), number(meshes[g].torque_b, 6),
                         number(meshes[g].loss_energy, 6)});
      out << "\n" << table(mrows);
    }
    if (!o.csv.empty()) out << "\nwrote " << o.csv << "\n";
    return kDone;
  }, kAnalysisFailed);
}

}  // namespace rs::app
