#include <wavegen/paddle_ode.hpp>

#include <cmath>
#include <sstream>

#include <cvode/cvode.h>
#include <nvector/nvector_serial.h>
#include <sundials/sundials_context.h>
#include <sunlinsol/sunlinsol_dense.h>
#include <sunmatrix/sunmatrix_dense.h>
#include <sunnonlinsol/sunnonlinsol_fixedpoint.h>

#include <wavegen/awas.hpp>
#include <wavegen/target_elevation.hpp>
#include <wavegen/validate.hpp>

namespace sphflume::wavegen {

OdeMethod resolve_method(const PaddleSpec& s) {
  if (s.method != OdeMethod::automatic) return s.method;
  return s.model == PaddleModel::servo && s.omega_n > stiff_omega_n ? OdeMethod::bdf : OdeMethod::adams;
}

namespace {
std::string limit_message(const std::string& key, double value, double limit, double t) {
  std::ostringstream o;
  o << key << ": paddle " << (key == "paddle.velocity_limit" ? "|U| = " : "|X| = ") << value << " at t = " << t
    << " s exceeds the limit " << limit << " (allowed |" << (key == "paddle.velocity_limit" ? "U" : "X")
    << "| <= " << key << ")";
  return o.str();
}

void check(int flag, const char* what) {
  if (flag < 0) throw std::runtime_error(std::string("CVODE: ") + what + " failed with flag " + std::to_string(flag));
}

// Owns every SUNDIALS object; frees them in reverse order of creation.
struct CvodeResources {
  SUNContext ctx = nullptr;
  N_Vector y = nullptr;
  SUNMatrix A = nullptr;
  SUNLinearSolver LS = nullptr;
  SUNNonlinearSolver NLS = nullptr;
  void* mem = nullptr;
  CvodeResources() = default;
  CvodeResources(const CvodeResources&) = delete;
  CvodeResources& operator=(const CvodeResources&) = delete;
  ~CvodeResources() {
    if (mem) CVodeFree(&mem);
    if (NLS) SUNNonlinSolFree(NLS);
    if (LS) SUNLinSolFree(LS);
    if (A) SUNMatDestroy(A);
    if (y) N_VDestroy(y);
    if (ctx) SUNContext_Free(&ctx);
  }
};
}  // namespace

PaddleLimitError::PaddleLimitError(std::string key, double value, double limit, double t)
    : std::runtime_error(limit_message(key, value, limit, t)), key_(std::move(key)), value_(value), t_(t) {}

struct PaddleIntegrator::Impl {
  WaveInput input;
  PaddleSpec spec;
  WavemakerCommand cmd;
  TargetElevation target;
  OdeMethod method;
  bool servo;
  double tau;          // AWAS leak time constant
  double t = 0.0;
  double held_eta = std::numeric_limits<double>::quiet_NaN();
  double last_corr = 0.0;  // last correction velocity (ideal model's U estimate, A by difference)
  double corr_dt = 0.0;  // time step over which last_corr changed
  double prev_corr = 0.0;
  MeasuredEta callback;
  CvodeResources cv;
  // state layout: ideal [X, Xa]; servo [X, V, Xw, Xa]
  int n() const { return servo ? 4 : 2; }

  Impl(const WaveInput& in, const PaddleSpec& s)
      : input(in), spec(s), cmd(in), target(in), method(resolve_method(s)), servo(s.model == PaddleModel::servo) {
    tau = s.awas.drift_time_constant > 0.0 ? s.awas.drift_time_constant : 20.0 * characteristic_period(in);
  }

  // Correction velocity U_awas - X_a / tau for paddle displacement X, velocity U and X_a.
  double correction(double time, double X, double U, double Xa) const {
    if (!spec.awas.enabled) return 0.0;
    const double eta = callback ? callback(time, X, U) : held_eta;
    double u = -Xa / tau;
    if (!std::isnan(eta)) {
      u += shallow_water_absorption_velocity(eta, target(spec.awas.gauge_offset, time), input.depth, input.gravity,
                                             spec.awas.gain);
    }
    if (std::abs(Xa) >= spec.awas.stroke_limit && u * Xa > 0.0) u = 0.0;  // correction stroke saturates
    return u;
  }

