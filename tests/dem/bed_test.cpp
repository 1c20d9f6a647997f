#include "polyseg/dem/bed.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <vector>

#include "lattice.hpp"
#include "polyseg/dem/errors.hpp"

namespace polyseg::dem {
namespace {

constexpr double kPi = std::numbers::pi;

TEST(SphereSlabVolume, WholeHalfAndCapsAgreeWithGeometry) {
  const double r = 0.5e-3, zc = 2e-3;
  EXPECT_NEAR(sphere_slab_volume(zc, r, 0.0, 1.0), 4.0 / 3.0 * kPi * r * r * r, 1e-24);
  EXPECT_NEAR(sphere_slab_volume(zc, r, zc, 1.0), 2.0 / 3.0 * kPi * r * r * r, 1e-24);
  // Spherical cap of height h: pi h^2 (3 r - h) / 3.
  const double h = 0.3e-3;
  EXPECT_NEAR(sphere_slab_volume(zc, r, zc + r - h, 1.0), kPi * h * h * (3 * r - h) / 3.0, 1e-24);
  EXPECT_NEAR(sphere_slab_volume(zc, r, -1.0, zc - r + h), kPi * h * h * (3 * r - h) / 3.0, 1e-24);
  EXPECT_EQ(sphere_slab_volume(zc, r, zc + r, 1.0), 0.0);
  EXPECT_EQ(sphere_slab_volume(zc, r, 1.0, 0.0), 0.0);
  double sum = 0.0;  // a partition of the sphere adds up to its volume
  for (double a = zc - r - 0.07e-3; a < zc + r; a += 0.13e-3)
    sum += sphere_slab_volume(zc, r, a, a + 0.13e-3);
  EXPECT_NEAR(sum, 4.0 / 3.0 * kPi * r * r * r, 1e-22);
}

TEST(BaseHeight, MeanTopOfTheBaseTypes) {
  ParticleFrame frame;
  testing::add_lattice(frame, 2, 1, 1, 1e-3, 0.0, 1, [](int) { return 0.0; });
  frame.z[1] = 0.7e-3;  // tops at 1.0 mm and 1.2 mm
  testing::add_lattice(frame, 1, 1, 1, 2e-3, 5e-3, 2, [](int) { return 0.0; });
  const int base_types[] = {1};
  EXPECT_NEAR(base_height(frame, base_types), 1.1e-3, 1e-15);
  const int none[] = {3};
  EXPECT_THROW(base_height(frame, none), SettingsError);
}

TEST(SolidFraction, SimpleCubicLatticeIsPiOverSix) {
  const double d = 1e-3;
  ParticleFrame frame;
  testing::add_lattice(frame, 4, 3, 8, d, 0.0, 2, [](int) { return 0.0; });
  const double area = 4 * d * 3 * d;
  const auto profile = solid_fraction_profile(frame, {}, 0.0, 10 * d, d, area);
  ASSERT_EQ(profile.phi.size(), 10u);
  for (int k = 0; k < 8; ++k) EXPECT_NEAR(profile.phi[k], kPi / 6.0, 1e-12) << k;
  EXPECT_EQ(profile.phi[8], 0.0);
  // Bins of d/4: the cross-section varies, but each lattice layer still averages to pi/6.
  const auto fine = solid_fraction_profile(frame, {}, 0.0, 8 * d, d / 4, area);
  for (int k = 0; k < 8; ++k) {
    double layer = 0.0;
    for (int q = 0; q < 4; ++q) layer += fine.phi[4 * k + q] / 4.0;
    EXPECT_NEAR(layer, kPi / 6.0, 1e-12);
  }
  // Only the included particles count.
  std::vector<unsigned char> include(frame.size(), 0);
  for (std::size_t i = 0; i < 12; ++i) include[i] = 1;  // the lowest layer
  const auto lowest = solid_fraction_profile(frame, include, 0.0, 2 * d, d, area);
  EXPECT_NEAR(lowest.phi[0], kPi / 6.0, 1e-12);
  EXPECT_EQ(lowest.phi[1], 0.0);
}

TEST(FreeSurface, HalfTheBulkSolidFractionFromTheTop) {
  const double d = 1e-3;
  ParticleFrame frame;
  testing::add_lattice(frame, 4, 3, 8, d, 0.0, 2, [](int) { return 0.0; });
  const auto profile = solid_fraction_profile(frame, {}, 0.0, 12 * d, d, 12 * d * d);
  // Profile pi/6 up to 8 d, 0 above: half value reached half a bin above the last centre.
  EXPECT_NEAR(free_surface_height(profile, 2 * d), 8 * d, 1e-12);
  // A sparse saltating grain far above the bed does not move the surface.
  testing::add_lattice(frame, 1, 1, 1, d, 10 * d, 2, [](int) { return 0.0; });
  const auto with_grain = solid_fraction_profile(frame, {}, 0.0, 12 * d, d, 12 * d * d);
  EXPECT_NEAR(free_surface_height(with_grain, 2 * d), 8 * d, 1e-12);
  const SolidFractionProfile empty{0.0, d, std::vector<double>(5, 0.0)};
  EXPECT_THROW(free_surface_height(empty, 0.0), SettingsError);
}

}  // namespace
}  // namespace polyseg::dem
