#pragma once
// Geometry of a chute bed in a DEM frame: the base, the solid-fraction profile and the free
// surface. Heights are z coordinates (m) of the frame; z is normal to the chute base.
//
// Base: the mean top, z_i + d_i / 2, of the fixed base particles (those whose type is in
// `base_types`): the level that the flowing grains rest on, averaged over the roughness.
// Without base types (e.g. CSV input) the caller gives the base height explicitly.
//
// Solid fraction: the exact volume of each sphere inside each horizontal slab (sphere-slab
// intersection, no point-particle binning) over the slab volume L_x L_y dz.
//
// Free surface: scanning the solid-fraction profile down from the top, the first height where
// it rises to half the bulk value (linear interpolation between bin centres); the bulk value
// is the median of the profile over the bins whose centres lie between `bulk_bottom` and the
// highest particle top, which excludes the base and the sparse saltating grains above the bed.
#include <span>
#include <vector>

#include "polyseg/dem/particles.hpp"

namespace polyseg::dem {

/// Volume of the part of a sphere (centre z_centre, radius r) between z = a and z = b.
double sphere_slab_volume(double z_centre, double radius, double a, double b);

/// Mean top of the base particles; throws SettingsError when no particle has a base type.
double base_height(const ParticleFrame& frame, std::span<const int> base_types);

/// True when the particle's type is one of `base_types`.
bool is_base_type(int type, std::span<const int> base_types);

struct SolidFractionProfile {
  double bottom = 0.0;      ///< z of the lower edge of the first bin
  double bin_width = 0.0;   ///< dz
  std::vector<double> phi;  ///< solid fraction per bin
  double centre(std::size_t bin) const {
    return bottom + (static_cast<double>(bin) + 0.5) * bin_width;
  }
};

/// Solid-fraction profile of the particles selected by `include` (same length as the frame,
/// empty = all) over [bottom, top) in bins of `bin_width`; area = L_x L_y of the cell.
SolidFractionProfile solid_fraction_profile(const ParticleFrame& frame,
                                            std::span<const unsigned char> include, double bottom,
                                            double top, double bin_width, double area);

/// Free-surface height of a profile (criterion above); bulk_bottom is typically the base plus
/// two mean diameters. Throws SettingsError when the profile has no bin above bulk_bottom or
/// no solid at all.
double free_surface_height(const SolidFractionProfile& profile, double bulk_bottom);

}  // namespace polyseg::dem
