/**
 * @file   SkinningError.h
 * @brief  Skinning error (E_RMS, Kavan et al. 2010) of a segmentation of a mesh animation.
 *
 * Rigid assignment: every vertex follows the transform of its segment. Per segment s and frame f
 * the least-squares transform T_sf (3 by 4, rest -> frame) is fitted to the segment's vertices,
 * either a general affine map (Fit = Affine) or a rotation + translation (Fit = Rigid, Kabsch with
 * the reflection check). The reconstruction is a'_vf = T_{s(v) f} [r_v; 1] and
 *
 *     E_RMS = 1000 * ||A - A'||_F / sqrt(3 n k)
 *
 * over all n vertices and k frames; the scale-free variant multiplies it by 2 / d, d the rest
 * pose's bounding-box diagonal. Residuals are computed directly per vertex and frame (not from
 * sufficient statistics), so the per-point and per-frame errors are exact.
 *
 * Smooth weights (ComputeSmoothSkinningError): the fitted per-segment transforms are bones; each
 * vertex gets at most MaxInfluences non-negative weights summing to 1 over the bones of its own
 * segment and of the segments adjacent to it on the mesh, fitted by least squares over all frames;
 * the error is that of the linear-blend skin a'_vf = sum_b w_vb T_bf [r_v; 1].
 *
 * Degenerate segments (fewer than 4 affinely independent vertices: a single vertex, a collinear or
 * a coplanar set) are solved in the least-squares sense with the minimum-norm (pseudo-inverse)
 * solution: the linear part is fitted only in the directions the rest vertices span (eigenvalues of
 * the rest covariance below 1e-12 times the largest, or all of them for one vertex, are dropped),
 * the translation always fits the centroid exactly. The residual is then still the exact minimum.
 *
 * All kernels are deterministic for any thread count.
 */
#ifndef animseg_SkinningError_h
#define animseg_SkinningError_h

#include "animseg/Status.h"
#include "animseg/Types.h"

#include <vector>

