// ARKStep-based integrators: additive (IMEX) or diagonally implicit Runge-Kutta methods with
// the shared Newton solvers (sundials_base.hpp) and the system's, the block or ARKODE's
// difference-quotient band Jacobian.
#include <arkode/arkode_arkstep.h>

#include <utility>

#include "block_jacobian.hpp"
#include "kinds.hpp"
#include "sundials_base.hpp"

namespace polyseg::integrators::detail {

namespace {

// Newton iterations per step of a fixed-step method: it cannot retry a smaller step, and the
// damped Newton of a step from rest on the regularised mu(I) flow needs far more than
// ARKODE's default 3 (docs/stability.md, finding 2).
constexpr int kFixedStepNewtonIterations = 30;

// Newton iterations per stage of the adaptive methods with the system's own (exact) Jacobian
// before a step counts as failed (ARKODE's default, kept for difference quotients: 3). With
// an exact Jacobian the iteration converges where it is allowed a few more steps on the
// saturating mu(I) stress, and a failed stage costs the whole step and a cut to a quarter: on
// the default chute scene 5 iterations take 140 steps and 75 Jacobians against 153 and 124
// with 3 (docs/study.md, "Exact Jacobian").
constexpr int kExactJacobianNewtonIterations = 5;

constexpr StepperApi kArkStep = POLYSEG_STEPPER_API(ARKStep);

class ArkIntegrator final : public SundialsBase {
 public:
  ArkIntegrator(std::string name, const IntegratorSettings& settings, OdeSystem system,
                Treatment treatment, ArkTables tables)
      : SundialsBase(std::move(name), settings, std::move(system), kArkStep),
        treatment_(treatment),
        tables_(tables) {}

 private:
  bool has_explicit() const {
    return treatment_ == Treatment::imex && static_cast<bool>(system_.explicit_part);
  }
  bool has_implicit() const {
    return treatment_ == Treatment::implicit || static_cast<bool>(system_.implicit_part);
  }

  bool all_terms() const { return treatment_ == Treatment::implicit; }

  void create_stepper(double t0) override {
    ARKRhsFn fe = has_explicit() ? &SundialsBase::rhs_explicit : nullptr;
    ARKRhsFn fi = nullptr;
    if (has_implicit()) fi = all_terms() ? &SundialsBase::rhs_both : &SundialsBase::rhs_implicit;
    adopt(ARKStepCreate(fe, fi, t0, y_, context_));
    // Tolerances also drive the Newton convergence test of fixed-step implicit methods.
    set_tolerances();
    if (fi != nullptr) {
      attach_linear_solver();
      attach_nonlinear_solver();
    }
    set_tables(fe != nullptr, fi != nullptr);
    set_step_limits();
    if (fi != nullptr && !adaptive())
      check_flag(ARKStepSetMaxNonlinIters(memory_, kFixedStepNewtonIterations),
                 "SetMaxNonlinIters");
    if (fi != nullptr && adaptive() && system_.jacobian)
      check_flag(ARKStepSetMaxNonlinIters(memory_, kExactJacobianNewtonIterations),
                 "SetMaxNonlinIters");
  }

  void attach_linear_solver() {
    make_newton_solvers(all_terms());
    check_flag(ARKStepSetLinearSolver(memory_, solver_, matrix_), "SetLinearSolver");
    if (system_.jacobian) {
      check_flag(ARKStepSetJacFn(memory_, &ArkIntegrator::system_jacobian), "SetJacFn");
    } else if (uses_block_solver(all_terms())) {
      check_flag(ARKStepSetJacFn(memory_, &ArkIntegrator::block_jacobian), "SetJacFn");
    }
    // Rebuild the Newton matrix I - gamma J (from the saved Jacobian, no new difference
    // quotients) whenever gamma changes. With ARKODE's default (only when gamma changes by
    // > 20%) a step shortened to land on an output time converged in one iteration against
    // a stale matrix and missed the tolerance by 10^3 on a linear test problem.
    check_flag(ARKStepSetDeltaGammaMax(memory_, 1e-8), "SetDeltaGammaMax");
    // A new difference-quotient Jacobian every step (ARKODE's default: every 51 steps or on a
    // convergence failure). The regularised mu(I) viscosity changes by orders of magnitude
    // while a bed starts from rest, and a stale Jacobian there costs Newton failures and step
    // cuts growing with nz^2 (docs/study.md, step 3). Fixed-step methods keep the default:
    // they cannot recover from a failure by a smaller step, and their Newton gets more
    // iterations instead.
    if (adaptive()) check_flag(ARKStepSetJacEvalFrequency(memory_, 1), "SetJacEvalFrequency");
  }

