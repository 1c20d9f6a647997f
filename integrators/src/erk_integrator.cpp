// ERKStep-based integrators: every term explicit.
#include <arkode/arkode_erkstep.h>

#include <cstdlib>

#include "arkode_base.hpp"
#include "kinds.hpp"

namespace polyseg::integrators::detail {

namespace {

class ErkIntegrator final : public ArkodeBase {
 public:
  ErkIntegrator(std::string name, const IntegratorSettings& settings, OdeSystem system,
                TableFactory table)
      : ArkodeBase(std::move(name), settings, std::move(system)), table_(table) {}
  ~ErkIntegrator() override {
    if (memory_ != nullptr) free_stepper(memory_);
  }

 private:
  void* create_stepper(double t0) override {
    void* memory = ERKStepCreate(&ArkodeBase::rhs_both, t0, y_, context_);
    if (memory == nullptr) throw std::runtime_error("integrator '" + name() + "': ERKStepCreate");
    memory_ = memory;
    check_flag(ERKStepSetErrHandlerFn(memory, &ArkodeBase::error_handler, this),
               "ERKStepSetErrHandlerFn");
    check_flag(ERKStepSetUserData(memory, this), "ERKStepSetUserData");
    // SUNDIALS 6.4's Hermite interpolant needs f(y_n+1), which it takes from the last stage
    // of any table with c_s = 1 even when that stage is not y_n+1 (all ARK pairs); the
    // Lagrange interpolant needs no right-hand side.
    check_flag(ERKStepSetInterpolantType(memory, ARK_INTERP_LAGRANGE), "ERKStepSetInterpolantType");
    check_flag(ERKStepSetMaxNumSteps(memory, settings_.max_steps), "ERKStepSetMaxNumSteps");
    if (table_ != nullptr) {
      ARKodeButcherTable table = table_();
      const int flag = ERKStepSetTable(memory, table);
      ARKodeButcherTable_Free(table);
      check_flag(flag, "ERKStepSetTable");
    }
    if (adaptive()) {
      check_flag(set_tolerances(&ERKStepSStolerances, &ERKStepSVtolerances), "ERKStepSVtolerances");
      if (settings_.max_step > 0.0)
        check_flag(ERKStepSetMaxStep(memory, settings_.max_step), "ERKStepSetMaxStep");
    } else {
      check_flag(ERKStepSetFixedStep(memory, settings_.fixed_step), "ERKStepSetFixedStep");
    }
    return memory;
  }

  void free_stepper(void*& memory) override {
    ERKStepFree(&memory);
    memory = nullptr;
  }

  int step(double t_out, bool stop_at_t_out, double* t_reached) override {
    if (stop_at_t_out) check_flag(ERKStepSetStopTime(memory_, t_out), "ERKStepSetStopTime");
    return ERKStepEvolve(memory_, t_out, y_, t_reached, ARK_ONE_STEP);
  }

  void set_fixed_step(double step) override {
    check_flag(ERKStepSetFixedStep(memory_, step), "ERKStepSetFixedStep");
  }

  IntegratorStats stepper_stats() const override {
    IntegratorStats s;
    ERKStepGetNumSteps(memory_, &s.steps);
    ERKStepGetNumErrTestFails(memory_, &s.error_test_failures);
    ERKStepGetLastStep(memory_, &s.last_step);
    return s;
  }

  std::string flag_name(int flag) const override {
    char* text = ERKStepGetReturnFlagName(flag);
    std::string result = text != nullptr ? text : "unknown flag";
    std::free(text);
    return result;
  }

  TableFactory table_;
};

}  // namespace

std::unique_ptr<Integrator> make_erk(std::string name, const IntegratorSettings& settings,
                                     OdeSystem system, TableFactory table) {
  return std::make_unique<ErkIntegrator>(std::move(name), settings, std::move(system), table);
}

}  // namespace polyseg::integrators::detail
