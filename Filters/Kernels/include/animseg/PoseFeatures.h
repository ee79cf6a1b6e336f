/**
 * @file   PoseFeatures.h
 * @brief  Per-pose deformation features (paper §3.1): rotation angle, rotation vector, stretch
 *         and displacement, per triangle and per vertex.
 *
 * Per triangle (see DeformationGradient.h): the polar decomposition Q = R S of the deformation
 * gradient against the rest pose gives
 *   - RotationAngle   the angle of R, in [0, pi] radians (the paper's feature),
 *   - RotationVector  the axis-angle vector of R (angle times unit axis, 3 components),
 *   - Stretch         ||S - I||_F (0 for a rigid motion).
 * Per vertex, each is the area-weighted mean over the incident triangles, the weights being the
 * REST-pose triangle areas (so the weights are the same for every pose and the per-vertex value
 * depends only on the deformation). The rotation vector is averaged component-wise (a plain
 * area-weighted mean of the axis-angle vectors, not a rotation average): exact where the incident
 * triangles rotate alike, and a smooth blend at joints; near an angle of pi the axis-angle
 * representation wraps (v and -v describe nearly the same rotation), so means there can cancel.
 * The per-vertex RotationAngle is the mean of the triangles' angles (not the angle of the mean
 * vector).
 *   - Displacement    pose minus rest position of each vertex (3 components; per vertex only, no
 *     triangle value is defined for it).
 *
 * ComputePoseFeatures needs only the rest pose (as a DeformationGradientRest, built once) and
 * one pose, so that poses can be streamed; ComputePoseFeaturesForPoses runs many poses in
 * parallel (OpenMP over poses). Results are bit-identical for any thread count: every triangle
 * and vertex value is computed by one thread in a fixed order.
 */
#ifndef animseg_PoseFeatures_h
#define animseg_PoseFeatures_h

#include "animseg/DeformationGradient.h"
#include "animseg/Status.h"
#include "animseg/Types.h"

#include <Eigen/Core>

#include <vector>

namespace animseg
{
/// Which features to compute (defaults: the rotation angle only, per vertex).
struct PoseFeatureSelection
{
  bool RotationAngle = true;
  bool RotationVector = false;
  bool Stretch = false;
  bool Displacement = false;
  /// Also keep the per-triangle values (TriangleRotationAngle, ...); otherwise they are freed.
  bool PerTriangle = false;
};

/// The features of one pose. Members that were not selected are empty (0 rows).
struct PoseFeatureValues
{
  Eigen::VectorXd RotationAngle; ///< #V, radians
  Points RotationVector;         ///< #V by 3, axis times angle (radians)
  Eigen::VectorXd Stretch;       ///< #V
  Points Displacement;           ///< #V by 3, pose minus rest
  Eigen::VectorXd TriangleRotationAngle; ///< #F (only with PerTriangle)
  Points TriangleRotationVector;         ///< #F by 3 (only with PerTriangle)
  Eigen::VectorXd TriangleStretch;       ///< #F (only with PerTriangle)
};

/**
 * Precomputed per-mesh data of the features: the rest frames of DeformationGradientRest and, per
 * vertex, the incident triangles with their normalised rest-area weights (CSR).
 */
class PoseFeatureRest
{
public:
  /// @param[in] rest  #V by 3 rest pose;  @param[in] triangles  #F by 3.
  /// Errors: see DeformationGradientRest::Build (zero-area rest triangle named), or a vertex
  /// used by no triangle (its per-vertex feature would be undefined).
  Status Build(const Points& rest, const Triangles& triangles);

  const DeformationGradientRest& Gradients() const { return this->Rest; }
  int NumberOfVertices() const { return this->Rest.NumberOfVertices(); }
  int NumberOfTriangles() const { return this->Rest.NumberOfTriangles(); }

  /// Area-weighted mean per vertex of a per-triangle quantity: out (#V by C) from in (#F by C).
  template <class In, class Out>
  void TrianglesToVertices(const In& in, Out& out) const;

private:
  DeformationGradientRest Rest;
  std::vector<int> Offsets;     ///< #V + 1
  std::vector<int> Incident;    ///< incident triangle ids
  std::vector<double> Weights;  ///< their rest areas divided by the vertex's total
};

/**
 * Features of one pose against the rest pose.
 * @param[in]  rest       the precomputed rest pose
 * @param[in]  pose       #V by 3 pose coordinates (same vertex order as the rest pose)
 * @param[in]  selection  which features
 * @param[out] values     the features (unselected members empty); allocations are reused when
 *   `values` already has the right sizes
 * @param[in]  numberOfThreads  threads over the triangles (0: library default)
 * @return an error for a wrong vertex count or non-finite coordinates (naming the vertex)
 */
Status ComputePoseFeatures(const PoseFeatureRest& rest, const Points& pose,
  const PoseFeatureSelection& selection, PoseFeatureValues& values, int numberOfThreads = 0);

/// Convenience overload that builds the rest data first (use PoseFeatureRest for many poses).
Status ComputePoseFeatures(const Points& rest, const Points& pose, const Triangles& triangles,
  const PoseFeatureSelection& selection, PoseFeatureValues& values, int numberOfThreads = 0);

/**
 * Features of many poses, OpenMP over poses (each pose on one thread, so results are identical
 * for any thread count). On failure the error names the pose ("pose 3: ...").
 * @param[out] values  one entry per pose
 */
Status ComputePoseFeaturesForPoses(const PoseFeatureRest& rest, const PoseList& poses,
  const PoseFeatureSelection& selection, std::vector<PoseFeatureValues>& values,
  int numberOfThreads = 0);

// ---------------------------------------------------------------------------------------------
template <class In, class Out>
void PoseFeatureRest::TrianglesToVertices(const In& in, Out& out) const
{
  // One pass over each vertex's triangles for all columns; each column's sum still runs over
  // the triangles in order from 0.0, in a local variable for up to 3 columns (the compiler
  // reloads and stores an output entry at every triangle).
  const int n = this->NumberOfVertices();
  const Eigen::Index columns = in.cols();
  out.resize(n, columns);
  constexpr Eigen::Index localColumns = 3;
  for (int v = 0; v < n; ++v)
  {
    if (columns <= localColumns)
    {
      double sum[localColumns] = { 0.0, 0.0, 0.0 };
      for (int k = this->Offsets[v]; k < this->Offsets[v + 1]; ++k)
      {
        const double weight = this->Weights[k];
        const int triangle = this->Incident[k];
        for (Eigen::Index c = 0; c < columns; ++c)
        {
          sum[c] += weight * in(triangle, c);
        }
      }
      for (Eigen::Index c = 0; c < columns; ++c)
      {
        out(v, c) = sum[c];
      }
      continue;
    }
    for (Eigen::Index c = 0; c < columns; ++c)
    {
      out(v, c) = 0.0;
    }
    for (int k = this->Offsets[v]; k < this->Offsets[v + 1]; ++k)
    {
      const double weight = this->Weights[k];
      const int triangle = this->Incident[k];
      for (Eigen::Index c = 0; c < columns; ++c)
      {
        out(v, c) += weight * in(triangle, c);
      }
    }
  }
}
} // namespace animseg

#endif
