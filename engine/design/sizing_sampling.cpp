// Actuator sizing (see sizing.hpp): sampling the task set. Every task's motion is run through
// the dynamics (on the sizing's own model: the scene's rotor spin and losses left out, the chosen
// components' extra mass added) into per-axis joint-side loads, cycle sums and bearing loads
// (sizing_detail.hpp), the tasks on threads of their own.
#include "engine/design/sizing_detail.hpp"

#include "engine/design/mesh_loads.hpp"
#include "engine/solve/dynamics.hpp"
#include "engine/solve/forces.hpp"
#include "engine/solve/rnea.hpp"

#include <algorithm>
#include <atomic>
#include <cmath>
#include <exception>
#include <mutex>
#include <optional>
#include <stdexcept>
#include <thread>

namespace rs::sizing_detail {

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

namespace {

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

}  // namespace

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


}  // namespace rs::sizing_detail
