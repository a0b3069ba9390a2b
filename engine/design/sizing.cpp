// Actuator sizing: closed forms, bearings, duty cycles, the evaluation of motor–reducer pairs on
// an axis, and the sizing loop with its mass feedback (see sizing.hpp).
//
// [SECTION] closed forms
// [SECTION] bearings
// [SECTION] duty cycles
// [SECTION] margins
// [SECTION] sampling the task set
// [SECTION] evaluating an axis
// [SECTION] the sizing loop
#include "engine/design/sizing.hpp"

#include "engine/design/mesh_loads.hpp"
#include "engine/model/yaml_util.hpp"
#include "engine/solve/dynamics.hpp"
#include "engine/solve/forces.hpp"
#include "engine/solve/rnea.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <fstream>
#include <limits>
#include <map>
#include <numbers>
#include <optional>
#include <sstream>
#include <atomic>
#include <exception>
#include <functional>
#include <mutex>
#include <stdexcept>
#include <thread>

namespace rs {

namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

/// sgn(x), smoothed as tanh(x/w) when w > 0 (sgn(0) = 0).
double smoothSign(double x, double w) {
  if (w > 0.0) return std::tanh(x / w);
  return x > 0.0 ? 1.0 : x < 0.0 ? -1.0 : 0.0;
}

}  // namespace

// ---------------------------------------------------------------------------------------------
// [SECTION] closed forms
// ---------------------------------------------------------------------------------------------

DriveTrain driveTrainOf(const ServoMotor* motor, const Reducer* reducer, double prestage) {
  DriveTrain d;
  const double Np = prestage > 0.0 ? prestage : 1.0;
  d.reducer_ratio = reducer ? reducer->ratio : 1.0;
  d.ratio = Np * d.reducer_ratio;  // N = N_p N_r
  if (reducer) {
    d.efficiency = reducer->efficiency > 0.0 ? reducer->efficiency : 1.0;
    d.reverse_efficiency = reducer->reverse_efficiency > 0.0 ? reducer->reverse_efficiency : d.efficiency;
    d.reducer_inertia = reducer->input_inertia;
    d.no_load_torque = reducer->no_load_torque;
  }
  if (motor) d.motor_inertia = motor->rotor_inertia;
  return d;
}

double motorTorque(const DriveTrain& d, double T_l, double qd, double qdd) {
  const double N = d.ratio;
  const double Np = d.reducer_ratio > 0.0 ? N / d.reducer_ratio : 1.0;
  const double omega_m = N * qd;
  // Power flow: the motor drives the load when T_l q̇ ≥ 0, the load drives back otherwise.
  const double transmitted = T_l * qd >= 0.0 ? T_l / (N * d.efficiency) : T_l * d.reverse_efficiency / N;
  // Rotating parts: J_m at ω_m, J_r at N_r q̇ seen through the pre-stage: (J_m + J_r/N_p²) N q̈.
  const double inertial = (d.motor_inertia + d.reducer_inertia / (Np * Np)) * N * qdd;
  // Losses: the reducer's no-load torque at its input (through the pre-stage), motor friction.
  const double losses = d.no_load_torque * smoothSign(qd, d.smoothing_speed / N) / Np + d.viscous * omega_m +
                        d.coulomb * smoothSign(omega_m, d.smoothing_speed);
  return transmitted + inertial + losses;
}

double envelopeTorque(const std::vector<TorqueSpeedPoint>& env, double speed, double max_speed, double fallback) {
  if (env.empty()) return fallback;
  const double w = std::abs(speed);
  if (w <= env.front().speed) return env.front().torque;
  for (size_t i = 1; i < env.size(); ++i)
    if (w <= env[i].speed) {
      const double s = (w - env[i - 1].speed) / (env[i].speed - env[i - 1].speed);
      return env[i - 1].torque + s * (env[i].torque - env[i - 1].torque);
    }
  // Past the last point: down to zero at the maximum speed (nothing beyond it).
  const TorqueSpeedPoint& last = env.back();
  if (!(max_speed > last.speed) || w >= max_speed) return w <= last.speed ? last.torque : 0.0;
  return last.torque * (max_speed - w) / (max_speed - last.speed);
}

double lewisFormFactor(int teeth) {
  // Budynas & Nisbett, Shigley's Mechanical Engineering Design, Table 14–2: values of the Lewis
  // form factor Y for a normal pressure angle of 20°, full-depth teeth, diametral pitch of one
  // (σ = W_t/(F m Y) in SI, eq. 14–4b).
  static const std::array<std::pair<int, double>, 25> table = {{
      {12, 0.245}, {13, 0.261}, {14, 0.277}, {15, 0.290}, {16, 0.296}, {17, 0.303}, {18, 0.309},
      {19, 0.314}, {20, 0.322}, {21, 0.328}, {22, 0.331}, {24, 0.337}, {26, 0.346}, {28, 0.353},
      {30, 0.359}, {34, 0.371}, {38, 0.384}, {43, 0.397}, {50, 0.409}, {60, 0.422}, {75, 0.435},
      {100, 0.447}, {150, 0.460}, {300, 0.472}, {400, 0.480}}};
  if (teeth <= table.front().first) return table.front().second;
  if (teeth >= table.back().first) return table.back().second;
  for (size_t i = 1; i < table.size(); ++i)
    if (teeth <= table[i].first) {
      const double s = double(teeth - table[i - 1].first) / double(table[i].first - table[i - 1].first);
      return table[i - 1].second + s * (table[i].second - table[i - 1].second);
    }
  return table.back().second;
}

namespace {

/// Reducer figures from the cycle's sums: S3 = Σ |n| t |T|³, S1 = Σ |n| t over a cycle of `cycle` s.
ReducerLife lifeFromSums(const Reducer& r, double S3, double S1, double cycle, double peak_torque, double peak_speed) {
  ReducerLife L;
  L.peak_torque = peak_torque;
  L.average_torque = S1 > 0.0 ? std::cbrt(S3 / S1) : 0.0;                 // T_av = (Σ|n|t|T|³ / Σ|n|t)^(1/3)
  L.average_output_speed = cycle > 0.0 ? S1 / cycle : 0.0;                // n_o,av = Σ|n|t / Σt
  L.average_input_speed = r.ratio * L.average_output_speed;               // n_i,av = N_r n_o,av
  L.max_input_speed = r.ratio * peak_speed;
  // L = L_rated (T_rated/T_av)³ (n_rated/n_i,av)
  L.life_hours = L.average_torque > 0.0 && L.average_input_speed > 0.0
                     ? r.rated_life * std::pow(r.rated_torque / L.average_torque, 3) *
                           (r.rated_input_speed / L.average_input_speed)
                     : kInf;
  return L;
}

}  // namespace

