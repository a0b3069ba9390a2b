// Actuator sizing (see sizing.hpp): evaluating motor–reducer pairs on an axis from its sampled
// loads (motor torque, RMS, envelope, speed and power; reducer life and limits; the margins),
// the sweep of the drive's ratio, the bearing check and choice, and the ranking of passing
// pairs (sizing_detail.hpp).
#include "engine/design/sizing_detail.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace rs::sizing_detail {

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

namespace {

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

}  // namespace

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

namespace {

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

}  // namespace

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

}  // namespace rs::sizing_detail
