// CVODE's BDF behind BdfIntegrator (SUNDIALS 6.4: a SUNContext per integrator, serial N_Vector,
// dense SUNMatrix and SUNLinearSolver, the default Newton nonlinear solver).
#include "engine/solve/stiff_integrator.hpp"

#include <cvode/cvode.h>
#include <cvode/cvode_ls.h>
#include <nvector/nvector_serial.h>
#include <sundials/sundials_context.h>
#include <sunlinsol/sunlinsol_dense.h>
#include <sunmatrix/sunmatrix_dense.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <limits>
#include <stdexcept>
#include <string>

namespace rs {

namespace {

/// Steps a Jacobian is reused across restarts (CVODE's own horizon, CVodeSetJacEvalFrequency's 51).
constexpr long kJacobianAge = 50;

}  // namespace

struct BdfIntegrator::Impl {
  int n = 0;
  OdeRhs f;
  SUNContext context = nullptr;
  N_Vector state = nullptr;
  SUNMatrix matrix = nullptr;
  SUNLinearSolver solver = nullptr;
  void* cvode = nullptr;
  bool started = false;
  Eigen::VectorXd x, xdot, xp, fp;   // scratch: f's argument and value, a perturbed state and its f
  Eigen::MatrixXd jacobian;          // the last one computed
  bool have_jacobian = false, restarted = false;
  long steps_done = 0;               // over the restarts before the current one
  long steps_at_jacobian = 0;
  long evaluations = 0, jacobians = 0;
  std::string rhs_failure, cvode_message;

  ~Impl() {
    if (cvode) CVodeFree(&cvode);
    if (solver) SUNLinSolFree(solver);
    if (matrix) SUNMatDestroy(matrix);
    if (state) N_VDestroy(state);
    if (context) SUNContext_Free(&context);
  }

  /// The steps CVODE has taken since the last restart (CVodeReInit sets its count to zero).
  long currentSteps() const {
    long nst = 0;
    if (started) CVodeGetNumSteps(cvode, &nst);
    return nst;
  }

  /// f(t, in) into out; 0, or 1 (recoverable: CVODE shortens the step) when f throws or is not finite.
  /// No exception crosses into CVODE's C code.
  int evaluate(double t, const Eigen::VectorXd& in, Eigen::VectorXd& out) {
    ++evaluations;
    try {
      f(t, in, out);
    } catch (const std::exception& e) {
      rhs_failure = e.what();
      return 1;
    } catch (...) {
      rhs_failure = "the right-hand side threw";
      return 1;
    }
    if (!out.allFinite()) {
      rhs_failure = "the right-hand side is not finite";
      return 1;
    }
    return 0;
  }

  static int rhs(realtype t, N_Vector y, N_Vector ydot, void* data) {
    Impl& s = *static_cast<Impl*>(data);
    s.x = Eigen::Map<const Eigen::VectorXd>(N_VGetArrayPointer(y), s.n);
    const int flag = s.evaluate(t, s.x, s.xdot);
    if (flag == 0) Eigen::Map<Eigen::VectorXd>(N_VGetArrayPointer(ydot), s.n) = s.xdot;
    return flag;
  }

  /// J = ∂f/∂x by forward differences, column c = (f(x + δ_c e_c) − f(x)) / δ_c with
  /// δ_c = √ε max(|x_c|, 1) (x in rad, m and their rates: 1 is their scale). Right after a restart
  /// the last one is handed back instead while it is young: the restart drops the history, not the
  /// Jacobian's validity (f jumps in time, ∂f/∂x hardly).
  static int jac(realtype t, N_Vector y, N_Vector fy, SUNMatrix J, void* data, N_Vector, N_Vector, N_Vector) {
    Impl& s = *static_cast<Impl*>(data);
    const long now = s.steps_done + s.currentSteps();
    const bool reuse = s.restarted && s.have_jacobian && now - s.steps_at_jacobian < kJacobianAge;
    s.restarted = false;
    if (!reuse) {
      const double root_eps = std::sqrt(std::numeric_limits<double>::epsilon());
      const Eigen::Map<const Eigen::VectorXd> x0(N_VGetArrayPointer(y), s.n), f0(N_VGetArrayPointer(fy), s.n);
      s.xp = x0;
      for (int c = 0; c < s.n; ++c) {
        const double saved = s.xp[c];
        s.xp[c] = saved + root_eps * std::max(std::abs(saved), 1.0);
        const double delta = s.xp[c] - saved;  // the increment as represented
        const int flag = s.evaluate(t, s.xp, s.fp);
        s.xp[c] = saved;
        if (flag != 0) return flag;
        s.jacobian.col(c) = (s.fp - f0) / delta;
      }
      s.have_jacobian = true;
      s.steps_at_jacobian = now;
      ++s.jacobians;
    }
    for (int c = 0; c < s.n; ++c)
      Eigen::Map<Eigen::VectorXd>(SUNDenseMatrix_Column(J, c), s.n) = s.jacobian.col(c);
    return 0;
  }

  static void error(int code, const char* module, const char* function, char* message, void* data) {
    Impl& s = *static_cast<Impl*>(data);
    s.cvode_message = std::string(function ? function : "") + ": " + (message ? message : "");
  }