ReducerLife reducerLife(const Reducer& reducer, const std::vector<LoadInterval>& cycle) {
  double S3 = 0.0, S1 = 0.0, total = 0.0, peak_t = 0.0, peak_n = 0.0;
  for (const LoadInterval& i : cycle) {
    S3 += std::abs(i.speed) * i.time * std::pow(std::abs(i.torque), 3);
    S1 += std::abs(i.speed) * i.time;
    total += i.time;
    peak_t = std::max(peak_t, std::abs(i.torque));
    peak_n = std::max(peak_n, std::abs(i.speed));
  }
  return lifeFromSums(reducer, S3, S1, total, peak_t, peak_n);
}

// ---------------------------------------------------------------------------------------------
// [SECTION] bearings
// ---------------------------------------------------------------------------------------------

BearingLoad bearingLoad(const Vec6& F, const Vec3& a) {
  BearingLoad b;
  const Vec3 m = F.head<3>(), f = F.tail<3>();
  b.axial = f.dot(a);                               // F_a = f·a
  b.radial = (f - b.axial * a).norm();              // F_r = |f − (f·a)a|
  b.torque = m.dot(a);
  b.moment = (m - b.torque * a).norm();             // M = |m − (m·a)a|
  return b;
}

double bearingEquivalentLoad(const BearingLoad& l, double dp) {
  const double Fr = l.radial + (dp > 0.0 ? 2.0 * l.moment / dp : 0.0);  // F_r + 2M/d_p
  const double Fa = std::abs(l.axial);
  // IKO crossed roller bearings, Table 5: X = 1, Y = 0.45 for F_a/(F_r + 2M/d_p) ≤ 1.5, else X = Y = 0.67.
  if (Fa <= 1.5 * Fr) return Fr + 0.45 * Fa;
  return 0.67 * Fr + 0.67 * Fa;
}

double bearingStaticLoad(const BearingLoad& l, double dp) {
  return l.radial + (dp > 0.0 ? 2.0 * l.moment / dp : 0.0) + 0.44 * std::abs(l.axial);  // P₀ = F_r + 2M/d_p + 0.44 F_a
}

// ---------------------------------------------------------------------------------------------
// [SECTION] duty cycles
// ---------------------------------------------------------------------------------------------

DutyCycle loadDutyCycle(const std::string& path) {
  using yamlutil::MapView;
  using yamlutil::Reader;
  DutyCycle duty;
  duty.file = path;
  std::vector<Diagnostic> errors;
  SourceMark file_mark;
  file_mark.file = path;
  std::ifstream in(path, std::ios::binary);
  if (!in) throw SceneError({{file_mark, "", "cannot open duty cycle file '" + path + "'"}});
  std::stringstream text;
  text << in.rdbuf();
  YAML::Node root;
  try {
    root = YAML::Load(text.str());
  } catch (const YAML::ParserException& e) {
    file_mark.line = e.mark.line + 1;
    file_mark.column = e.mark.column + 1;
    throw SceneError({{file_mark, "", "malformed YAML: " + e.msg}});
  } catch (const YAML::Exception& e) {
    throw SceneError({{file_mark, "", std::string("malformed YAML: ") + e.what()}});
  }
  Reader r(path, errors);
  const std::string element = "duty cycle";
  MapView v(r, root, {"cycle", "required_life_h"}, "duty cycle file", element);
  if (v.ok()) {
    if (const YAML::Node* n = v.find("required_life_h"))
      if (auto x = r.number(*n, "required_life_h", element)) {
        if (!(*x > 0.0)) r.error(*n, element, "required_life_h must be positive");
        else duty.required_life = *x;
      }
    const YAML::Node* list = v.find("cycle");
    if (!list) {
      r.error(root, element, "a duty cycle needs `cycle:`, a list of {motion, repetitions, dwell}");
    } else if (!list->IsSequence() || list->size() == 0) {
      r.error(*list, element, "cycle must be a non-empty list of {motion, repetitions, dwell}");
    } else {
      for (size_t i = 0; i < list->size(); ++i) {
        const YAML::Node& node = (*list)[i];
        MapView e(r, node, {"motion", "repetitions", "dwell"}, "cycle entry", element);
        if (!e.ok()) continue;
        DutyEntry d;
        d.mark = r.mark(node);
        const std::string el = "cycle entry " + std::to_string(i + 1);
        if (const YAML::Node* n = e.find("motion")) {
          if (auto s = r.string(*n, "motion", el)) d.motion = *s;
        } else {
          r.error(node, el, "a cycle entry names its `motion` (one the scene names)");
        }
        if (const YAML::Node* n = e.find("repetitions"))
          if (auto x = r.number(*n, "repetitions", el)) {
            if (!(*x >= 1.0) || *x != std::floor(*x) || *x > 1e9)
              r.error(*n, el, "repetitions must be a whole number ≥ 1, got " + yamlutil::formatNumber(*x));
            else
              d.repetitions = static_cast<int>(*x);
          }
        if (const YAML::Node* n = e.find("dwell"))
          if (auto x = r.number(*n, "dwell", el)) {
            if (!(*x >= 0.0) || *x > 1e9) r.error(*n, el, "dwell must be a time ≥ 0 s, got " + yamlutil::formatNumber(*x));
            else d.dwell = *x;
          }
        duty.entries.push_back(d);
      }
    }
  }
  if (!errors.empty()) throw SceneError(errors);
  return duty;
}

// ---------------------------------------------------------------------------------------------
// [SECTION] margins
// ---------------------------------------------------------------------------------------------

double Margin::margin() const {
  if (minimum) return limit > 0.0 ? (std::isinf(value) ? kInf : value / limit - 1.0) : kInf;
  if (!(value > 0.0)) return kInf;
  return std::isinf(limit) ? kInf : limit / value - 1.0;
}

