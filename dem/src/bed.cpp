#include "polyseg/dem/bed.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <string>

#include "polyseg/dem/errors.hpp"

namespace polyseg::dem {

double sphere_slab_volume(double z_centre, double radius, double a, double b) {
  const double lo = std::max(a, z_centre - radius) - z_centre;
  const double hi = std::min(b, z_centre + radius) - z_centre;
  if (hi <= lo) return 0.0;
  // V = pi * integral_lo^hi (r^2 - s^2) ds: the area of the circular cross-section at s.
  const double r2 = radius * radius;
  return std::numbers::pi * ((r2 * hi - hi * hi * hi / 3.0) - (r2 * lo - lo * lo * lo / 3.0));
}

bool is_base_type(int type, std::span<const int> base_types) {
  return std::find(base_types.begin(), base_types.end(), type) != base_types.end();
}

double base_height(const ParticleFrame& frame, std::span<const int> base_types) {
  double sum = 0.0;
  std::size_t count = 0;
  for (std::size_t i = 0; i < frame.size(); ++i) {
    if (!is_base_type(frame.type[i], base_types)) continue;
    sum += frame.z[i] + 0.5 * frame.diameter[i];
    ++count;
  }
  if (count == 0) {
    std::string types;
    for (int type : base_types) {
      if (!types.empty()) types += ',';
      types += std::to_string(type);
    }
    throw SettingsError("base_types: no particle of type {" + types +
                        "} in the frame at t = " + std::to_string(frame.time) +
                        " s; give the base particles' types or an explicit base_height");
  }
  return sum / static_cast<double>(count);
}

SolidFractionProfile solid_fraction_profile(const ParticleFrame& frame,
                                            std::span<const unsigned char> include, double bottom,
                                            double top, double bin_width, double area) {
  if (!(bin_width > 0.0) || !(top > bottom) || !(area > 0.0))
    throw SettingsError("solid_fraction_profile: need bin_width > 0, top > bottom and area > 0");
  if (!include.empty() && include.size() != frame.size())
    throw SettingsError(
        "solid_fraction_profile: the include mask must have one entry per particle");
  SolidFractionProfile profile;
  profile.bottom = bottom;
  profile.bin_width = bin_width;
  const auto bins = static_cast<std::size_t>(std::ceil((top - bottom) / bin_width));
  profile.phi.assign(bins, 0.0);
  for (std::size_t i = 0; i < frame.size(); ++i) {
    if (!include.empty() && !include[i]) continue;
    const double radius = 0.5 * frame.diameter[i];
    const double first = std::floor((frame.z[i] - radius - bottom) / bin_width);
    const double last = std::floor((frame.z[i] + radius - bottom) / bin_width);
    for (double k = std::max(first, 0.0); k <= std::min(last, static_cast<double>(bins) - 1.0);
         ++k) {
      const double a = bottom + k * bin_width;
      profile.phi[static_cast<std::size_t>(k)] +=
          sphere_slab_volume(frame.z[i], radius, a, a + bin_width);
    }
  }
  for (double& phi : profile.phi) phi /= area * bin_width;
  return profile;
}

double free_surface_height(const SolidFractionProfile& profile, double bulk_bottom) {
  const auto& phi = profile.phi;
  std::size_t top_bin = phi.size();
  while (top_bin > 0 && phi[top_bin - 1] <= 0.0) --top_bin;
  if (top_bin == 0) throw SettingsError("free_surface_height: the solid-fraction profile is empty");
  std::vector<double> bulk;
  for (std::size_t k = 0; k < top_bin; ++k)
    if (profile.centre(k) >= bulk_bottom) bulk.push_back(phi[k]);
  if (bulk.empty())
    throw SettingsError("free_surface_height: no solid above the bulk bottom z = " +
                        std::to_string(bulk_bottom) + " m");
  std::nth_element(bulk.begin(), bulk.begin() + bulk.size() / 2, bulk.end());
  const double half = 0.5 * bulk[bulk.size() / 2];
  for (std::size_t k = top_bin; k-- > 0;) {
    if (phi[k] < half) continue;
    const double above = k + 1 < phi.size() ? phi[k + 1] : 0.0;
    return profile.centre(k) + (phi[k] - half) / (phi[k] - above) * profile.bin_width;
  }
  return profile.centre(0);
}

}  // namespace polyseg::dem