  /// Newton with a line search (damped_newton.hpp) instead of ARKODE's undamped one: from
  /// rest the full Newton step on the saturating mu(I) stress overshoots, so an undamped
  /// fixed step cannot start the chute and the adaptive methods cut their steps on its
  /// failures (docs/stability.md, finding 2); where the full step converges it is the same.
  void attach_nonlinear_solver() {
    check_flag(ARKStepSetNonlinearSolver(memory_, nonlinear_solver_), "SetNonlinearSolver");
  }

  /// ARKLsJacFn of a block-tridiagonal system: 3 block_size right-hand sides per Jacobian
  /// instead of the band quotients' 4 block_size - 1 (block_jacobian.hpp).
  static int block_jacobian(double t, N_Vector y, N_Vector fy, SUNMatrix jacobian, void* user_data,
                            N_Vector work_y, N_Vector work_f, N_Vector weights) {
    auto* self = static_cast<ArkIntegrator*>(user_data);
    double step = 0.0;
    if (ARKStepGetErrWeights(self->memory_, weights) != ARK_SUCCESS ||
        ARKStepGetCurrentStep(self->memory_, &step) != ARK_SUCCESS)
      return -1;
    const ARKRhsFn f = self->all_terms() ? &SundialsBase::rhs_both : &SundialsBase::rhs_implicit;
    return block_tridiagonal_dq_jacobian(f, user_data, t, y, fy, jacobian, weights, step,
                                         self->system_.block_size, work_y, work_f);
  }

  /// ARKLsJacFn of a system that gives its own Jacobian (OdeSystem::jacobian).
  static int system_jacobian(double t, N_Vector y, N_Vector, SUNMatrix jacobian, void* user_data,
                             N_Vector, N_Vector, N_Vector) {
    auto* self = static_cast<ArkIntegrator*>(user_data);
    return self->evaluate_jacobian(t, y, jacobian, self->all_terms());
  }

  void set_tables(bool explicit_terms, bool implicit_terms) {
    if (tables_.order > 0) {
      check_flag(ARKStepSetOrder(memory_, tables_.order), "SetOrder");
      return;
    }
    if (tables_.explicit_table == nullptr && tables_.implicit_table == nullptr) return;
    ARKodeButcherTable be =
        explicit_terms && tables_.explicit_table != nullptr ? tables_.explicit_table() : nullptr;
    ARKodeButcherTable bi =
        implicit_terms && tables_.implicit_table != nullptr ? tables_.implicit_table() : nullptr;
    // Tables with an embedding (d != NULL) give its order p, so they run adaptively.
    const ARKodeButcherTable embedded = bi != nullptr ? bi : be;
    const int p = embedded != nullptr && embedded->d != nullptr ? embedded->p : 0;
    const int flag = ARKStepSetTables(memory_, tables_.custom_order, p, bi, be);
    if (be != nullptr) ARKodeButcherTable_Free(be);
    if (bi != nullptr) ARKodeButcherTable_Free(bi);
    check_flag(flag, "SetTables");
  }

  IntegratorStats stepper_stats() const override {
    IntegratorStats s = SundialsBase::stepper_stats();
    if (solver_ != nullptr) {
      ARKStepGetNumJacEvals(memory_, &s.jacobian_evals);
      ARKStepGetNumNonlinSolvIters(memory_, &s.nonlinear_iterations);
      ARKStepGetNumLinSolvSetups(memory_, &s.linear_setups);
      ARKStepGetNumNonlinSolvConvFails(memory_, &s.convergence_failures);
    }
    return s;
  }

  Treatment treatment_;
  ArkTables tables_;
};

}  // namespace

std::unique_ptr<Integrator> make_ark(std::string name, const IntegratorSettings& settings,
                                     OdeSystem system, Treatment treatment, ArkTables tables) {
  return std::make_unique<ArkIntegrator>(std::move(name), settings, std::move(system), treatment,
                                         tables);
}

}  // namespace polyseg::integrators::detail