namespace {

std::string shortNumber(double x) {
  std::ostringstream s;
  s.precision(4);
  s << x;
  return s.str();
}

/// "motor RMS torque 12.3 N·m > 10 N·m" for a failing margin.
std::string failText(const Margin& m) {
  return m.quantity + " " + shortNumber(m.value) + " " + m.unit + (m.minimum ? " < " : " > ") + shortNumber(m.limit) +
         " " + m.unit;
}

// ---------------------------------------------------------------------------------------------
// [SECTION] sampling the task set
// ---------------------------------------------------------------------------------------------

/// Runs fn(i) for every i in [0, n) on up to `threads` threads, the calling one among them; the
/// first exception thrown is rethrown once all have stopped.
void parallelFor(size_t n, int threads, const std::function<void(size_t)>& fn) {
  const int t = static_cast<int>(std::min<size_t>(n, static_cast<size_t>(std::max(1, threads))));
  if (t <= 1) {
    for (size_t i = 0; i < n; ++i) fn(i);
    return;
  }
  std::atomic<size_t> next{0};
  std::exception_ptr error;
  std::mutex error_mutex;
  auto work = [&] {
    for (size_t i; (i = next++) < n;) {
      try {
        fn(i);
      } catch (...) {
        const std::lock_guard<std::mutex> lock(error_mutex);
        if (!error) error = std::current_exception();
      }
    }
  };
  std::vector<std::thread> pool;
  for (int k = 1; k < t; ++k) pool.emplace_back(work);
  work();
  for (std::thread& th : pool) th.join();
  if (error) std::rethrow_exception(error);
}

/// One axis's joint-side samples over the whole task set, weighted for cycle integrals.
struct AxisLoad {
  std::vector<double> Tl, qd, qdd, w;   // per sample; w = n_i × the trapezoid weight [s]
  std::vector<size_t> task_end;         // one past the last sample of each task
  std::vector<double> dwell_time;       // n_i d_i per task [s]
  std::vector<double> hold_torque;      // T_l at the task's last sample (held during the dwell)
  double S3 = 0.0, S1 = 0.0;            // Σ w |q̇| |T_l|³, Σ w |q̇|
  double peak_torque = 0.0, peak_speed = 0.0;
  double mean_Tl2 = 0.0, mean_qdd2 = 0.0;  // cycle means of T_l² (dwell included) and q̈²
  double load_inertia_sum = 0.0, load_inertia_time = 0.0;
  std::vector<std::vector<BearingLoad>> bearing;  // per task, per sample
  std::vector<std::vector<double>> t;             // per task, sample times
  std::vector<std::vector<double>> q;             // per task, joint positions
  bool has_bearing = false;
};

/// A point mass m at p (link frame) added to link k of a model (negative m removes one).
void addPointMass(Model& model, int k, const Vec3& p, double m) {
  if (k <= 0 || m == 0.0) return;
  RigidInertia b;
  b.mass = m;
  b.com = p;
  const Mat6 J = spatialInertia(b);
  model.link_inertia[k] += J;
  model.link_mass[k] += m;
  model.link_joint_frame[k].inertia += transformInertia(model.link_joint_frame[k].X.inverse(), J);
}

int linkByName(const Model& m, const std::string& name) {
  for (int k = 0; k < m.nlinks; ++k)
    if (m.link_name[k] == name) return k;
  return -1;
}

/// The model sizing runs on: the scene's rotor spin left out (the candidate motor's enters the
/// closed form instead), the rotor bodies massless, the chosen components' extra mass added.
Model preparedModel(const Model& source, const std::vector<SizingAxis>& axes, const std::vector<double>& extra_mass) {
  Model m = source;
  m.armature.resize(0, 0);
  m.reflected_rotors.clear();
  // The train's losses and the motors' friction are the candidates' (closed form), not the scene's.
  if (m.q_efficiency.size() > 0) m.q_efficiency.setOnes();
  if (m.q_reverse_efficiency.size() > 0) m.q_reverse_efficiency.setOnes();
  m.reflected_friction.clear();
  for (MotorRotor& r : m.motors) r.friction = Friction{};
  for (GearLoop& gl : m.gear_loops) gl.efficiency = gl.reverse_efficiency = 1.0;
  for (size_t a = 0; a < axes.size(); ++a) {
    if (!axes[a].rotor_link.empty()) {
      const int k = linkByName(m, axes[a].rotor_link);
      if (k > 0) {
        m.link_inertia[k].setZero();
        m.link_mass[k] = 0.0;
        m.link_joint_frame[k].inertia.setZero();
      }
    }
    if (a < extra_mass.size()) addPointMass(m, linkByName(m, axes[a].mount_link), axes[a].mount_point, extra_mass[a]);
  }
  return m;
}

/// Evenly spaced sample times over a motion, about `step` apart (at least 2).
std::vector<double> sampleTimes(const Motion& motion, double step) {
  const int n = std::max(2, static_cast<int>(std::ceil(motion.duration() / std::max(step, 1e-6) - 1e-9)) + 1);
  std::vector<double> t(n);
  for (int k = 0; k < n; ++k) t[k] = motion.start_time() + motion.duration() * k / (n - 1);
  return t;
}

/// Runs every task and fills one AxisLoad per axis (and the mesh loads when asked).
std::vector<AxisLoad> sampleTasks(const std::vector<SizingTask>& tasks, const std::vector<SizingAxis>& axes,
                                  const std::vector<double>& extra_mass, const SizingOptions& o, double& cycle_time,
                                  std::vector<MeshLoad>* meshes) {
  // Each task on its own (threads share nothing but the models read), merged in task order.
  std::vector<std::vector<AxisLoad>> parts(tasks.size(), std::vector<AxisLoad>(axes.size()));
  std::vector<MeshLoadAccumulator> mesh_parts(tasks.size());
  const int threads = o.threads > 0 ? o.threads : static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
  parallelFor(tasks.size(), threads, [&](size_t task_index) {
    const SizingTask& task = tasks[task_index];
    std::vector<AxisLoad>& loads = parts[task_index];
    MeshLoadAccumulator& mesh_acc = mesh_parts[task_index];
    if (!task.model) throw std::runtime_error("sizing: task '" + task.name + "' has no model");
    const Model model = preparedModel(*task.model, axes, extra_mass);
    const bool separate_tree = task.tree_model && task.tree_model != task.model;
    const Model tree = separate_tree ? preparedModel(*task.tree_model, axes, extra_mass) : Model();
    const Model& tm = separate_tree ? tree : model;
    Model tm_zero_g = tm;  // for the mass-matrix diagonal: no gravity, at rest
    tm_zero_g.gravity.setZero();
    const std::vector<double> times = sampleTimes(task.motion, o.sample_step);
    const double dt = times.size() > 1 ? times[1] - times[0] : 0.0;
    const double n = task.repetitions;

    DynamicsRequest request;
    request.gear_forces = meshes && o.gear_meshes && model.ngear > 0;
    DynamicsSampler sampler(model, task.motion, request);
    std::optional<DynamicsSampler> tree_sampler;
    if (separate_tree) tree_sampler.emplace(tm, task.motion);
    // Joint wrenches and M_ii come from a tree's RNEA: with loops everywhere, no bearing loads.
    const bool tree_ok = tm.nc == 0;
    Data tdata(tm), zdata(tm_zero_g);
    std::vector<Vec6> f_ext(tm.nlinks, Vec6::Zero());
    VecX q_force = VecX::Zero(tm.nq), zero = VecX::Zero(tm.nq), unit = VecX::Zero(tm.nq);
    // Per axis: coordinate and column in the sampler's main joints, the tree coordinate and link.
    struct Where {
      int col = -1, tq = -1, tlink = -1;
      SE3 port;
    };
    std::vector<Where> where(axes.size());
    for (size_t a = 0; a < axes.size(); ++a) {
      const int i = model.findCoordinate(axes[a].joint);
      const auto it = std::find(sampler.main_driven.begin(), sampler.main_driven.end(), i);
      if (i < 0 || it == sampler.main_driven.end())
        throw std::runtime_error("sizing: joint '" + axes[a].joint + "' is not a driven main joint of the model");
      where[a].col = static_cast<int>(it - sampler.main_driven.begin());
      where[a].tq = tm.findCoordinate(axes[a].joint);
      where[a].tq = tree_ok ? where[a].tq : -1;
      where[a].tlink = axes[a].bearing_link.empty() || !tree_ok ? -1 : linkByName(tm, axes[a].bearing_link);
      if (where[a].tlink > 0) where[a].port = tm.link_joint_frame[where[a].tlink].X.inverseTimes(axes[a].bearing_port);
      loads[a].bearing.emplace_back();
      loads[a].t.emplace_back();
      loads[a].q.emplace_back();
    }
    for (size_t k = 0; k < times.size(); ++k) {
      const double t = times[k];
      sampler.sample(t);
      const DynamicsSampler& ts = tree_sampler ? (tree_sampler->sample(t), *tree_sampler) : sampler;
      // The tree's joint wrenches (RNEA's backward pass) and, per axis, M_ii(q).
      std::fill(f_ext.begin(), f_ext.end(), Vec6::Zero());
      q_force.setZero();
      tdata.payload = zdata.payload = ts.payload;  // what the motion carries now
      if (tree_ok) {
        if (!tm.springs.empty()) springDamperForces(tm, tdata, ts.q, ts.qd, f_ext, q_force);
        rnea(tm, tdata, ts.q, ts.qd, ts.qdd, tm.springs.empty() ? nullptr : &f_ext);
      }
      const double w = n * dt * ((k == 0 || k + 1 == times.size()) ? 0.5 : 1.0);  // trapezoid, n_i times
      if (sampler.has_gear_forces) mesh_acc.add(model, sampler.gear_forces, w);
      for (size_t a = 0; a < axes.size(); ++a) {
        AxisLoad& L = loads[a];
        const int i = sampler.main_driven[where[a].col];
        L.Tl.push_back(sampler.tau_main[where[a].col]);
        L.qd.push_back(sampler.qd[i]);
        L.qdd.push_back(sampler.qdd[i]);
        L.w.push_back(w);
        L.t.back().push_back(t);
        L.q.back().push_back(sampler.q[i]);
        if (where[a].tlink > 0) {
          L.has_bearing = true;
          L.bearing.back().push_back(bearingLoad(dAd(where[a].port, tdata.body_wrench[where[a].tlink]), axes[a].bearing_axis));
        }
        if (where[a].tq >= 0) {
          unit.setZero();
          unit[where[a].tq] = 1.0;
          rnea(tm_zero_g, zdata, ts.q, zero, unit);  // τ = M(q) e_i: its i-th entry is M_ii
          L.load_inertia_sum += w * zdata.tau[where[a].tq];
          L.load_inertia_time += w;
        }
      }
    }
    for (size_t a = 0; a < axes.size(); ++a) {
      loads[a].task_end.push_back(loads[a].Tl.size());
      loads[a].dwell_time.push_back(n * task.dwell);
      loads[a].hold_torque.push_back(loads[a].Tl.back());
    }
  });
  std::vector<AxisLoad> loads(axes.size());
  cycle_time = 0.0;
  MeshLoadAccumulator mesh_acc;
  for (size_t i = 0; i < tasks.size(); ++i) {
    cycle_time += tasks[i].repetitions * (tasks[i].motion.duration() + tasks[i].dwell);
    mesh_acc.merge(mesh_parts[i]);
    for (size_t a = 0; a < axes.size(); ++a) {
      AxisLoad& L = loads[a];
      AxisLoad& P = parts[i][a];
      for (std::vector<double>* v : {&L.Tl, &L.qd, &L.qdd, &L.w}) v->reserve(v->size() + P.Tl.size());
      L.Tl.insert(L.Tl.end(), P.Tl.begin(), P.Tl.end());
      L.qd.insert(L.qd.end(), P.qd.begin(), P.qd.end());
      L.qdd.insert(L.qdd.end(), P.qdd.begin(), P.qdd.end());
      L.w.insert(L.w.end(), P.w.begin(), P.w.end());
      L.task_end.push_back(L.Tl.size());
      L.dwell_time.push_back(P.dwell_time.front());
      L.hold_torque.push_back(P.hold_torque.front());
      L.bearing.push_back(std::move(P.bearing.front()));
      L.t.push_back(std::move(P.t.front()));
      L.q.push_back(std::move(P.q.front()));
      L.has_bearing = L.has_bearing || P.has_bearing;
      L.load_inertia_sum += P.load_inertia_sum;
      L.load_inertia_time += P.load_inertia_time;
    }
  }
  // Cycle sums per axis.
  for (AxisLoad& L : loads) {
    double Tl2 = 0.0, qdd2 = 0.0;
    for (size_t k = 0; k < L.Tl.size(); ++k) {
      const double aT = std::abs(L.Tl[k]), aw = std::abs(L.qd[k]);
      L.S3 += L.w[k] * aw * aT * aT * aT;
      L.S1 += L.w[k] * aw;
      L.peak_torque = std::max(L.peak_torque, aT);
      L.peak_speed = std::max(L.peak_speed, aw);
      Tl2 += L.w[k] * L.Tl[k] * L.Tl[k];
      qdd2 += L.w[k] * L.qdd[k] * L.qdd[k];
    }
    for (size_t i = 0; i < L.dwell_time.size(); ++i) Tl2 += L.dwell_time[i] * L.hold_torque[i] * L.hold_torque[i];
    L.mean_Tl2 = cycle_time > 0.0 ? Tl2 / cycle_time : 0.0;
    L.mean_qdd2 = cycle_time > 0.0 ? qdd2 / cycle_time : 0.0;
  }
  if (meshes) *meshes = mesh_acc.results();
  return loads;
}

// ---------------------------------------------------------------------------------------------
// [SECTION] evaluating an axis
// ---------------------------------------------------------------------------------------------

/// The drive train of a pair on an axis: the catalogue's figures, the scene's motor friction.
DriveTrain axisTrain(const ServoMotor* motor, const Reducer* reducer, double prestage, const SizingAxis& axis) {
  DriveTrain d = driveTrainOf(motor, reducer, prestage);
  d.viscous = axis.motor_friction.viscous;
  d.coulomb = axis.motor_friction.coulomb;
  d.smoothing_speed = axis.motor_friction.smoothing;
  return d;
}

/// What one reducer (and ratio) makes of an axis's samples for every motor: the motor torque is
/// T_m = base + J_m a, with base = T_m at J_m = 0 and a = N q̈, so each motor costs one
/// multiply-add a sample.
struct ReducerSamples {
  DriveTrain train;                        // J_m = 0
  std::vector<double> base, accel, speed;  // per sample: T_m without J_m, N q̈, ω_m
  std::vector<double> hold;                // per task: the motor torque holding the last pose at rest
  double peak_speed = 0.0, rms_speed = 0.0;
  // Cycle sums, so that ∫T_m² = Sbb + 2 J_m Sba + J_m² Saa + H and ∫T_m ω = Sbw + J_m Saw.
  double Sbb = 0.0, Sba = 0.0, Saa = 0.0, Sbw = 0.0, Saw = 0.0, H = 0.0;
};

ReducerSamples reducerSamples(const DriveTrain& train, const AxisLoad& L, double cycle) {
  ReducerSamples rs;
  rs.train = train;
  rs.train.motor_inertia = 0.0;
  const size_t n = L.Tl.size();
  rs.base.resize(n);
  rs.accel.resize(n);
  rs.speed.resize(n);
  double w2 = 0.0;
  for (size_t k = 0; k < n; ++k) {
    rs.base[k] = motorTorque(rs.train, L.Tl[k], L.qd[k], L.qdd[k]);
    rs.accel[k] = train.ratio * L.qdd[k];
    rs.speed[k] = train.ratio * L.qd[k];
    w2 += L.w[k] * rs.speed[k] * rs.speed[k];
    rs.peak_speed = std::max(rs.peak_speed, std::abs(rs.speed[k]));
    rs.Sbb += L.w[k] * rs.base[k] * rs.base[k];
    rs.Sba += L.w[k] * rs.base[k] * rs.accel[k];
    rs.Saa += L.w[k] * rs.accel[k] * rs.accel[k];
    rs.Sbw += L.w[k] * rs.base[k] * rs.speed[k];
    rs.Saw += L.w[k] * rs.accel[k] * rs.speed[k];
  }
  for (double h : L.hold_torque) rs.hold.push_back(motorTorque(rs.train, h, 0.0, 0.0));  // at rest: no J_m term
  for (size_t i = 0; i < L.dwell_time.size(); ++i) rs.H += L.dwell_time[i] * rs.hold[i] * rs.hold[i];
  rs.rms_speed = cycle > 0.0 ? std::sqrt(w2 / cycle) : 0.0;
  return rs;
}

/// The least torque an envelope allows at any speed up to w_max (a piecewise-linear curve's
/// least value is at a breakpoint or an end).
double envelopeLowerBound(const std::vector<TorqueSpeedPoint>& env, double max_speed, double fallback, double w_max) {
  if (env.empty()) return fallback;
  double lb = envelopeTorque(env, w_max, max_speed, fallback);
  for (const TorqueSpeedPoint& p : env)
    if (p.speed <= w_max) lb = std::min(lb, p.torque);
  if (max_speed <= w_max) lb = 0.0;
  return lb;
}

/// Motor figures of a drive train on an axis over the cycle (no checks).
struct MotorFigures {
  double peak = 0, rms = 0, peak_speed = 0, rms_speed = 0, peak_power = 0, mean_power = 0;
  double worst_use = 0, worst_torque = 0, worst_limit = 0;  // against the peak envelope
  bool envelope_checked = true;  // false: the peak torque fails first, the envelope and peak power were not swept
};

MotorFigures motorFigures(const ReducerSamples& rs, const AxisLoad& L, double cycle, const ServoMotor* motor) {
  MotorFigures f;
  const double Jm = motor ? motor->rotor_inertia : 0.0;
  const double lb = motor ? envelopeLowerBound(motor->peak, motor->max_speed, motor->peak_torque, rs.peak_speed) : 0.0;
  // ∫T_m² dt and ∫T_m ω dt from the reducer's sums: T_m = base + J_m a.
  const double T2 = std::max(0.0, rs.Sbb + 2.0 * Jm * rs.Sba + Jm * Jm * rs.Saa + rs.H);
  const double P = rs.Sbw + Jm * rs.Saw;
  const size_t n = rs.base.size();
  // The peak first (a tight loop): a motor whose peak torque it passes fails on it, and the
  // samples need not be swept against its envelope.
  for (size_t k = 0; k < n; ++k) f.peak = std::max(f.peak, std::abs(rs.base[k] + Jm * rs.accel[k]));
  for (double hold : rs.hold) f.peak = std::max(f.peak, std::abs(hold));  // at rest, holding the last pose
  f.rms = cycle > 0.0 ? std::sqrt(T2 / cycle) : 0.0;             // T_rms = √(∫T_m² dt / T_c), dwell included
  f.peak_speed = rs.peak_speed;
  f.rms_speed = rs.rms_speed;
  f.mean_power = cycle > 0.0 ? P / cycle : 0.0;
  if (motor && f.peak > motor->peak_torque) {
    f.envelope_checked = false;
    return f;
  }
  for (size_t k = 0; k < n; ++k) {
    const double Tm = rs.base[k] + Jm * rs.accel[k];
    const double om = rs.speed[k];
    const double aT = std::abs(Tm);
    f.peak_power = std::max(f.peak_power, Tm * om);
    // Against the peak envelope: exactly where the sample could be the worst so far
    // (|T_m| / env(ω) ≤ |T_m| / lb, the envelope's least value up to the peak speed).
    if (motor && (lb <= 0.0 || aT > f.worst_use * lb)) {
      const double env = envelopeTorque(motor->peak, om, motor->max_speed, motor->peak_torque);
      const double use = env > 0.0 ? aT / env : kInf;
      if (use > f.worst_use) {
        f.worst_use = use;
        f.worst_torque = aT;
        f.worst_limit = env;
      }
    }
  }
  return f;
}

AxisEvaluation evaluate(const ServoMotor* motor, const Reducer* reducer, const ReducerSamples& rs, const AxisLoad& L,
                        double cycle, const SizingOptions& o) {
  AxisEvaluation e;
  e.motor = motor ? motor->id : "";
  e.reducer = reducer ? reducer->id : "";
  e.ratio = rs.train.ratio;
  const MotorFigures f = motorFigures(rs, L, cycle, motor);
  e.peak_torque = f.peak;
  e.rms_torque = f.rms;
  e.peak_speed = f.peak_speed;
  e.rms_speed = f.rms_speed;
  e.peak_power = f.peak_power;
  e.mean_power = f.mean_power;
  e.envelope_use = f.worst_use;
  if (motor) {
    e.margins.push_back({"motor peak torque", "N·m", f.peak, motor->peak_torque});
    if (!motor->peak.empty() && f.envelope_checked)
      e.margins.push_back({"motor torque at its speed, peak envelope", "N·m", f.worst_torque, f.worst_limit});
    e.margins.push_back({"motor RMS torque (thermal, dwell included)", "N·m", f.rms, motor->rated_torque});
    e.margins.push_back({"motor peak speed", "rad/s", f.peak_speed, motor->max_speed});
    e.mass += motor->mass;
    e.cost += motor->cost;
  }
  if (reducer) {
    e.reducer_life = lifeFromSums(*reducer, L.S3, L.S1, cycle, L.peak_torque, L.peak_speed);
    const ReducerLife& r = e.reducer_life;
    e.margins.push_back({"reducer peak torque (repeated peak)", "N·m", r.peak_torque, reducer->peak_torque});
    // The cube-mean torque against the catalogue's limit for it (strain-wave), else the rated torque.
    if (reducer->average_torque_limit > 0.0)
      e.margins.push_back({"reducer average torque (cube mean) vs its limit", "N·m", r.average_torque, reducer->average_torque_limit});
    else
      e.margins.push_back({"reducer average torque (cube mean) vs rated", "N·m", r.average_torque, reducer->rated_torque});
    e.margins.push_back({"reducer input speed", "rad/s", r.max_input_speed, reducer->max_input_speed});
    e.margins.push_back({"reducer life", "h", r.life_hours, o.required_life, true});
    e.mass += reducer->mass;
    e.cost += reducer->cost;
  }
  e.pass = true;
  for (const Margin& m : e.margins)
    if (!m.pass()) {
      e.pass = false;
      if (e.reason.empty()) e.reason = failText(m);
    }
  return e;
}

AxisEvaluation evaluate(const ServoMotor* motor, const Reducer* reducer, double prestage, const SizingAxis& axis,
                        const AxisLoad& L, double cycle, const SizingOptions& o) {
  return evaluate(motor, reducer, reducerSamples(axisTrain(motor, reducer, prestage, axis), L, cycle), L, cycle, o);
}

/// The lowest margin of an evaluation (how far it is from passing).
double worstMargin(const AxisEvaluation& e) {
  double w = kInf;
  for (const Margin& m : e.margins) w = std::min(w, m.margin());
  return w;
}

RatioSweep sweepRatio(const ServoMotor* motor, const Reducer* reducer, double prestage, const SizingAxis& axis,
                      const AxisLoad& L, double cycle, const SizingOptions& o) {
  RatioSweep s;
  const DriveTrain d = axisTrain(motor, reducer, prestage, axis);
  const double Np = d.reducer_ratio > 0.0 ? d.ratio / d.reducer_ratio : 1.0;
  const double J = d.motor_inertia + d.reducer_inertia / (Np * Np);
  s.load_inertia = L.load_inertia_time > 0.0 ? L.load_inertia_sum / L.load_inertia_time : 0.0;
  // N* = (⟨T_l²⟩ / (J² ⟨q̈²⟩))^(1/4): d/dN of ⟨(T_l/N + J N q̈)²⟩ = 0.
  s.optimal_ratio = J > 0.0 && L.mean_qdd2 > 0.0 ? std::pow(L.mean_Tl2 / (J * J * L.mean_qdd2), 0.25) : 0.0;
  s.inertia_matching_ratio = J > 0.0 && s.load_inertia > 0.0 ? std::sqrt(s.load_inertia / J) : 0.0;  // √(J_load/J_m)
  double lo = d.ratio, hi = d.ratio;
  for (double r : {s.optimal_ratio, s.inertia_matching_ratio})
    if (r > 0.0) lo = std::min(lo, r), hi = std::max(hi, r);
  lo /= 3.0;
  hi *= 3.0;
  const int n = std::max(2, o.sweep_points);
  double best = kInf;
  for (int i = 0; i < n; ++i) {
    const double N = lo * std::pow(hi / lo, double(i) / (n - 1));
    DriveTrain di = d;
    di.ratio = N;
    di.reducer_ratio = N / Np;  // the pre-stage kept, the reducer's ratio varied
    const MotorFigures f = motorFigures(reducerSamples(di, L, cycle), L, cycle, motor);  // J_m from the motor
    s.ratio.push_back(N);
    s.rms_torque.push_back(f.rms);
    s.peak_torque.push_back(f.peak);
    s.peak_speed.push_back(f.peak_speed);
    if (f.rms < best) best = f.rms, s.best_ratio = N;
  }
  return s;
}

BearingResult evaluateBearing(const Bearing& b, const AxisLoad& L, double cycle, const SizingOptions& o) {
  BearingResult r;
  r.bearing = b.id;
  double Sp = 0.0, Sw = 0.0, turns = 0.0;
  size_t k = 0;
  for (size_t task = 0; task < L.bearing.size(); ++task)
    for (const BearingLoad& l : L.bearing[task]) {
      r.peak_axial = std::max(r.peak_axial, std::abs(l.axial));
      r.peak_radial = std::max(r.peak_radial, l.radial);
      r.peak_moment = std::max(r.peak_moment, l.moment);
      const double P = bearingEquivalentLoad(l, b.pitch_diameter);
      const double aw = std::abs(L.qd[k]) * L.w[k];
      Sp += aw * std::pow(P, 10.0 / 3.0);
      Sw += aw;
      turns += aw;
      r.static_load = std::max(r.static_load, bearingStaticLoad(l, b.pitch_diameter));
      ++k;
    }
  // The dwell holds the last pose: no turning (no fatigue), but the static load counts (already in).
  r.equivalent_load = Sw > 0.0 ? std::pow(Sp / Sw, 0.3) : 0.0;  // P_m = (∫|ω|P^(10/3) / ∫|ω|)^(3/10)
  const double revs_per_hour = cycle > 0.0 ? turns / (2.0 * std::numbers::pi) / cycle * 3600.0 : 0.0;
  // L10 = (C/P)^(10/3) · 10⁶ revolutions (rollers), in hours at the cycle's mean speed.
  r.life_hours = r.equivalent_load > 0.0 && revs_per_hour > 0.0
                     ? std::pow(b.dynamic_load / r.equivalent_load, 10.0 / 3.0) * 1e6 / revs_per_hour
                     : kInf;
  r.static_safety = r.static_load > 0.0 ? b.static_load / r.static_load : kInf;
  r.margins.push_back({"bearing L10 life", "h", r.life_hours, o.required_life, true});
  r.margins.push_back({"bearing static equivalent load", "N", r.static_load, b.static_load});
  if (b.permissible_moment > 0.0)
    r.margins.push_back({"bearing tilting moment", "N·m", r.peak_moment, b.permissible_moment});
  if (!(b.pitch_diameter > 0.0))
    r.note = "no pitch diameter given: the tilting moment is checked against the permissible moment only";
  if (b.kind == BearingKind::AngularContactPair)
    r.note += std::string(r.note.empty() ? "" : "; ") + "an angular-contact pair rated with the cross-roller factors";
  r.pass = true;
  for (const Margin& m : r.margins) r.pass = r.pass && m.pass();
  return r;
}

BearingResult bearingFor(const SizingAxis& axis, const AxisLoad& L, double cycle, const Catalog& catalog,
                         const SizingOptions& o) {
  BearingResult out;
  if (!L.has_bearing) {
    out.note = "no bearing loads: the joint is not a tree joint of a loop-free model of the scene";
    return out;
  }
  auto keep = [&](BearingResult r) {
    r.t = L.t;
    r.loads = L.bearing;
    return r;
  };
  for (const Bearing& b : catalog.bearings)
    if (b.id == axis.bearing) return keep(evaluateBearing(b, L, cycle, o));
  // None named: the lightest passing one (by C when no mass is given).
  const Bearing* best = nullptr;
  BearingResult best_r;
  for (const Bearing& b : catalog.bearings) {
    BearingResult r = evaluateBearing(b, L, cycle, o);
    if (!r.pass) continue;
    const double size = b.mass > 0.0 ? b.mass : b.dynamic_load * 1e-6;
    const double best_size = best ? (best->mass > 0.0 ? best->mass : best->dynamic_load * 1e-6) : kInf;
    if (size < best_size) best = &b, best_r = r;
  }
  if (best) {
    best_r.note = (best_r.note.empty() ? "" : best_r.note + "; ") + std::string("the scene names none: the lightest passing");
    return keep(best_r);
  }
  // Peaks only.
  BearingResult r;
  r.note = catalog.bearings.empty() ? "the catalogue has no bearings" : "no catalogue bearing passes";
  for (size_t task = 0; task < L.bearing.size(); ++task)
    for (const BearingLoad& l : L.bearing[task]) {
      r.peak_axial = std::max(r.peak_axial, std::abs(l.axial));
      r.peak_radial = std::max(r.peak_radial, l.radial);
      r.peak_moment = std::max(r.peak_moment, l.moment);
    }
  return keep(r);
}

/// The ranking of a passing pair: by mass (or cost), then, where the catalogue gives no mass,
/// by size: the motor's rated torque, then the reducer's.
std::array<double, 3> rankOf(const ServoMotor& m, const Reducer* r, bool by_cost) {
  const double score = by_cost ? m.cost + (r ? r->cost : 0.0) : m.mass + (r ? r->mass : 0.0);
  return {score, m.rated_torque, r ? r->rated_torque : 0.0};
}

template <class T>
const T* findById(const std::vector<T>& list, const std::string& id) {
  if (id.empty()) return nullptr;
  for (const T& x : list)
    if (x.id == id) return &x;
  return nullptr;
}

}  // namespace

