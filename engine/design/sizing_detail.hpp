// Internal to the engine: what the actuator sizing's files share (sizing.hpp). sizing.cpp holds
// the closed forms, bearing loads, duty cycles, margins and the sizing loop (selection with its
// mass feedback); sizing_sampling.cpp samples the task set into per-axis loads;
// sizing_axis.cpp evaluates motor–reducer pairs on an axis, sweeps the ratio and chooses the
// bearing. Public headers must not include this file.
#pragma once

#include "engine/design/sizing.hpp"

#include <array>
#include <cstddef>
#include <functional>
#include <limits>
#include <string>
#include <vector>

namespace rs::sizing_detail {

/// +∞, the margin or life of what does not limit.
inline constexpr double kInf = std::numeric_limits<double>::infinity();

/// Reducer figures from the cycle's sums: S3 = Σ |n| t |T|³, S1 = Σ |n| t over a cycle of `cycle` s.
ReducerLife lifeFromSums(const Reducer& r, double S3, double S1, double cycle, double peak_torque, double peak_speed);

/// "motor RMS torque 12.3 N·m > 10 N·m" for a failing margin.
std::string failText(const Margin& m);

/// Runs fn(i) for every i in [0, n) on up to `threads` threads, the calling one among them; the
/// first exception thrown is rethrown once all have stopped.
void parallelFor(size_t n, int threads, const std::function<void(size_t)>& fn);

/// One axis's joint-side samples over the whole task set, weighted for cycle integrals.
struct AxisLoad {
  std::vector<double> Tl, qd, qdd, w;   ///< per sample; w = n_i × the trapezoid weight [s]
  std::vector<size_t> task_end;         ///< one past the last sample of each task
  std::vector<double> dwell_time;       ///< n_i d_i per task [s]
  std::vector<double> hold_torque;      ///< T_l at the task's last sample (held during the dwell)
  double S3 = 0.0, S1 = 0.0;            ///< Σ w |q̇| |T_l|³, Σ w |q̇|
  double peak_torque = 0.0, peak_speed = 0.0;  ///< max |T_l|, max |q̇|
  double mean_Tl2 = 0.0, mean_qdd2 = 0.0;  ///< cycle means of T_l² (dwell included) and q̈²
  double load_inertia_sum = 0.0, load_inertia_time = 0.0;  ///< Σ w M_ii and Σ w (its weights)
  std::vector<std::vector<BearingLoad>> bearing;  ///< per task, per sample
  std::vector<std::vector<double>> t;             ///< per task, sample times
  std::vector<std::vector<double>> q;             ///< per task, joint positions
  bool has_bearing = false;                       ///< whether bearing loads were sampled
};

/// Runs every task and fills one AxisLoad per axis (and the mesh loads when asked); sets the cycle time.
std::vector<AxisLoad> sampleTasks(const std::vector<SizingTask>& tasks, const std::vector<SizingAxis>& axes,
                                  const std::vector<double>& extra_mass, const SizingOptions& o, double& cycle_time,
                                  std::vector<MeshLoad>* meshes);

/// The drive train of a pair on an axis: the catalogue's figures, the scene's motor friction.
DriveTrain axisTrain(const ServoMotor* motor, const Reducer* reducer, double prestage, const SizingAxis& axis);

/// What one reducer (and ratio) makes of an axis's samples for every motor: the motor torque is
/// T_m = base + J_m a, with base = T_m at J_m = 0 and a = N q̈, so each motor costs one
/// multiply-add a sample.
struct ReducerSamples {
  DriveTrain train;                        ///< J_m = 0
  std::vector<double> base, accel, speed;  ///< per sample: T_m without J_m, N q̈, ω_m
  std::vector<double> hold;                ///< per task: the motor torque holding the last pose at rest
  double peak_speed = 0.0, rms_speed = 0.0;  ///< of ω_m over the cycle
  /// Cycle sums, so that ∫T_m² = Sbb + 2 J_m Sba + J_m² Saa + H and ∫T_m ω = Sbw + J_m Saw.
  double Sbb = 0.0, Sba = 0.0, Saa = 0.0, Sbw = 0.0, Saw = 0.0, H = 0.0;
};

/// The reducer's samples of an axis load for a drive train (its motor inertia left out).
ReducerSamples reducerSamples(const DriveTrain& train, const AxisLoad& L, double cycle);

/// A motor (may be null) with a reducer (may be null) on an axis, from the reducer's samples: figures and margins.
AxisEvaluation evaluate(const ServoMotor* motor, const Reducer* reducer, const ReducerSamples& rs, const AxisLoad& L,
                        double cycle, const SizingOptions& o);

/// A motor with a reducer and pre-stage on an axis: figures and margins.
AxisEvaluation evaluate(const ServoMotor* motor, const Reducer* reducer, double prestage, const SizingAxis& axis,
                        const AxisLoad& L, double cycle, const SizingOptions& o);

/// The lowest margin of an evaluation (how far it is from passing).
double worstMargin(const AxisEvaluation& e);

/// The RMS and peak motor torque and speed over a range of ratios about the pair's, with the optimal ratios.
RatioSweep sweepRatio(const ServoMotor* motor, const Reducer* reducer, double prestage, const SizingAxis& axis,
                      const AxisLoad& L, double cycle, const SizingOptions& o);

/// The axis's bearing: the one it names, else the lightest passing one, else its peak loads only.
BearingResult bearingFor(const SizingAxis& axis, const AxisLoad& L, double cycle, const Catalog& catalog,
                         const SizingOptions& o);

/// The ranking of a passing pair: by mass (or cost), then, where the catalogue gives no mass,
/// by size: the motor's rated torque, then the reducer's.
std::array<double, 3> rankOf(const ServoMotor& m, const Reducer* r, bool by_cost);

/// The entry of `list` with this id, or nullptr (also for "").
template <class T>
const T* findById(const std::vector<T>& list, const std::string& id) {
  if (id.empty()) return nullptr;
  for (const T& x : list)
    if (x.id == id) return &x;
  return nullptr;
}

}  // namespace rs::sizing_detail