namespace animseg
{
/// The per-segment transform model.
enum class SkinningFit
{
  Affine, ///< general 3 by 4 affine map (least squares), the E_RMS of the paper's comparisons
  Rigid   ///< rotation + translation (Kabsch, det(R) = +1)
};

/// A 3 by 4 transform [L | t] mapping a rest point r to L r + t.
using Transform34 = Eigen::Matrix<double, 3, 4>;

struct SkinningErrorOptions
{
  SkinningFit Fit = SkinningFit::Affine;
  int NumberOfThreads = 0; ///< 0 = library default
};

struct SkinningErrorResult
{
  double ERMS = 0.0;          ///< 1000 ||A - A'||_F / sqrt(3 n k)
  double ScaleFreeERMS = 0.0; ///< ERMS * 2 / BoundingBoxDiagonal
  double BoundingBoxDiagonal = 0.0; ///< of the rest pose
  /// Largest reconstruction distance ||a_vf - a'_vf|| over all vertices and frames, in mesh units
  /// (not scaled by 1000).
  double MaxError = 0.0;
  int MaxErrorVertex = -1; ///< where MaxError occurs
  int MaxErrorFrame = -1;
  int NumberOfSegments = 0; ///< max label + 1 (ids without vertices count as empty segments)
  /// k: E_RMS of each frame, 1000 sqrt(sum_v ||e_vf||^2 / (3 n)); ERMS^2 is the mean of squares.
  Eigen::VectorXd FrameERMS;
  /// #S: E_RMS of each segment over its vertices and all frames (0 for an empty id).
  Eigen::VectorXd SegmentERMS;
  /// #S: number of vertices of each segment.
  Eigen::VectorXi SegmentSize;
  /// #V: RMS error of each vertex over the frames, on the E_RMS scale:
  /// 1000 sqrt(sum_f ||e_vf||^2 / (3 k)); ERMS^2 is the mean of the squares.
  Eigen::VectorXd PointERMS;
  /// #S * k transforms, segment-major: Transforms[s * k + f] maps the rest pose of segment s to
  /// frame f (identity for an empty id).
  std::vector<Transform34> Transforms;
};

/// Rest pose bounding-box diagonal (0 for an empty point set).
double BoundingBoxDiagonal(const Points& rest);

/// Checks that `segments` has one id >= 0 per rest vertex and that every frame has #V rows.
Status ValidateSkinningInput(const Points& rest, const PoseList& frames, const Labels& segments);

/**
 * Rigid-assignment skinning error of a segmentation.
 * @param[in] rest      #V by 3 rest pose
 * @param[in] frames    k >= 1 frames, each #V by 3 (the rest pose is not a frame)
 * @param[in] segments  #V segment ids >= 0 (need not be compact)
 * @param[in] options   Fit and thread count
 * @param[out] result   errors and fitted transforms
 */
Status ComputeSkinningError(const Points& rest, const PoseList& frames, const Labels& segments,
  const SkinningErrorOptions& options, SkinningErrorResult& result);

/// Per-vertex skinning weights: up to MaxInfluences (bone, weight) pairs per vertex.
struct SkinningWeights
{
  /// #V by MaxInfluences bone (segment) ids, -1 in unused slots; used slots first, by
  /// decreasing weight (ties by bone id).
  Eigen::Matrix<int, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor> Bones;
  /// #V by MaxInfluences weights, >= 0, 0 in unused slots, each row sums to 1.
  Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor> Weights;
};

struct SmoothSkinningOptions
{
  SkinningFit Fit = SkinningFit::Affine; ///< bone model (the rigid-assignment fit of each segment)
  int MaxInfluences = 4;                 ///< 1..16
  int NumberOfThreads = 0;
};

/**
 * Smooth-weights (linear blend) skinning error. The bones are the transforms of
 * ComputeSkinningError with the same Fit. For each vertex v the candidate bones are its own
 * segment and every segment adjacent to it (sharing a mesh edge); the weights minimise
 * sum_f ||sum_b w_b T_bf [r_v;1] - a_vf||^2 subject to w >= 0, sum w = 1 (an exact active-set
 * solve of this small quadratic programme); when more than MaxInfluences weights are non-zero the
 * MaxInfluences largest are kept and the programme is solved again over them. A vertex whose
 * blended residual would exceed that of its own bone alone keeps weight 1 on its own bone, so the
 * smooth E_RMS never exceeds the rigid-assignment E_RMS.
 * @param[in] rest, frames, segments  as ComputeSkinningError
 * @param[in] triangles  #F by 3 mesh triangles (segment adjacency)
 * @param[out] result    errors of the blended skin (Transforms = the bones)
 * @param[out] weights   the fitted weights
 */
Status ComputeSmoothSkinningError(const Points& rest, const PoseList& frames,
  const Labels& segments, const Triangles& triangles, const SmoothSkinningOptions& options,
  SkinningErrorResult& result, SkinningWeights& weights);

/// The rotation R (det R = +1) maximising trace(R X^T) for a 3 by 3 cross-covariance
/// X = sum w (y - mean y)(x - mean x)^T: the Kabsch solution with the reflection check.
Eigen::Matrix3d KabschRotation(const Eigen::Matrix3d& crossCovariance);

/**
 * The weight fit of ComputeSmoothSkinningError for given bones (e.g. bones refitted by an
 * alternation, RigFit.h): per vertex, the candidates are the bones of its own segment and of the
 * segments adjacent to it; the same active-set solve, influence limit and own-bone fallback.
 * @param[in] rest, frames, segments  as ComputeSkinningError (validated by the caller)
 * @param[in] triangles      #F by 3 (indices checked by the caller)
 * @param[in] bones          (max segment id + 1) * k transforms, segment-major (bone = segment id)
 * @param[in] maxInfluences  1..16
 * @param[in] previous       optional weights over the same candidates: a vertex keeps them when
 *                           they fit better under `bones` than the new solve (so that alternating
 *                           bones and weights never increases the error), nullptr for none
 * @param[out] weights       #V by maxInfluences
 */
void FitSkinningWeights(const Points& rest, const PoseList& frames, const Labels& segments,
  const Triangles& triangles, const std::vector<Transform34>& bones, int maxInfluences,
  const SkinningWeights* previous, int numberOfThreads, SkinningWeights& weights);

/**
 * The errors of the linear-blend skin a'_vf = sum_b w_vb T_bf [r_v; 1] (direct residuals; the
 * figures of ComputeSmoothSkinningError). SegmentERMS and SegmentSize group the vertices by
 * `segments`; result.Transforms is left untouched.
 * @param[in] bones    B * k transforms, bone-major, B > every bone id in `weights`
 * @param[in] weights  per-vertex bones (-1 = unused slot) and weights
 */
Status EvaluateLinearBlendSkinning(const Points& rest, const PoseList& frames,
  const Labels& segments, const std::vector<Transform34>& bones, const SkinningWeights& weights,
  int numberOfThreads, SkinningErrorResult& result);
} // namespace animseg

#endif
