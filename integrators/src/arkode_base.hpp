#pragma once
// Shared machinery of the ARKODE-backed integrators (private to integrators/).
//
// Owns the SUNContext (one per integrator), the state storage wrapped by N_VMake_Serial,
// the right-hand-side trampolines and the error capture. A derived class creates and
// configures its stepper (ERKStep or ARKStep) in `create_stepper` and reports its counters.
//
// Right-hand sides: the C callbacks view the N_Vector data as spans, count the calls, and
// turn a C++ exception into an unrecoverable flag (the exception is rethrown from advance())
// and a non-finite ydot into a recoverable flag (adaptive methods retry a smaller step).
#include <sundials/sundials_context.h>
#include <sundials/sundials_nvector.h>

#include <exception>
#include <string>
#include <vector>

#include "polyseg/integrators/integrator.hpp"

namespace polyseg::integrators::detail {

/// Which terms a right-hand-side callback evaluates.
enum class Terms { explicit_only, implicit_only, both };

class ArkodeBase : public Integrator {
 public:
  ~ArkodeBase() override;
  ArkodeBase(const ArkodeBase&) = delete;
  ArkodeBase& operator=(const ArkodeBase&) = delete;

  void reset(double t0, std::span<const double> y0) final;
  void advance(double t_out, std::span<double> y) final;
  IntegratorStats stats() const final;
  double time() const final { return time_; }
  std::string name() const final { return name_; }

  /// C callbacks; user_data is the ArkodeBase.
  static int rhs_explicit(double t, N_Vector y, N_Vector ydot, void* user_data);
  static int rhs_implicit(double t, N_Vector y, N_Vector ydot, void* user_data);
  static int rhs_both(double t, N_Vector y, N_Vector ydot, void* user_data);
  static void error_handler(int error_code, const char* module, const char* function, char* message,
                            void* user_data);

 protected:
  ArkodeBase(std::string name, const IntegratorSettings& settings, OdeSystem system);

  /// Creates the stepper memory at (t0, y_) and configures it completely. Must call
  /// `check_flag` on each configuration call.
  virtual void* create_stepper(double t0) = 0;
  virtual void free_stepper(void*& memory) = 0;
  /// Takes one step (ARK_ONE_STEP) toward t_out; with `stop_at_t_out` the step is limited to
  /// end on t_out. Returns the SUNDIALS flag; *t_reached receives the time reached.
  virtual int step(double t_out, bool stop_at_t_out, double* t_reached) = 0;
  /// Sets the step of a fixed-step method.
  virtual void set_fixed_step(double step) = 0;
  /// Counters of the current stepper memory since its creation (the rhs counts are ours).
  virtual IntegratorStats stepper_stats() const = 0;
  virtual std::string flag_name(int flag) const = 0;

  /// Throws std::logic_error naming the SUNDIALS call when a configuration call fails.
  void check_flag(int flag, const char* call) const;
  bool adaptive() const { return settings_.fixed_step <= 0.0; }
  /// Applies the scalar or per-component tolerances through the stepper's setter pair.
  int set_tolerances(int (*scalar)(void*, double, double), int (*vector)(void*, double, N_Vector));

  IntegratorSettings settings_;
  OdeSystem system_;
  SUNContext context_ = nullptr;
  N_Vector y_ = nullptr;
  void* memory_ = nullptr;

 private:
  int evaluate(Terms terms, double t, N_Vector y, N_Vector ydot);
  void rebuild(double t0);
  /// Steps to t_out; returns 0 or a failing flag (negative) with *reached set.
  int march(double t_out, double* reached, std::string* flag_text);

  std::string name_;
  std::vector<double> storage_;
  std::vector<double> scratch_;
  double time_ = 0.0;
  bool initialised_ = false;
  IntegratorStats retired_;  // counters of stepper memories freed by reset()
  long explicit_calls_ = 0;
  long implicit_calls_ = 0;
  std::exception_ptr rhs_exception_;
  std::string rhs_failure_;
  std::string solver_message_;
};

/// Validates settings and system for a method (fixed-step or adaptive); throws
/// std::invalid_argument naming the field, its value and the allowed range.
void validate_common(const IntegratorSettings& settings, const OdeSystem& system,
                     bool fixed_step_method);

}  // namespace polyseg::integrators::detail
