#pragma once
// Paddle motion as an ODE integrated with SUNDIALS CVODE, step by step.
//   ideal: X' = U_target(t) + U_corr
//   servo: X'' = omega_n^2 (X_cmd - X) - 2 zeta omega_n X',  X_cmd = int (U_target + U_corr) dt
// U_corr = U_awas - X_awas / tau (AWAS correction with a leak toward the rest position) when
// absorption is enabled, else 0.
#include <functional>
#include <limits>
#include <memory>
#include <stdexcept>
#include <string>
#include <vector>

#include <wavegen/issue.hpp>
#include <wavegen/paddle_spec.hpp>
#include <wavegen/wave_input.hpp>
#include <wavegen/wavemaker.hpp>

namespace sphflume::wavegen {

struct PaddleState {
  double t = 0.0;       // [s]
  double X = 0.0;       // displacement from rest [m]
  double U = 0.0;       // velocity [m/s]
  double A = 0.0;       // acceleration [m/s^2]
  double X_cmd = 0.0;   // command (ideal: = X) [m]
  double U_awas = 0.0;  // absorption correction velocity in use [m/s]
};

struct CvodeStats {
  long steps = 0;
  long rhs_evals = 0;
  long error_test_failures = 0;
  long nonlinear_iterations = 0;
  long nonlinear_failures = 0;
  OdeMethod method = OdeMethod::bdf;
};

// Thrown when the integrated motion leaves the spec's stroke or velocity limit (key() names which).
class PaddleLimitError : public std::runtime_error {
 public:
  PaddleLimitError(std::string key, double value, double limit, double t);
  const std::string& key() const noexcept { return key_; }
  double value() const noexcept { return value_; }
  double time() const noexcept { return t_; }

 private:
  std::string key_;
  double value_, t_;
};

// Elevation measured at the AWAS gauge, given time and the paddle's displacement and velocity.
using MeasuredEta = std::function<double(double t, double X, double U)>;

class PaddleIntegrator {
 public:
  // Throws ValidationError when the input or spec has errors.
  PaddleIntegrator(const WaveInput& input, const PaddleSpec& spec);
  ~PaddleIntegrator();
  PaddleIntegrator(PaddleIntegrator&&) noexcept;
  PaddleIntegrator& operator=(PaddleIntegrator&&) noexcept;
  PaddleIntegrator(const PaddleIntegrator&) = delete;
  PaddleIntegrator& operator=(const PaddleIntegrator&) = delete;

  // Integrates to t (>= the current time). measured_eta: elevation at the AWAS gauge now, held
  // over the step; NaN = no measurement (no correction this step). Throws PaddleLimitError.
  PaddleState advance_to(double t, double measured_eta = std::numeric_limits<double>::quiet_NaN());
  // A callback evaluated inside the right-hand side instead of the held value (for tests and
  // closed-form tanks). For the ideal model U passed is U_target + the last correction.
  void set_measured_eta(MeasuredEta callback);

  PaddleState state() const;
  CvodeStats stats() const;
  OdeMethod method() const;
  const WavemakerCommand& command() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

// States at t = 0, dt_out, ..., t_end (no measured elevation).
std::vector<PaddleState> integrate(const WaveInput& input, const PaddleSpec& spec, double t_end, double dt_out);

}  // namespace sphflume::wavegen
