// Actuator sizing (see sizing.hpp): the closed forms, bearing loads, duty cycles, margins and
// the sizing loop, which chooses a motor–reducer pair per axis and feeds the chosen components'
// mass back into the dynamics until the choice is stable. The task set is sampled in
// sizing_sampling.cpp, pairs are evaluated on an axis in sizing_axis.cpp (sizing_detail.hpp).
//
// [SECTION] closed forms
// [SECTION] bearings
// [SECTION] duty cycles
// [SECTION] margins
// [SECTION] the sizing loop
#include "engine/design/sizing.hpp"

#include "engine/design/sizing_detail.hpp"
#include "engine/model/yaml_util.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <fstream>
#include <map>
#include <optional>
#include <sstream>
#include <stdexcept>
#include <thread>

namespace rs {

using namespace sizing_detail;

namespace {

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

ReducerLife sizing_detail::lifeFromSums(const Reducer& r, double S3, double S1, double cycle, double peak_torque,
                                        double peak_speed) {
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
  std::optional<yamlutil::Document> doc;
  try {
    doc = yamlutil::Document::parse(text.str());
  } catch (const yamlutil::ParseError& e) {
    file_mark.line = e.line;
    file_mark.column = e.column;
    throw SceneError({{file_mark, "", std::string("malformed YAML: ") + e.what()}});
  }
  const yamlutil::Node root = doc->root();
  Reader r(path, errors);
  const std::string element = "duty cycle";
  MapView v(r, root, {"cycle", "required_life_h"}, "duty cycle file", element);
  if (v.ok()) {
    if (const yamlutil::Node* n = v.find("required_life_h"))
      if (auto x = r.number(*n, "required_life_h", element)) {
        if (!(*x > 0.0)) r.error(*n, element, "required_life_h must be positive");
        else duty.required_life = *x;
      }
    const yamlutil::Node* list = v.find("cycle");
    if (!list) {
      r.error(root, element, "a duty cycle needs `cycle:`, a list of {motion, repetitions, dwell}");
    } else if (!list->isSequence() || list->size() == 0) {
      r.error(*list, element, "cycle must be a non-empty list of {motion, repetitions, dwell}");
    } else {
      for (size_t i = 0; i < list->size(); ++i) {
        const yamlutil::Node& node = (*list)[i];
        MapView e(r, node, {"motion", "repetitions", "dwell"}, "cycle entry", element);
        if (!e.ok()) continue;
        DutyEntry d;
        d.mark = r.mark(node);
        const std::string el = "cycle entry " + std::to_string(i + 1);
        if (const yamlutil::Node* n = e.find("motion")) {
          if (auto s = r.string(*n, "motion", el)) d.motion = *s;
        } else {
          r.error(node, el, "a cycle entry names its `motion` (one the scene names)");
        }
        if (const yamlutil::Node* n = e.find("repetitions"))
          if (auto x = r.number(*n, "repetitions", el)) {
            if (!(*x >= 1.0) || *x != std::floor(*x) || *x > 1e9)
              r.error(*n, el, "repetitions must be a whole number ≥ 1, got " + yamlutil::formatNumber(*x));
            else
              d.repetitions = static_cast<int>(*x);
          }
        if (const yamlutil::Node* n = e.find("dwell"))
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

}  // namespace

std::string sizing_detail::failText(const Margin& m) {
  return m.quantity + " " + shortNumber(m.value) + " " + m.unit + (m.minimum ? " < " : " > ") + shortNumber(m.limit) +
         " " + m.unit;
}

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
