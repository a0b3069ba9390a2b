// The first natural frequency on a grid of poses: loop closure by continuation, holding torques,
// modal analysis per pose, on worker threads with a plant each.
#include "engine/solve/frequency_map.hpp"

#include "engine/solve/kinematics.hpp"
#include "engine/solve/loops.hpp"

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cmath>
#include <exception>
#include <stdexcept>
#include <thread>

namespace rs {

namespace {

/// A main joint the designer drives: directly, or through a transmission from its motors.
bool drivenMain(const Model& m, int i) {
  return m.q_role[i] == Role::Main && (m.q_actuation[i] == Actuation::Direct || m.q_actuation[i] == Actuation::Transmission);
}

/// The model whose independent coordinates are the driven main joints when motors drive it (a
/// module at the low level: the motors and the rest of the train follow through the gear
/// loops), else the model itself.
Model steppedModel(const Model& m) {
  const bool motors = std::any_of(m.independent.begin(), m.independent.end(),
                                  [&](int i) { return m.q_actuation[i] == Actuation::Motor; });
  if (!motors) return m;
  Model driven = m;
  driven.independent.clear();
  driven.dependent.clear();
  for (int i = 0; i < m.nq; ++i) (drivenMain(m, i) ? driven.independent : driven.dependent).push_back(i);
  return driven;
}

/// As the workspace's default: on the main link with the most joints between it and the ground,
/// the frame farthest from the link's origin (a tool port), else the link's own frame.
int defaultFrame(const Model& m) {
  int best = 0, best_depth = -1;
  for (int k = 1; k < m.nlinks; ++k) {
    if (m.link_role[k] != Role::Main) continue;
    int depth = 0;
    for (int j = k; j > 0; j = m.link_parent[j]) depth += m.link_q[j] >= 0 ? 1 : 0;
    if (depth >= best_depth) best = k, best_depth = depth;
  }
  int frame = m.findFrame(m.link_name[best]);
  double farthest = 0.0;
  for (size_t f = 0; f < m.frame_name.size(); ++f)
    if (m.frame_link[f] == best && m.frame_pose[f].p.norm() > farthest + 1e-12)
      farthest = m.frame_pose[f].p.norm(), frame = static_cast<int>(f);
  return frame;
}

/// The world axis (direction, point) of coordinate i's tree joint at the poses in data; a zero
/// direction for a slider or a cut joint.
void jointAxis(const Model& m, const Data& data, int i, Vec3& w, Vec3& point) {
  w.setZero();
  point.setZero();
  const int k = m.q_link[i];
  if (k < 0) return;
  const Vec6 xi = Ad(data.link_pose[k], m.link_S[k]);
  w = xi.head<3>();
  if (w.norm() < 1e-12) {
    w.setZero();
    point = data.link_pose[k].p;
    return;
  }
  point = w.cross(Vec3(xi.tail<3>())) / w.squaredNorm();  // v = −ω × r  ⇒  r = ω × v / |ω|²
  w.normalize();
}

enum class Outcome { Valid, Open, Limits, Failed };

/// What each thread owns: scratch for the stepped model, forward dynamics for the holding
/// torques, and a plant of its own (Plant holds references into itself: never copied).
struct Worker {
  Worker(const Model& rigid, const Model& stepped, const Model& determined, const PlantSpec& spec, int payload)
      : data(stepped), fd(determined), plant(rigid, spec) {
    fd.payload = payload;
    plant.dynamics.payload = payload;
  }
  Data data;
  ForwardDynamics fd;
  Plant plant;
};

}  // namespace

std::vector<int> defaultFrequencyMapJoints(const Model& m) {
  std::vector<int> driven;
  for (int i = 0; i < m.nq; ++i)
    if (drivenMain(m, i)) driven.push_back(i);
  if (driven.size() < 2)
    throw std::invalid_argument("frequency map: the model has " + std::to_string(driven.size()) +
                                " driven main joint(s); two are stepped");
  if (driven.size() == 2) return driven;
  return {driven[1], driven[2]};
}

VecX holdingTorques(const Model& model, const VecX& q, int payload) {
  const Model determined = withDeterminingCoordinates(model);
  ForwardDynamics fd(determined);
  fd.payload = payload;
  VecX qq = q, qd = VecX::Zero(model.nq), qdd(model.nq);
  fd.closeLoops(qq, qd);
  fd.accelerations(qq, qd, VecX::Zero(determined.independent.size()), nullptr, qdd);
  return fd.reducedBias().head(model.independent.size());  // M_r q̈_u = τ_u − h_r = 0 at rest
}

std::vector<int> mainJointOfModes(Plant& plant, const ModalAnalysis& modes, const VecX& q, const VecX& tau, int count) {
  const int n = count < 0 ? static_cast<int>(modes.modes.size()) : std::min<int>(count, modes.modes.size());
  std::vector<int> joint(n, -1);
  if (n == 0) return joint;
  VecX qq = q, qd = VecX::Zero(plant.model.nq), ydd;
  plant.accelerations(plant.stateOf(q), VecX::Zero(plant.ny()), tau, qq, qd, ydd);
  const MatX& G = plant.dynamics.gamma_full;  // Γ̃ at q: q̇ = Γ̃ q̇_u
  for (int k = 0; k < n; ++k) {
    double most = 1e-12;
    for (int i = 0; i < plant.model.nq; ++i) {
      if (plant.model.q_role[i] != Role::Main) continue;
      double d = 0.0;  // δq_i = Σ_f Γ̃_i,f φ_f over the free link-side coordinates
      for (size_t f = 0; f < modes.free.size(); ++f)
        if (modes.free[f] < plant.nu) d += G(i, modes.free[f]) * modes.modes[k].shape[f];
      if (std::abs(d) > most) most = std::abs(d), joint[k] = i;
    }
  }
  return joint;
}

FrequencyMap frequencyMap(const Model& rigid, const PlantSpec& spec, const FrequencyMapOptions& o) {
  const auto start = std::chrono::steady_clock::now();
  FrequencyMap map;
  const Model stepped = steppedModel(rigid);
  // ---- inputs
  if (o.grid < 2) throw std::invalid_argument("frequency map: the grid needs at least 2 poses per joint, got " + std::to_string(o.grid));
  const std::vector<int> joints = o.joints.empty() ? defaultFrequencyMapJoints(rigid) : o.joints;
  if (joints.size() != 2) throw std::invalid_argument("frequency map: two joints are stepped, got " + std::to_string(joints.size()));
  std::string driven_names;
  for (int i : stepped.independent)
    if (drivenMain(rigid, i)) driven_names += (driven_names.empty() ? "" : ", ") + rigid.q_name[i];
  for (int c = 0; c < 2; ++c) {
    const int i = joints[c];
    if (i < 0 || i >= rigid.nq) throw std::invalid_argument("frequency map: no coordinate " + std::to_string(i));
    if (std::find(stepped.independent.begin(), stepped.independent.end(), i) == stepped.independent.end() || !drivenMain(rigid, i))
      throw std::invalid_argument("frequency map: '" + rigid.q_name[i] + "' is not a driven main joint (those are: " +
                                  driven_names + ")");
    map.joints[c] = i;
    map.joint_names[c] = rigid.q_name[i];
  }
  if (joints[0] == joints[1]) throw std::invalid_argument("frequency map: '" + rigid.q_name[joints[0]] + "' is stepped twice");
  if (o.payload < -1 || o.payload >= static_cast<int>(rigid.payloads.size()))
    throw std::invalid_argument("frequency map: no payload " + std::to_string(o.payload));
  map.frame_index = o.frame >= 0 ? o.frame : defaultFrame(rigid);
  if (map.frame_index < 0 || map.frame_index >= static_cast<int>(rigid.frame_name.size()))
    throw std::invalid_argument("frequency map: no frame " + std::to_string(o.frame));
  map.frame = rigid.frame_name[map.frame_index];
  if (o.pose.size() != 0 && o.pose.size() != rigid.nq)
    throw std::invalid_argument("frequency map: the pose has " + std::to_string(o.pose.size()) + " coordinates; the model " +
                                std::to_string(rigid.nq));
  const VecX q_base = o.pose.size() == rigid.nq ? o.pose : rigid.q_init;
  {
    const Plant plant(rigid, spec);
    std::vector<bool> held(plant.ny(), false);
    for (int a : plant.actuator) held[a] = true;
    if (std::count(held.begin(), held.end(), false) == 0)
      throw std::invalid_argument("frequency map: the plant is rigid with its motors held, so it has no modes to map");
  }
  map.grid = o.grid;
  for (int c = 0; c < 2; ++c) {
    const int i = map.joints[c];
    double lo = rigid.q_lower[i], hi = rigid.q_upper[i];
    if (!(std::isfinite(lo) && std::isfinite(hi) && hi > lo)) {
      if (rigid.q_type[i] == JointType::Prismatic)
        throw std::invalid_argument("frequency map: prismatic joint '" + rigid.q_name[i] + "' has no finite limits to step within");
      lo = -M_PI, hi = M_PI;
    }
    for (int k = 0; k < o.grid; ++k) map.values[c].push_back(lo + (hi - lo) * k / (o.grid - 1));
  }

  // ---- the section: e the base axis (up), u ⟂ e and the first stepped joint's axis
  {
    Data data(rigid);
    forwardKinematics(rigid, data, q_base);
    const Vec3 p0 = framePose(rigid, data, map.frame_index).p;
    int first = -1;
    for (int k = rigid.frame_link[map.frame_index]; k > 0; k = rigid.link_parent[k])
      if (rigid.link_q[k] >= 0) first = rigid.link_q[k];
    Vec3 e = Vec3::Zero(), a = Vec3::Zero(), n, np;
    if (first >= 0) jointAxis(rigid, data, first, e, a);
    const Vec3 up = rigid.gravity.norm() > 0.0 ? Vec3(-rigid.gravity.normalized()) : Vec3::UnitZ();
    if (e.norm() == 0.0) e = up, a.setZero();
    if (e.dot(up) < 0.0) e = -e;
    jointAxis(rigid, data, map.joints[0], n, np);
    Vec3 u = n.cross(e);
    if (u.norm() < 1e-6) {
      u = (p0 - a) - (p0 - a).dot(e) * e;  // the point's own direction from the axis
      if (u.norm() < 1e-9) u = e.unitOrthogonal();
    }
    u.normalize();
    if ((p0 - a).dot(u) < 0.0) u = -u;
    map.axis = e;
    map.axis_point = a;
    map.radial_direction = u;
  }

  // ---- the poses, on worker threads (each closed from q_base on its own: the same map on any number of threads)
  const int npose = o.grid * o.grid;
  map.poses.resize(npose);
  std::vector<Outcome> outcome(npose, Outcome::Failed);
  std::vector<std::string> message(npose);
  std::vector<std::vector<std::string>> names(npose);
  int threads = o.threads > 0 ? o.threads : static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
  threads = std::clamp(threads, 1, npose);
  map.threads = threads;
  const Model determined = withDeterminingCoordinates(rigid);
  const int na = static_cast<int>(rigid.independent.size());
  std::atomic<int> next{0};
  std::vector<std::exception_ptr> errors(threads);
  auto work = [&](int t) {
    try {
      Worker w(rigid, stepped, determined, spec, o.payload);
      VecX q(rigid.nq), qd = VecX::Zero(rigid.nq), qdd(rigid.nq);
      const VecX zero_tau = VecX::Zero(determined.independent.size());
      for (int p; (p = next.fetch_add(1)) < npose;) {
        FrequencyMapPose& pose = map.poses[p];
        pose.q[0] = map.values[0][p / o.grid];
        pose.q[1] = map.values[1][p % o.grid];
        try {
          // Continuation from the assembly pose in steps of at most 0.2 rad (0.05 m), the
          // dependent coordinates solved at each.
          q = q_base;
          double steps = 1.0;
          for (int c = 0; c < 2; ++c) {
            const int i = map.joints[c];
            const double reach = std::abs(pose.q[c] - q_base[i]) / (rigid.q_type[i] == JointType::Prismatic ? 0.05 : 0.2);
            steps = std::max(steps, std::ceil(reach));
          }
          bool closed = true;
          const int n = stepped.nc > 0 ? static_cast<int>(steps) : 1;
          for (int s = 1; s <= n && closed; ++s) {
            for (int c = 0; c < 2; ++c) {
              const int i = map.joints[c];
              q[i] = q_base[i] + (pose.q[c] - q_base[i]) * s / n;
            }
            if (stepped.nc > 0) closed = solveLoops(stepped, w.data, q).converged;
          }
          if (!closed) {
            outcome[p] = Outcome::Open;
            continue;
          }
          bool within = true;
          for (int i : stepped.dependent)
            if ((std::isfinite(rigid.q_lower[i]) && q[i] < rigid.q_lower[i] - 1e-9) ||
                (std::isfinite(rigid.q_upper[i]) && q[i] > rigid.q_upper[i] + 1e-9))
              within = false;
          if (!within) {
            outcome[p] = Outcome::Limits;
            continue;
          }
          pose.q_all = q;
          forwardKinematics(stepped, w.data, q);
          pose.point = framePose(stepped, w.data, map.frame_index).p;
          pose.radial = (pose.point - map.axis_point).dot(map.radial_direction);
          pose.height = pose.point.dot(map.axis);
          // τ_u = h_r(q, 0): the actuators hold the pose at rest.
          VecX qq = q;
          qd.setZero();
          w.fd.closeLoops(qq, qd);
          w.fd.accelerations(qq, qd, zero_tau, nullptr, qdd);
          const VecX hold = w.fd.reducedBias().head(na);
          const ModalAnalysis modes = modalAnalysis(w.plant, q, hold);
          if (modes.modes.empty()) throw std::runtime_error("no modes");
          const Mode& first = modes.modes.front();
          pose.frequency = first.frequency;
          pose.damping_ratio = first.damping_ratio;
          Eigen::Index at = 0;
          first.shape.cwiseAbs().maxCoeff(&at);
          pose.dominant = static_cast<int>(at);
          pose.joint = mainJointOfModes(w.plant, modes, q, hold, 1).front();
          pose.valid = true;
          names[p] = modes.coordinates;
          outcome[p] = Outcome::Valid;
        } catch (const std::exception& e) {
          outcome[p] = Outcome::Failed;
          message[p] = e.what();
          pose.q_all.resize(0);
        }
      }
    } catch (...) {
      errors[t] = std::current_exception();
    }
  };
  std::vector<std::thread> pool;
  for (int t = 1; t < threads; ++t) pool.emplace_back(work, t);
  work(0);
  for (std::thread& t : pool) t.join();
  for (const std::exception_ptr& e : errors)
    if (e) std::rethrow_exception(e);

  // ---- counts, in pose order
  for (int p = 0; p < npose; ++p) {
    switch (outcome[p]) {
      case Outcome::Valid: {
        ++map.valid;
        if (map.coordinates.empty()) map.coordinates = names[p];
        const double f = map.poses[p].frequency;
        if (map.lowest < 0 || f < map.poses[map.lowest].frequency) map.lowest = p;
        if (map.highest < 0 || f > map.poses[map.highest].frequency) map.highest = p;
        break;
      }
      case Outcome::Open: ++map.open_loops; break;
      case Outcome::Limits: ++map.outside_limits; break;
      case Outcome::Failed:
        ++map.failed;
        if (map.failure.empty()) map.failure = message[p];
        break;
    }
  }
  map.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  if (map.valid == 0)
    throw std::runtime_error("frequency map: no pose of the grid could be analysed (" + std::to_string(map.open_loops) +
                             " with the loops open, " + std::to_string(map.outside_limits) + " past a limit, " +
                             std::to_string(map.failed) + " failed" + (map.failure.empty() ? "" : ": " + map.failure) + ")");
  return map;
}

}  // namespace rs
