// Bad settings and misuse produce exceptions whose messages name the input and what is
// allowed.
#include <gtest/gtest.h>

#include "test_problems.hpp"

namespace polyseg::integrators {
namespace {

std::string message_of(const IntegratorSettings& settings, OdeSystem system) {
  try {
    make_integrator(settings, std::move(system));
  } catch (const std::invalid_argument& error) {
    return error.what();
  }
  return "";
}

TEST(IntegratorSettings, UnknownMethodListsTheValidNames) {
  IntegratorSettings settings;
  settings.method = "rk45";
  const std::string message = message_of(settings, testing::split_decay(1, 1));
  EXPECT_NE(message.find("'rk45'"), std::string::npos) << message;
  for (const auto& name : integrator_names())
    EXPECT_NE(message.find(name), std::string::npos) << name << " missing from: " << message;
}

TEST(IntegratorSettings, FixedStepMethodWithoutAStepIsRejected) {
  IntegratorSettings settings;
  settings.method = "implicit-euler";
  const std::string message = message_of(settings, testing::split_decay(1, 1));
  EXPECT_NE(message.find("fixed_step"), std::string::npos) << message;
  EXPECT_NE(message.find("implicit-euler"), std::string::npos) << message;
}

TEST(IntegratorSettings, AdaptiveMethodWithAFixedStepIsRejected) {
  IntegratorSettings settings;
  settings.method = "imex";
  settings.fixed_step = 0.1;
  const std::string message = message_of(settings, testing::split_decay(1, 1));
  EXPECT_NE(message.find("fixed_step"), std::string::npos) << message;
  EXPECT_NE(message.find("adaptive"), std::string::npos) << message;
}

TEST(IntegratorSettings, BadTolerancesStepsAndSystemsAreRejected) {
  IntegratorSettings settings;
  settings.relative_tolerance = -1.0;
  EXPECT_NE(message_of(settings, testing::split_decay(1, 1)).find("relative_tolerance"),
            std::string::npos);
  settings = {};
  settings.absolute_tolerance = std::nan("");
  EXPECT_NE(message_of(settings, testing::split_decay(1, 1)).find("absolute_tolerance"),
            std::string::npos);
  settings = {};
  settings.max_steps = 0;
  EXPECT_NE(message_of(settings, testing::split_decay(1, 1)).find("max_steps"), std::string::npos);
  settings = {};
  settings.max_step = -1.0;
  EXPECT_NE(message_of(settings, testing::split_decay(1, 1)).find("max_step"), std::string::npos);
  OdeSystem empty;
  EXPECT_NE(message_of({}, empty).find("size"), std::string::npos);
  empty.size = 3;
  EXPECT_NE(message_of({}, empty).find("explicit_part"), std::string::npos);
  OdeSystem negative_band = testing::split_decay(1, 1);
  negative_band.lower_bandwidth = -2;
  EXPECT_NE(message_of({}, negative_band).find("bandwidth"), std::string::npos);
}

TEST(IntegratorUse, StateSizeMismatchAndBackwardTimeAreRejected) {
  auto integrator = make_integrator({}, testing::split_decay(1, 1));
  std::vector<double> wrong = {1.0, 2.0};
  EXPECT_THROW(integrator->reset(0.0, wrong), std::invalid_argument);
  std::vector<double> y = {1.0};
  EXPECT_THROW(integrator->advance(1.0, y), std::logic_error);  // before reset
  integrator->reset(1.0, y);
  EXPECT_THROW(integrator->advance(0.5, y), std::invalid_argument);
  EXPECT_THROW(integrator->advance(2.0, wrong), std::invalid_argument);
  std::vector<double> bad = {std::nan("")};
  EXPECT_THROW(integrator->reset(0.0, bad), std::invalid_argument);
  integrator->advance(1.0, y);  // t_out == time(): no-op
  EXPECT_DOUBLE_EQ(y[0], 1.0);
  EXPECT_EQ(integrator->name(), "imex");
}

TEST(IntegratorUse, CatalogDescribesEveryName) {
  const auto catalog = integrator_catalog();
  ASSERT_EQ(catalog.size(), integrator_names().size());
  for (const auto& info : catalog) {
    EXPECT_FALSE(info.description.empty()) << info.name;
    EXPECT_GE(info.order, 1) << info.name;
  }
}

}  // namespace
}  // namespace polyseg::integrators

namespace polyseg::integrators {
namespace {

TEST(IntegratorTolerances, PerComponentAbsoluteTolerancesResolveSmallComponents) {
  // y0' = -y0 (order 1), y1' = -y1 with y1 ~ 1e-9: a scalar absolute tolerance of 1e-6
  // ignores y1's accuracy, per-component tolerances do not.
  OdeSystem system;
  system.size = 2;
  system.explicit_part = [](double, std::span<const double> y, std::span<double> f) {
    f[0] = -y[0];
    f[1] = -3.0 * y[1];
  };
  const auto error_in_small = [&](IntegratorSettings settings) {
    auto integrator = make_integrator(settings, system);
    std::vector<double> y = {1.0, 1e-9};
    integrator->reset(0.0, y);
    integrator->advance(2.0, y);
    return std::abs(y[1] - 1e-9 * std::exp(-6.0)) / (1e-9 * std::exp(-6.0));
  };
  IntegratorSettings scalar;
  scalar.method = "explicit";
  scalar.relative_tolerance = 1e-3;
  scalar.absolute_tolerance = 1e-6;
  IntegratorSettings vector = scalar;
  vector.absolute_tolerances = {1e-6, 1e-18};
  const double loose = error_in_small(scalar);
  const double tight = error_in_small(vector);
  EXPECT_LT(tight, 1e-2);
  EXPECT_LT(tight, 0.1 * loose) << loose;
}

TEST(IntegratorTolerances, WrongSizedOrNegativeVectorsAreRejected) {
  IntegratorSettings settings;
  settings.absolute_tolerances = {1e-8, 1e-8, 1e-8};
  EXPECT_NE(message_of(settings, testing::split_decay(1, 1)).find("absolute_tolerances"),
            std::string::npos);
  settings.absolute_tolerances = {-1.0};
  EXPECT_NE(message_of(settings, testing::split_decay(1, 1)).find("absolute_tolerances[0]"),
            std::string::npos);
}

}  // namespace
}  // namespace polyseg::integrators