// ---------------------------------------------------------------------------------------------
// [SECTION] the sizing loop
// ---------------------------------------------------------------------------------------------

SizingResult sizeActuators(const std::vector<SizingTask>& tasks, const std::vector<SizingAxis>& axes,
                           const Catalog& catalog, const SizingOptions& o) {
  SizingResult out;
  for (const SizingTask& t : tasks) out.tasks.push_back(t.name);
  if (tasks.empty()) throw std::runtime_error("sizing needs at least one motion");
  const size_t na = axes.size();
  // Per axis: the named components (their masses are in the scene's links already) and the pre-stage.
  std::vector<const ServoMotor*> named_motor(na);
  std::vector<const Reducer*> named_reducer(na);
  // named_prestage: the drive's own ratio N (motor turns per joint turn) for the named components:
  // N / N_r with a named reducer, N itself when the drive names a motor and no reducer (a gear
  // train of that ratio outside the catalogue).
  std::vector<double> prestage(na, 1.0), named_prestage(na, 1.0), named_mass(na, 0.0);
  for (size_t a = 0; a < na; ++a) {
    named_motor[a] = findById(catalog.motors, axes[a].motor);
    named_reducer[a] = findById(catalog.reducers, axes[a].reducer);
    if (axes[a].ratio > 0.0 && named_reducer[a]) prestage[a] = axes[a].ratio / named_reducer[a]->ratio;
    else if (axes[a].ratio > 0.0 && catalog.reducers.empty()) prestage[a] = axes[a].ratio;
    named_prestage[a] = axes[a].ratio > 0.0 && !named_reducer[a] ? axes[a].ratio : prestage[a];
    named_mass[a] = (named_motor[a] ? named_motor[a]->mass : 0.0) + (named_reducer[a] ? named_reducer[a]->mass : 0.0);
  }
  const bool by_cost = o.objective == SizingOptions::Objective::Cost;
  std::vector<const Reducer*> reducers;
  for (const Reducer& r : catalog.reducers) reducers.push_back(&r);
  if (reducers.empty()) reducers.push_back(nullptr);
  out.combinations = static_cast<int>(catalog.motors.size() * reducers.size());
  const int threads = o.threads > 0 ? o.threads : static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));

  std::vector<double> extra(na, 0.0);
  std::vector<std::pair<const ServoMotor*, const Reducer*>> choice(na, {nullptr, nullptr}), previous;
  std::vector<AxisLoad> loads;
  std::vector<MeshLoad> meshes;
  for (int it = 1; it <= std::max(1, o.max_iterations); ++it) {
    out.iterations = it;
    loads = sampleTasks(tasks, axes, extra, o, out.cycle_time, &meshes);
    previous = choice;
    parallelFor(na, threads, [&](size_t a) {  // the axes are independent given the samples
      std::array<double, 3> best{kInf, kInf, kInf};
      choice[a] = {nullptr, nullptr};
      for (const Reducer* r : reducers) {
        const ReducerSamples rs = reducerSamples(axisTrain(nullptr, r, prestage[a], axes[a]), loads[a], out.cycle_time);
        for (const ServoMotor& m : catalog.motors) {
          if (by_cost && (!(m.cost > 0.0) || (r && !(r->cost > 0.0)))) continue;
          const std::array<double, 3> rank = rankOf(m, r, by_cost);
          if (!(rank < best)) continue;  // it could not be chosen
          if (!evaluate(&m, r, rs, loads[a], out.cycle_time, o).pass) continue;
          best = rank, choice[a] = {&m, r};
        }
      }
      // The chosen components' mass in place of the named ones'; when none passes, the named stay.
      const double chosen_mass = choice[a].first ? choice[a].first->mass + (choice[a].second ? choice[a].second->mass : 0.0)
                                                 : named_mass[a];
      extra[a] = chosen_mass - named_mass[a];
    });
    if (choice == previous) {
      out.converged = true;
      break;
    }
  }
  // The final round, with the stable choice's masses (the last round's samples when it was
  // stable): every combination reported.
  if (!out.converged) loads = sampleTasks(tasks, axes, extra, o, out.cycle_time, &meshes);
  out.meshes = std::move(meshes);
  std::vector<AxisSizing> sized(na);
  parallelFor(na, threads, [&](size_t a) {
    AxisSizing& s = sized[a];
    s.axis = axes[a];
    const AxisLoad& L = loads[a];
    if (named_motor[a] || named_reducer[a])
      s.named = evaluate(named_motor[a], named_reducer[a], named_prestage[a], axes[a], L, out.cycle_time, o);
    std::optional<AxisEvaluation> best_fail;
    std::array<double, 3> best_rank{kInf, kInf, kInf};
    for (const Reducer* r : reducers) {
      const ReducerSamples rs = reducerSamples(axisTrain(nullptr, r, prestage[a], axes[a]), L, out.cycle_time);
      for (const ServoMotor& m : catalog.motors) {
        AxisEvaluation e = evaluate(&m, r, rs, L, out.cycle_time, o);
        if (by_cost && (!(m.cost > 0.0) || (r && !(r->cost > 0.0)))) {
          e.pass = false;
          e.reason = "no cost stated for " + std::string(!(m.cost > 0.0) ? m.id : r->id);
        }
        if (e.pass) {
          ++s.passing;
          const std::array<double, 3> rank = rankOf(m, r, by_cost);
          if (rank < best_rank) best_rank = rank, s.chosen = e;
        } else {
          if (!best_fail || worstMargin(e) > worstMargin(*best_fail)) best_fail = e;
          s.failing.push_back(std::move(e));
        }
      }
    }
    std::stable_sort(s.failing.begin(), s.failing.end(),
                     [](const AxisEvaluation& x, const AxisEvaluation& y) { return x.mass < y.mass; });
    // The sweep with the chosen motor, else the named one, else the combination closest to passing.
    const AxisEvaluation* basis = s.chosen ? &*s.chosen : s.named && named_motor[a] ? &*s.named : best_fail ? &*best_fail : nullptr;
    if (basis) {
      const ServoMotor* m = findById(catalog.motors, basis->motor);
      const Reducer* r = findById(catalog.reducers, basis->reducer);
      s.basis_motor = basis->motor;
      s.basis_reducer = basis->reducer;
      s.sweep = sweepRatio(m, r, prestage[a], axes[a], L, out.cycle_time, o);
      const DriveTrain d = axisTrain(m, r, prestage[a], axes[a]);
      size_t k = 0;
      for (size_t task = 0; task < L.task_end.size(); ++task) {
        AxisTrace tr;
        for (; k < L.task_end[task]; ++k) {
          tr.t.push_back(L.t[task][tr.q.size()]);
          tr.q.push_back(L.q[task][tr.q.size()]);
          tr.qd.push_back(L.qd[k]);
          tr.qdd.push_back(L.qdd[k]);
          tr.load_torque.push_back(L.Tl[k]);
          tr.motor_torque.push_back(motorTorque(d, L.Tl[k], L.qd[k], L.qdd[k]));
          tr.motor_speed.push_back(d.ratio * L.qd[k]);
        }
        s.traces.push_back(std::move(tr));
      }
    }
    s.bearing = bearingFor(axes[a], L, out.cycle_time, catalog, o);
  });
  out.axes = std::move(sized);
  if (!out.converged)
    out.notes.push_back("the choice still changed after " + std::to_string(out.iterations) + " rounds of the mass feedback");
  out.notes.push_back("motor and reducer masses sit at each axis's motor mount; the masses of the components the scene "
                      "names are taken to be in its links already");
  out.notes.push_back("the scene's rotor spin (N²J) is left out of the dynamics: each candidate's J_m and J_r enter its closed form");
  return out;
}

}  // namespace rs
