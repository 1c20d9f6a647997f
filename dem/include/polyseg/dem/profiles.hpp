#pragma once
// Time-averaged flow profiles over the bed depth (for the mu(I) comparison, thesis Fig. 5.12).
//
// Per bin of height above the base, over all accumulated frames:
//   solid fraction  phi(z)   = sum_frames sum_i V_i(z) / (n_frames L_x L_y dz),
//   velocity        u(z)     = sum_frames sum_i V_i(z) v_x,i / sum_frames sum_i V_i(z),
// with V_i(z) the volume of sphere i inside the bin (a volume-weighted, i.e. mass-weighted,
// coarse graining, so a sphere spanning several bins contributes to each). The shear rate is
// du/dz by central differences (one-sided at the ends and next to bins without solid, zero
// where there is no solid on either side). Fixed base particles are excluded.
#include <span>
#include <vector>

#include "polyseg/dem/particles.hpp"

namespace polyseg::dem {

struct FlowProfile {
  std::vector<double> height;          ///< bin centres, m above the base
  std::vector<double> velocity;        ///< u_x, m/s
  std::vector<double> solid_fraction;  ///< -
  std::vector<double> shear_rate;      ///< du_x/dz, 1/s
  std::size_t frames = 0;
};

class ProfileAccumulator {
 public:
  /// Bins [0, height) above the base of width bin_width; area = L_x L_y. Throws
  /// SettingsError on non-positive arguments.
  ProfileAccumulator(double height, double bin_width, double area);

  /// Adds one frame; is_base marks particles to skip (same length as the frame or empty).
  void add(const ParticleFrame& frame, std::span<const unsigned char> is_base, double base);

  FlowProfile result() const;
  std::size_t frames() const { return frames_; }

 private:
  double bin_width_, area_;
  std::vector<double> volume_, momentum_;
  std::size_t frames_ = 0;
};

/// du/dz of a profile sampled at equally spaced heights (rule above); `solid` marks bins
/// that hold solid.
std::vector<double> shear_rate_profile(std::span<const double> velocity,
                                       std::span<const unsigned char> solid, double bin_width);

}  // namespace polyseg::dem
