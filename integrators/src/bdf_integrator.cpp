// CVODE-based integrator: variable-order, variable-step BDF (orders 1-3) with every term
// implicit, the block-tridiagonal or band direct solve and the line-searched Newton.
//
// Why a multistep method besides the ESDIRK: a BDF step solves one nonlinear system where
// ESDIRK4(3)6L solves five, and its Jacobian serves many steps, so on the default chute scene
// a step costs 1.3 right-hand sides instead of 21 and the run a fifth of the Jacobians
// (docs/performance.md).
//
// Jacobian reuse (CVODE's rule, kept): the Newton matrix I - gamma J is rebuilt from the saved
// Jacobian every 20 steps, when gamma has changed by more than 30 % since it was built, and
// after a Newton failure; the Jacobian itself is re-evaluated after 51 steps, when a Newton
// failure happened with a saved one, and where the line-searched Newton contracts by less
// than 1/2 or needs damping (damped_newton.hpp). Newton gets CVODE's 3 iterations per step.
// A restart (checkpoint) begins again at order 1 with the step the old integrator would have
// tried next; the error test cuts it where order 1 needs less.
#include <cvode/cvode.h>
#include <cvode/cvode_ls.h>

#include <utility>

#include "block_jacobian.hpp"
#include "kinds.hpp"
#include "sundials_base.hpp"

namespace polyseg::integrators::detail {

namespace {

// Orders up to 3: BDF3 is stable up to 86 degrees from the negative real axis, BDF4 and BDF5
// only to 73 and 51. The segregation fluxes give the coupled column eigenvalues off the real
// axis, and at orders 4 and 5 the steps were bounded by stability (error-test failures, order
// drops), not accuracy: over the chute benchmark's 75-600 cells and 2 and 4 nodes, orders 1-3
// took 0.49-0.66 of the CPU time of orders 1-5, every configuration faster, with the layer
// errors within the tolerance (docs/performance.md). CVODE's stability-limit detection on
// orders 1-5 recovered a little of it (0.87).
constexpr int kMaxOrder = 3;

int cvode_set_fixed_step(void*, sunrealtype) {
  return CV_ILL_INPUT;
}

const StepperApi kCvode{"CVode",
                        &CVodeSetErrHandlerFn,
                        &CVodeSetUserData,
                        nullptr,
                        &CVodeSetMaxNumSteps,
                        &CVodeSStolerances,
                        &CVodeSVtolerances,
                        &CVodeSetMaxStep,
                        &CVodeSetInitStep,
                        &cvode_set_fixed_step,
                        &CVodeSetStopTime,
                        &CVode,
                        &CVodeGetNumSteps,
                        &CVodeGetNumErrTestFails,
                        &CVodeGetLastStep,
                        &CVodeGetCurrentStep,
                        &CVodeGetDky,
                        &CVodeGetReturnFlagName,
                        &CVodeFree,
                        0};

class BdfIntegrator final : public SundialsBase {
 public:
  BdfIntegrator(std::string name, const IntegratorSettings& settings, OdeSystem system)
      : SundialsBase(std::move(name), settings, std::move(system), kCvode) {}

 private:
  void create_stepper(double t0) override {
    adopt(CVodeCreate(CV_BDF, context_));
    check_flag(CVodeInit(memory_, &SundialsBase::rhs_both, t0, y_), "Init");
    set_tolerances();
    attach_solvers();
    set_step_limits();
    check_flag(CVodeSetMaxOrd(memory_, kMaxOrder), "SetMaxOrd");
  }

  void attach_solvers() {
    make_newton_solvers(true);
    check_flag(CVodeSetLinearSolver(memory_, solver_, matrix_), "SetLinearSolver");
    if (system_.jacobian) {
      check_flag(CVodeSetJacFn(memory_, &BdfIntegrator::system_jacobian), "SetJacFn");
    } else if (uses_block_solver(true)) {
      check_flag(CVodeSetJacFn(memory_, &BdfIntegrator::block_jacobian), "SetJacFn");
    }
    check_flag(CVodeSetNonlinearSolver(memory_, nonlinear_solver_), "SetNonlinearSolver");
  }

  static int block_jacobian(double t, N_Vector y, N_Vector fy, SUNMatrix jacobian, void* user_data,
                            N_Vector work_y, N_Vector work_f, N_Vector weights) {
    auto* self = static_cast<BdfIntegrator*>(user_data);
    double step = 0.0;
    if (CVodeGetErrWeights(self->memory_, weights) != CV_SUCCESS ||
        CVodeGetCurrentStep(self->memory_, &step) != CV_SUCCESS)
      return -1;
    return block_tridiagonal_dq_jacobian(&SundialsBase::rhs_both, user_data, t, y, fy, jacobian,
                                         weights, step, self->system_.block_size, work_y, work_f);
  }

  static int system_jacobian(double t, N_Vector y, N_Vector, SUNMatrix jacobian, void* user_data,
                             N_Vector, N_Vector, N_Vector) {
    return static_cast<BdfIntegrator*>(user_data)->evaluate_jacobian(t, y, jacobian, true);
  }

  IntegratorStats stepper_stats() const override {
    IntegratorStats s = SundialsBase::stepper_stats();
    CVodeGetNumJacEvals(memory_, &s.jacobian_evals);
    CVodeGetNumNonlinSolvIters(memory_, &s.nonlinear_iterations);
    CVodeGetNumLinSolvSetups(memory_, &s.linear_setups);
    CVodeGetNumNonlinSolvConvFails(memory_, &s.convergence_failures);
    return s;
  }
};

}  // namespace

std::unique_ptr<Integrator> make_bdf(std::string name, const IntegratorSettings& settings,
                                     OdeSystem system) {
  return std::make_unique<BdfIntegrator>(std::move(name), settings, std::move(system));
}

}  // namespace polyseg::integrators::detail
