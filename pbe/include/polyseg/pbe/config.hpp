#pragma once
// Compile-time limits of the pbe core.
//
// Per-cell work (inversion, DQMOM source solve) runs on Eigen objects whose storage is sized
// at compile time by kMaxNodes, so the hot path never touches the heap.
#include <Eigen/Core>

namespace polyseg::pbe {

/// Largest number of quadrature nodes any routine accepts.
inline constexpr int kMaxNodes = 16;
/// Largest number of moments (2 kMaxNodes, plus one for the realizability of odd counts).
inline constexpr int kMaxMoments = 2 * kMaxNodes + 1;

/// Dynamic-size vectors and matrices with stack storage bounded by the limits above.
using NodeVector = Eigen::Matrix<double, Eigen::Dynamic, 1, Eigen::ColMajor, kMaxNodes, 1>;
using MomentVector = Eigen::Matrix<double, Eigen::Dynamic, 1, Eigen::ColMajor, kMaxMoments, 1>;
using SystemVector = Eigen::Matrix<double, Eigen::Dynamic, 1, Eigen::ColMajor, 2 * kMaxNodes, 1>;
using SystemMatrix = Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::ColMajor,
                                   2 * kMaxNodes, 2 * kMaxNodes>;

}  // namespace polyseg::pbe
