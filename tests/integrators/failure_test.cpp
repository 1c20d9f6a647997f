// Failures inside the integration surface as IntegrationError with the time reached and the
// reason; SUNDIALS prints nothing itself.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>

#include "test_problems.hpp"

namespace polyseg::integrators {
namespace {

/// y' = -y, but the right-hand side turns NaN for t > 0.5; *first_nan records the earliest
/// time at which it did.
OdeSystem nan_after_half(bool stiff_part, double* first_nan) {
  OdeSystem system;
  system.size = 2;
  Rhs rhs = [first_nan](double t, std::span<const double> y, std::span<double> f) {
    const double value = t > 0.5 ? std::numeric_limits<double>::quiet_NaN() : 1.0;
    if (t > 0.5) *first_nan = std::min(*first_nan, t);
    f[0] = -y[0] * value;
    f[1] = -y[1];
  };
  if (stiff_part) {
    system.implicit_part = rhs;
    system.lower_bandwidth = system.upper_bandwidth = 1;
  } else {
    system.explicit_part = rhs;
  }
  return system;
}

class FailingIntegration : public ::testing::TestWithParam<std::string> {};

TEST_P(FailingIntegration, NanRightHandSideThrowsWithTheTimeReached) {
  bool fixed = false;
  bool implicit = false;
  for (const auto& info : integrator_catalog()) {
    if (info.name == GetParam()) {
      fixed = info.fixed_step;
      implicit = info.implicit_terms;
    }
  }
  IntegratorSettings settings;
  settings.method = GetParam();
  settings.fixed_step = fixed ? 0.01 : 0.0;
  settings.max_steps = 20000;  // adaptive methods shrink the step toward t = 0.5
  double first_nan = 1e300;
  auto integrator = make_integrator(settings, nan_after_half(implicit, &first_nan));
  std::vector<double> y = {1.0, 1.0};
  integrator->reset(0.0, y);
  ::testing::internal::CaptureStderr();
  try {
    integrator->advance(1.0, y);
    ADD_FAILURE() << GetParam() << ": no IntegrationError";
  } catch (const IntegrationError& error) {
    // The state is valid up to the last completed step, which may end after 0.5 when its
    // stages stayed below it; it never passes the first NaN evaluation.
    EXPECT_LE(error.time_reached(), first_nan) << error.what();
    EXPECT_GE(error.time_reached(), 0.45) << error.what();
    EXPECT_FALSE(error.flag().empty());
    const std::string message = error.what();
    EXPECT_NE(message.find("failed at t = "), std::string::npos) << message;
    EXPECT_NE(message.find(error.flag()), std::string::npos) << message;
    EXPECT_NE(message.find("non-finite"), std::string::npos) << message;
    EXPECT_DOUBLE_EQ(integrator->time(), error.time_reached());
  }
  EXPECT_EQ(::testing::internal::GetCapturedStderr(), "");
}

INSTANTIATE_TEST_SUITE_P(Registered, FailingIntegration, ::testing::ValuesIn(integrator_names()),
                         [](const auto& param) {
                           std::string name = param.param;
                           std::replace(name.begin(), name.end(), '-', '_');
                           return name;
                         });

TEST(IntegrationFailure, ThrowingRightHandSideIsReportedWithItsMessage) {
  OdeSystem system;
  system.size = 1;
  double first_throw = 1e300;
  system.explicit_part = [&first_throw](double t, std::span<const double>, std::span<double> f) {
    if (t > 0.25) {
      first_throw = std::min(first_throw, t);
      throw std::runtime_error("closure exploded");
    }
    f[0] = 1.0;
  };
  auto integrator = make_integrator({}, system);
  std::vector<double> y = {0.0};
  integrator->reset(0.0, y);
  try {
    integrator->advance(1.0, y);
    ADD_FAILURE() << "no IntegrationError";
  } catch (const IntegrationError& error) {
    EXPECT_NE(std::string(error.what()).find("closure exploded"), std::string::npos)
        << error.what();
    EXPECT_LE(error.time_reached(), first_throw);
    EXPECT_GE(error.time_reached(), 0.2);
  }
}

TEST(IntegrationFailure, TooManyStepsIsReported) {
  IntegratorSettings settings;
  settings.method = "explicit";
  settings.max_steps = 5;
  settings.relative_tolerance = 1e-12;
  auto integrator = make_integrator(settings, testing::split_decay(1.0, 1.0));
  std::vector<double> y = {1.0};
  integrator->reset(0.0, y);
  try {
    integrator->advance(10.0, y);
    ADD_FAILURE() << "no IntegrationError";
  } catch (const IntegrationError& error) {
    EXPECT_EQ(error.flag(), "ARK_TOO_MUCH_WORK") << error.what();
    EXPECT_GT(error.time_reached(), 0.0);
    EXPECT_LT(error.time_reached(), 10.0);
  }
}

}  // namespace
}  // namespace polyseg::integrators
