/**
 * @file   RotationTrace.h
 * @brief  The Kabsch maximum max_R trace(Rᵀ H) over rotations (det R = +1), shared by the rigid
 *         fit residuals of RigidFitStatistics and AffineFitStatistics. Internal header.
 */
#ifndef animseg_RotationTrace_h
#define animseg_RotationTrace_h

#include <Eigen/Dense>

#include <algorithm>
#include <cmath>

namespace animseg
{
/// max over rotations R of trace(Rᵀ H) = s1 + s2 + sign(det H) s3 (H's singular values
/// descending; the same for Hᵀ).
inline double MaxRotationTrace(const Eigen::Matrix3d& h)
{
  Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> eig;
  eig.computeDirect(h.transpose() * h, Eigen::EigenvaluesOnly);
  const Eigen::Vector3d l = eig.eigenvalues(); // ascending
  const double s0 = std::sqrt(std::max(0.0, l[0]));
  const double s1 = std::sqrt(std::max(0.0, l[1]));
  const double s2 = std::sqrt(std::max(0.0, l[2]));
  return s2 + s1 + (h.determinant() < 0.0 ? -s0 : s0);
}
} // namespace animseg

#endif
