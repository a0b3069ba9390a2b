// A stiff integrator of ẋ = f(t, x): SUNDIALS CVODE (6.4, Debian's libsundials-dev) with its
// variable-order (1 to 5), variable-step BDF, the implicit stages solved by Newton's method on a
// dense direct linear solver of I − γ J, J = ∂f/∂x by forward differences. Its step follows the
// local error, not the fastest mode: a stiff spring far above what the motion excites costs
// nothing once its transient has died out, where an explicit method must keep h ω_max < 2.8.
//
// Made for a right-hand side that is piecewise smooth in time (a zero-order-hold controller):
// restart() at each discontinuity forgets the history (CVodeReInit: order 1 again) but keeps the
// last Jacobian, and advance() stops exactly at the next one (a stop time: f is never evaluated
// past it). The SUNDIALS types stay in stiff_integrator.cpp.
#pragma once

#include <Eigen/Core>

#include <functional>
#include <memory>

namespace rs {

/// ẋ = f(t, x): writes f into `xdot` (sized as x). May throw std::exception where f is not
/// defined (the loops do not close): the integrator then retries a shorter step.
using OdeRhs = std::function<void(double t, const Eigen::VectorXd& x, Eigen::VectorXd& xdot)>;

/// CVODE's BDF on a dense system of size n.
class BdfIntegrator {
 public:
  /// An integrator of `f` in n states to relative tolerance `rtol` and absolute `atol`, one per
  /// component (the weighted RMS of the local error estimate, e_i / (rtol |x_i| + atol_i), ≤ 1).
  /// Throws std::invalid_argument on n < 1, atol not of size n, or a tolerance not positive.
  BdfIntegrator(int n, OdeRhs f, double rtol, const Eigen::VectorXd& atol);
  ~BdfIntegrator();
  BdfIntegrator(const BdfIntegrator&) = delete;
  BdfIntegrator& operator=(const BdfIntegrator&) = delete;

  /// Starts (again) at (t, x), the history forgotten: f may jump at t. The last Jacobian is kept
  /// for the first Newton iteration when fewer than 50 steps old (CVODE's own reuse horizon).
  void restart(double t, const Eigen::VectorXd& x);
  /// Integrates from where it is to t_out exactly; x becomes x(t_out). Throws std::runtime_error
  /// naming CVODE's failure and f's last exception when CVODE gives up (the error test or the
  /// Newton iteration failing at the smallest step, or 100,000 steps short of t_out).
  void advance(double t_out, Eigen::VectorXd& x);

  /// Steps taken, over every restart.
  long steps() const;
  /// Evaluations of f, those of the difference-quotient Jacobian included.
  long evaluations() const;
  /// Jacobians computed (each n evaluations of f).
  long jacobians() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace rs
