#include "polyseg/dem/profiles.hpp"

#include <cmath>

#include "polyseg/dem/bed.hpp"
#include "polyseg/dem/errors.hpp"

namespace polyseg::dem {

ProfileAccumulator::ProfileAccumulator(double height, double bin_width, double area)
    : bin_width_(bin_width), area_(area) {
  if (!(height > 0.0) || !(bin_width > 0.0) || !(area > 0.0))
    throw SettingsError("profile: height, bin width and cell area must be positive");
  const auto bins = static_cast<std::size_t>(std::ceil(height / bin_width - 1e-9));
  volume_.assign(bins, 0.0);
  momentum_.assign(bins, 0.0);
  diameter_.assign(bins, 0.0);
}

void ProfileAccumulator::add(const ParticleFrame& frame, std::span<const unsigned char> is_base,
                             double base) {
  if (!is_base.empty() && is_base.size() != frame.size())
    throw SettingsError("profile: the base mask must have one entry per particle");
  const double bins = static_cast<double>(volume_.size());
  for (std::size_t i = 0; i < frame.size(); ++i) {
    if (!is_base.empty() && is_base[i]) continue;
    const double radius = 0.5 * frame.diameter[i];
    const double centre = frame.z[i] - base;
    const double first = std::max(std::floor((centre - radius) / bin_width_), 0.0);
    const double last = std::min(std::floor((centre + radius) / bin_width_), bins - 1.0);
    for (double k = first; k <= last; ++k) {
      const double volume =
          sphere_slab_volume(centre, radius, k * bin_width_, (k + 1.0) * bin_width_);
      volume_[static_cast<std::size_t>(k)] += volume;
      momentum_[static_cast<std::size_t>(k)] += volume * frame.vx[i];
      diameter_[static_cast<std::size_t>(k)] += volume * frame.diameter[i];
    }
  }
  ++frames_;
}

FlowProfile ProfileAccumulator::result() const {
  FlowProfile profile;
  profile.frames = frames_;
  const std::size_t bins = volume_.size();
  std::vector<unsigned char> solid(bins, 0);
  for (std::size_t k = 0; k < bins; ++k) {
    profile.height.push_back((static_cast<double>(k) + 0.5) * bin_width_);
    solid[k] = volume_[k] > 0.0;
    profile.velocity.push_back(solid[k] ? momentum_[k] / volume_[k] : 0.0);
    profile.mean_diameter.push_back(solid[k] ? diameter_[k] / volume_[k] : 0.0);
    profile.solid_fraction.push_back(
        frames_ > 0 ? volume_[k] / (static_cast<double>(frames_) * area_ * bin_width_) : 0.0);
  }
  profile.shear_rate = shear_rate_profile(profile.velocity, solid, bin_width_);
  return profile;
}

RheologyProfile rheology_profile(const FlowProfile& profile, double inclination,
                                 double intrinsic_density, double gravity) {
  if (!(intrinsic_density > 0.0) || !(gravity > 0.0) || !(std::cos(inclination) > 0.0))
    throw SettingsError(
        "rheology profile: need intrinsic density > 0, gravity > 0, |inclination| < 90 deg");
  const std::size_t n = profile.height.size();
  RheologyProfile result;
  result.pressure.assign(n, 0.0);
  result.inertial_number.assign(n, 0.0);
  if (n == 0) return result;
  const double dz = n > 1 ? profile.height[1] - profile.height[0] : 2.0 * profile.height[0];
  const double weight = intrinsic_density * gravity * std::cos(inclination);
  double above = 0.0;  // integral of phi from the top of bin k to the top of the profile
  for (std::size_t k = n; k-- > 0;) {
    result.pressure[k] = weight * (above + 0.5 * profile.solid_fraction[k] * dz);
    above += profile.solid_fraction[k] * dz;
    if (result.pressure[k] > 0.0)
      result.inertial_number[k] = std::abs(profile.shear_rate[k]) * profile.mean_diameter[k] /
                                  std::sqrt(result.pressure[k] / intrinsic_density);
  }
  return result;
}

std::vector<double> shear_rate_profile(std::span<const double> velocity,
                                       std::span<const unsigned char> solid, double bin_width) {
  const std::size_t n = velocity.size();
  std::vector<double> rate(n, 0.0);
  for (std::size_t k = 0; k < n; ++k) {
    if (!solid[k]) continue;
    const bool below = k > 0 && solid[k - 1];
    const bool above = k + 1 < n && solid[k + 1];
    if (below && above)
      rate[k] = (velocity[k + 1] - velocity[k - 1]) / (2.0 * bin_width);
    else if (above)
      rate[k] = (velocity[k + 1] - velocity[k]) / bin_width;
    else if (below)
      rate[k] = (velocity[k] - velocity[k - 1]) / bin_width;
  }
  return rate;
}

}  // namespace polyseg::dem
