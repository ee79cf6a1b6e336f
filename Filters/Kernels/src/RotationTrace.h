/**
 * @file   RotationTrace.h
 * @brief  The Kabsch maximum max_R trace(Rᵀ H) over rotations (det R = +1), shared by the rigid
 *         fit residuals of RigidFitStatistics and AffineFitStatistics, one matrix at a time or in
 *         SIMD batches. Internal header.
 */
#ifndef animseg_RotationTrace_h
#define animseg_RotationTrace_h

#include <Eigen/Core>

namespace animseg
{
/// Up to Capacity matrices H in lanes (structure of arrays), and their maximum rotation traces.
struct RotationTraceBatch
{
  static constexpr int Capacity = 64;
  double H[9][Capacity]; ///< H(r, c) of lane i in H[3 r + c][i]
  double Trace[Capacity];
};

/// Trace[i] = max over rotations R of trace(Rᵀ H_i) = s1 + s2 + sign(det H_i) s3 for lanes
/// 0..count−1 (count <= Capacity; s1 >= s2 >= s3 the singular values of H_i).
void MaxRotationTraces(RotationTraceBatch& batch, int count);

/// MaxRotationTraces of one matrix.
inline double MaxRotationTrace(const Eigen::Matrix3d& h)
{
  RotationTraceBatch batch;
  for (int r = 0; r < 3; ++r)
  {
    for (int c = 0; c < 3; ++c)
    {
      batch.H[3 * r + c][0] = h(r, c);
    }
  }
  MaxRotationTraces(batch, 1);
  return batch.Trace[0];
}
} // namespace animseg

#endif