  static int rhs(sunrealtype time, N_Vector yv, N_Vector ydot, void* data) {
    auto* self = static_cast<Impl*>(data);
    const double* y = N_VGetArrayPointer(yv);
    double* f = N_VGetArrayPointer(ydot);
    const double ut = self->cmd.velocity(time);
    if (self->servo) {
      const double wn = self->spec.omega_n, z = self->spec.zeta;
      const double uc = self->correction(time, y[0], y[1], y[3]);
      f[0] = y[1];
      f[1] = wn * wn * (y[2] + y[3] - y[0]) - 2.0 * z * wn * y[1];
      f[2] = ut;
      f[3] = uc;
    } else {
      const double uc = self->correction(time, y[0], ut + self->last_corr, y[1]);
      f[0] = ut + uc;
      f[1] = uc;
    }
    return 0;
  }

  static int jac(sunrealtype, N_Vector, N_Vector, SUNMatrix J, void* data, N_Vector, N_Vector, N_Vector) {
    auto* self = static_cast<Impl*>(data);
    SUNMatZero(J);
    const double leak = self->spec.awas.enabled ? -1.0 / self->tau : 0.0;
    if (self->servo) {
      const double wn = self->spec.omega_n, z = self->spec.zeta;
      SM_ELEMENT_D(J, 0, 1) = 1.0;
      SM_ELEMENT_D(J, 1, 0) = -wn * wn;
      SM_ELEMENT_D(J, 1, 1) = -2.0 * z * wn;
      SM_ELEMENT_D(J, 1, 2) = wn * wn;
      SM_ELEMENT_D(J, 1, 3) = wn * wn;
      SM_ELEMENT_D(J, 3, 3) = leak;
    } else {
      SM_ELEMENT_D(J, 0, 1) = leak;
      SM_ELEMENT_D(J, 1, 1) = leak;
    }
    return 0;
  }

  void setup() {
    check(SUNContext_Create(nullptr, &cv.ctx), "SUNContext_Create");
    cv.y = N_VNew_Serial(n(), cv.ctx);
    if (!cv.y) throw std::runtime_error("CVODE: N_VNew_Serial failed");
    N_VConst(0.0, cv.y);
    cv.mem = CVodeCreate(method == OdeMethod::bdf ? CV_BDF : CV_ADAMS, cv.ctx);
    if (!cv.mem) throw std::runtime_error("CVODE: CVodeCreate failed");
    check(CVodeInit(cv.mem, rhs, 0.0, cv.y), "CVodeInit");
    check(CVodeSetUserData(cv.mem, this), "CVodeSetUserData");
    check(CVodeSStolerances(cv.mem, spec.rtol, spec.atol), "CVodeSStolerances");
    check(CVodeSetMaxNumSteps(cv.mem, spec.max_steps), "CVodeSetMaxNumSteps");
    if (method == OdeMethod::bdf) {
      cv.A = SUNDenseMatrix(n(), n(), cv.ctx);
      cv.LS = SUNLinSol_Dense(cv.y, cv.A, cv.ctx);
      if (!cv.A || !cv.LS) throw std::runtime_error("CVODE: dense linear solver creation failed");
      check(CVodeSetLinearSolver(cv.mem, cv.LS, cv.A), "CVodeSetLinearSolver");
      check(CVodeSetJacFn(cv.mem, jac), "CVodeSetJacFn");
    } else {
      cv.NLS = SUNNonlinSol_FixedPoint(cv.y, 0, cv.ctx);
      if (!cv.NLS) throw std::runtime_error("CVODE: fixed-point solver creation failed");
      check(CVodeSetNonlinearSolver(cv.mem, cv.NLS), "CVodeSetNonlinearSolver");
    }
  }

