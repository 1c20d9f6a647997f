// Regime check: steady flow iff mu_s < tan(theta) < mu_2 (thesis Eq. 2.41, issue 3).
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <string>

#include "polyseg/rheology/errors.hpp"
#include "polyseg/rheology/flow_regime.hpp"

namespace polyseg::rheology {
namespace {

const MuIParameters kThesis{0.176, 0.643, 0.279};
double radians(double degrees) {
  return degrees * std::numbers::pi / 180.0;
}

TEST(FlowRegime, ClassifiesAroundBothBounds) {
  const double lower = std::atan(kThesis.mu_s);
  const double upper = std::atan(kThesis.mu_2);
  EXPECT_EQ(classify_flow_regime(0.0, kThesis).regime, FlowRegime::arrests);
  EXPECT_EQ(classify_flow_regime(lower * (1 - 1e-9), kThesis).regime, FlowRegime::arrests);
  EXPECT_EQ(classify_flow_regime(lower * (1 + 1e-9), kThesis).regime, FlowRegime::steady);
  EXPECT_EQ(classify_flow_regime(upper * (1 - 1e-9), kThesis).regime, FlowRegime::steady);
  EXPECT_EQ(classify_flow_regime(upper * (1 + 1e-9), kThesis).regime, FlowRegime::accelerates);
  EXPECT_EQ(classify_flow_regime(radians(60), kThesis).regime, FlowRegime::accelerates);
}

TEST(FlowRegime, SteadyReportsInertialNumberAndDenseRegime) {
  const FlowRegimeReport at30 = classify_flow_regime(radians(30), kThesis);
  const double tan30 = std::tan(radians(30));
  EXPECT_NEAR(at30.inertial_number, 0.279 * (tan30 - 0.176) / (0.643 - tan30), 1e-14);
  EXPECT_TRUE(at30.outside_dense_regime);  // I = 1.71 > 0.3
  EXPECT_NE(at30.message.find("outside the dense regime"), std::string::npos) << at30.message;
  const FlowRegimeReport at15 = classify_flow_regime(radians(15), kThesis);
  EXPECT_FALSE(at15.outside_dense_regime);  // I = 0.086
  EXPECT_EQ(std::string(to_string(at15.regime)), "steady");
}

TEST(FlowRegime, MessagesExplainAndGiveTheRange) {
  const std::string arrest = classify_flow_regime(radians(5), kThesis).message;
  EXPECT_NE(arrest.find("stops"), std::string::npos) << arrest;
  EXPECT_NE(arrest.find("9.98 deg < theta < 32.74 deg"), std::string::npos) << arrest;
  const std::string runaway = classify_flow_regime(radians(40), kThesis).message;
  EXPECT_NE(runaway.find("accelerates"), std::string::npos) << runaway;
  EXPECT_NE(runaway.find("9.98 deg < theta < 32.74 deg"), std::string::npos) << runaway;
}

TEST(FlowRegime, RejectsBadInclination) {
  EXPECT_THROW((void)classify_flow_regime(-0.1, kThesis), InputError);
  EXPECT_THROW((void)classify_flow_regime(std::numbers::pi / 2, kThesis), InputError);
  EXPECT_THROW((void)classify_flow_regime(std::nan(""), kThesis), InputError);
}

}  // namespace
}  // namespace polyseg::rheology
