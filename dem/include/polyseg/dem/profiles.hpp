#pragma once
// Time-averaged flow profiles over the bed depth (for the mu(I) comparison, thesis Fig. 5.12).
//
// Per bin of height above the base, over all accumulated frames:
//   solid fraction  phi(z)   = sum_frames sum_i V_i(z) / (n_frames L_x L_y dz),
//   velocity        u(z)     = sum_frames sum_i V_i(z) v_x,i / sum_frames sum_i V_i(z),
// with V_i(z) the volume of sphere i inside the bin (a volume-weighted, i.e. mass-weighted,
// coarse graining, so a sphere spanning several bins contributes to each). The shear rate is
// du/dz by central differences (one-sided at the ends and next to bins without solid, zero
// where there is no solid on either side). Fixed base particles are excluded. The local mean
// diameter is volume-weighted the same way, d(z) = sum V_i(z) d_i / sum V_i(z).
//
// For the mu(I) comparison of a steady flow down an incline theta (thesis Eqs. 2.41, 5.28):
// the pressure from the weight of the solid above, p(z) = rho* g cos(theta) int_z^h phi dz'
// (the bin's own half included), and the inertial number I = |gamma_dot| d / sqrt(p / rho*);
// in steady flow mu(I(z)) = tan(theta) at every depth (momentum balance).
#include <span>
#include <vector>

#include "polyseg/dem/particles.hpp"

namespace polyseg::dem {

struct FlowProfile {
  std::vector<double> height;          ///< bin centres, m above the base
  std::vector<double> velocity;        ///< u_x, m/s
  std::vector<double> solid_fraction;  ///< -
  std::vector<double> shear_rate;      ///< du_x/dz, 1/s
  std::vector<double> mean_diameter;   ///< m (0 where there is no solid)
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
  std::vector<double> volume_, momentum_, diameter_;
  std::size_t frames_ = 0;
};

struct RheologyProfile {
  std::vector<double> pressure;         ///< Pa
  std::vector<double> inertial_number;  ///< - (0 where p = 0)
};

/// Pressure and inertial number of a time-averaged profile (rule above); inclination in rad.
RheologyProfile rheology_profile(const FlowProfile& profile, double inclination,
                                 double intrinsic_density, double gravity);

/// du/dz of a profile sampled at equally spaced heights (rule above); `solid` marks bins
/// that hold solid.
std::vector<double> shear_rate_profile(std::span<const double> velocity,
                                       std::span<const unsigned char> solid, double bin_width);

}  // namespace polyseg::dem