  PaddleState current() const {
    const double* y = N_VGetArrayPointer(cv.y);
    PaddleState s;
    s.t = t;
    if (servo) {
      const double uc = correction(t, y[0], y[1], y[3]);
      s.X = y[0];
      s.U = y[1];
      s.A = spec.omega_n * spec.omega_n * (y[2] + y[3] - y[0]) - 2.0 * spec.zeta * spec.omega_n * y[1];
      s.X_cmd = y[2] + y[3];
      s.U_awas = uc;
    } else {
      s.X = y[0];
      s.U_awas = last_corr;
      s.U = cmd.velocity(t) + last_corr;
      s.A = cmd.acceleration(t);
      s.X_cmd = y[0];
    }
    return s;
  }
};

PaddleIntegrator::PaddleIntegrator(const WaveInput& input, const PaddleSpec& spec) {
  auto issues = validate(input);
  const auto ps = validate(spec);
  issues.insert(issues.end(), ps.begin(), ps.end());
  throw_if_errors(issues);
  impl_ = std::make_unique<Impl>(input, spec);
  impl_->setup();
}

PaddleIntegrator::~PaddleIntegrator() = default;
PaddleIntegrator::PaddleIntegrator(PaddleIntegrator&&) noexcept = default;
PaddleIntegrator& PaddleIntegrator::operator=(PaddleIntegrator&&) noexcept = default;

void PaddleIntegrator::set_measured_eta(MeasuredEta callback) { impl_->callback = std::move(callback); }

PaddleState PaddleIntegrator::advance_to(double t, double measured_eta) {
  Impl& m = *impl_;
  if (t < m.t) throw std::invalid_argument("PaddleIntegrator::advance_to: t = " + std::to_string(t) +
                                           " is before the current time " + std::to_string(m.t));
  m.held_eta = measured_eta;
  if (t > m.t) {
    const double dt = t - m.t;
    if (m.spec.awas.enabled) check(CVodeSetStopTime(m.cv.mem, t), "CVodeSetStopTime");
    sunrealtype tret = m.t;
    check(CVode(m.cv.mem, t, m.cv.y, &tret, CV_NORMAL), "CVode");
    m.t = t;
    if (!m.servo && m.spec.awas.enabled) {
      const double* y = N_VGetArrayPointer(m.cv.y);
      m.prev_corr = m.last_corr;
      m.last_corr = m.correction(t, y[0], m.cmd.velocity(t) + m.last_corr, y[1]);
      m.corr_dt = dt;
    }
  }
  PaddleState s = m.current();
  if (!m.servo && m.spec.awas.enabled && m.corr_dt > 0.0) {
    s.A += (m.last_corr - m.prev_corr) / m.corr_dt;  // correction's rate by difference
  }
  if (std::abs(s.X) > m.spec.stroke_limit) {
    throw PaddleLimitError("paddle.stroke_limit", std::abs(s.X), m.spec.stroke_limit, s.t);
  }
  if (std::abs(s.U) > m.spec.velocity_limit) {
    throw PaddleLimitError("paddle.velocity_limit", std::abs(s.U), m.spec.velocity_limit, s.t);
  }
  return s;
}

PaddleState PaddleIntegrator::state() const { return impl_->current(); }

CvodeStats PaddleIntegrator::stats() const {
  CvodeStats s;
  void* mem = impl_->cv.mem;
  CVodeGetNumSteps(mem, &s.steps);
  CVodeGetNumRhsEvals(mem, &s.rhs_evals);
  CVodeGetNumErrTestFails(mem, &s.error_test_failures);
  CVodeGetNumNonlinSolvIters(mem, &s.nonlinear_iterations);
  CVodeGetNumNonlinSolvConvFails(mem, &s.nonlinear_failures);
  s.method = impl_->method;
  return s;
}

OdeMethod PaddleIntegrator::method() const { return impl_->method; }
const WavemakerCommand& PaddleIntegrator::command() const { return impl_->cmd; }

std::vector<PaddleState> integrate(const WaveInput& input, const PaddleSpec& spec, double t_end, double dt_out) {
  if (!(dt_out > 0.0) || !(t_end >= 0.0)) throw std::invalid_argument("integrate: need dt_out > 0 and t_end >= 0");
  PaddleIntegrator p(input, spec);
  const long n = static_cast<long>(std::floor(t_end / dt_out + 1e-9));
  std::vector<PaddleState> out;
  out.reserve(static_cast<std::size_t>(n) + 1);
  out.push_back(p.advance_to(0.0));
  for (long i = 1; i <= n; ++i) out.push_back(p.advance_to(i * dt_out));
  return out;
}

}  // namespace sphflume::wavegen