  void check(int flag, const char* call) {
    if (flag < 0) throw std::runtime_error(std::string("CVODE: ") + call + " failed (" + std::to_string(flag) + ")");
  }
};

BdfIntegrator::BdfIntegrator(int n, OdeRhs f, double rtol, const Eigen::VectorXd& atol) : impl_(std::make_unique<Impl>()) {
  if (n < 1) throw std::invalid_argument("BdfIntegrator: no states");
  if (atol.size() != n) throw std::invalid_argument("BdfIntegrator: one absolute tolerance a state");
  if (!(rtol > 0.0) || !(atol.minCoeff() > 0.0)) throw std::invalid_argument("BdfIntegrator: the tolerances must be positive");
  Impl& s = *impl_;
  s.n = n;
  s.f = std::move(f);
  s.x.setZero(n);
  s.xdot.setZero(n);
  s.xp.setZero(n);
  s.fp.setZero(n);
  s.jacobian.setZero(n, n);
  if (SUNContext_Create(nullptr, &s.context) != 0) throw std::runtime_error("CVODE: no SUNDIALS context");
  s.state = N_VNew_Serial(n, s.context);
  s.matrix = SUNDenseMatrix(n, n, s.context);
  s.cvode = CVodeCreate(CV_BDF, s.context);
  if (!s.state || !s.matrix || !s.cvode) throw std::runtime_error("CVODE: out of memory");
  N_VConst(0.0, s.state);
  s.check(CVodeInit(s.cvode, &Impl::rhs, 0.0, s.state), "CVodeInit");
  s.solver = SUNLinSol_Dense(s.state, s.matrix, s.context);
  if (!s.solver) throw std::runtime_error("CVODE: no dense linear solver");
  s.check(CVodeSetUserData(s.cvode, &s), "CVodeSetUserData");
  s.check(CVodeSetErrHandlerFn(s.cvode, &Impl::error, &s), "CVodeSetErrHandlerFn");
  N_Vector absolute = N_VNew_Serial(n, s.context);
  if (!absolute) throw std::runtime_error("CVODE: out of memory");
  Eigen::Map<Eigen::VectorXd>(N_VGetArrayPointer(absolute), n) = atol;
  const int tolerances = CVodeSVtolerances(s.cvode, rtol, absolute);  // CVODE keeps a copy
  N_VDestroy(absolute);
  s.check(tolerances, "CVodeSVtolerances");
  s.check(CVodeSetLinearSolver(s.cvode, s.solver, s.matrix), "CVodeSetLinearSolver");
  s.check(CVodeSetJacFn(s.cvode, &Impl::jac), "CVodeSetJacFn");
  // Lightly damped oscillators put eigenvalues near the imaginary axis, where BDF of order 3 to 5
  // is unstable at large h|λ| (their A(α) stability: α = 86°, 73°, 51°): CVODE's stability limit
  // detection lowers the order there.
  s.check(CVodeSetStabLimDet(s.cvode, SUNTRUE), "CVodeSetStabLimDet");
  s.check(CVodeSetMaxNumSteps(s.cvode, 100000), "CVodeSetMaxNumSteps");
  s.check(CVodeSetMaxHnilWarns(s.cvode, -1), "CVodeSetMaxHnilWarns");
}

BdfIntegrator::~BdfIntegrator() = default;

void BdfIntegrator::restart(double t, const Eigen::VectorXd& x) {
  Impl& s = *impl_;
  if (x.size() != s.n) throw std::invalid_argument("BdfIntegrator::restart: the state has the wrong size");
  s.steps_done += s.currentSteps();
  Eigen::Map<Eigen::VectorXd>(N_VGetArrayPointer(s.state), s.n) = x;
  s.check(CVodeReInit(s.cvode, t, s.state), "CVodeReInit");
  s.started = true;
  s.restarted = true;
}

void BdfIntegrator::advance(double t_out, Eigen::VectorXd& x) {
  Impl& s = *impl_;
  if (!s.started) throw std::logic_error("BdfIntegrator::advance before restart");
  s.rhs_failure.clear();
  s.cvode_message.clear();
  s.check(CVodeSetStopTime(s.cvode, t_out), "CVodeSetStopTime");
  double reached = 0.0;
  const int flag = CVode(s.cvode, t_out, s.state, &reached, CV_NORMAL);
  if (flag < 0) {
    char* name = CVodeGetReturnFlagName(flag);
    std::string what = std::string("CVODE ") + (name ? name : "failure") + " at t = " + std::to_string(reached) + " s";
    std::free(name);
    if (!s.cvode_message.empty()) what += " (" + s.cvode_message + ")";
    if (!s.rhs_failure.empty()) what += "; the last failure of f: " + s.rhs_failure;
    throw std::runtime_error(what);
  }
  x.resize(s.n);
  x = Eigen::Map<const Eigen::VectorXd>(N_VGetArrayPointer(s.state), s.n);
}

long BdfIntegrator::steps() const { return impl_->steps_done + impl_->currentSteps(); }

long BdfIntegrator::evaluations() const { return impl_->evaluations; }

long BdfIntegrator::jacobians() const { return impl_->jacobians; }

}  // namespace rs
