/**
 * Private entry points of SkinningError.cxx (not installed) for kernels that have validated the
 * animation already and call them repeatedly (RigFit): the same computations as the public
 * functions, without their input checks or the figures the caller does not need.
 */
#ifndef animseg_SkinningEvaluation_h
#define animseg_SkinningEvaluation_h

#include "animseg/SkinningError.h"

#include <vector>

namespace animseg
{
/// The rigid-assignment transforms of ComputeSkinningError (its result.Transforms, segment-major)
/// without the residuals and error figures. Input as validated by ValidateSkinningInput.
Status FitSegmentTransforms(const Points& rest, const PoseList& frames, const Labels& segments,
  SkinningFit fit, int threads, std::vector<Transform34>& transforms);

/// EvaluateLinearBlendSkinning once its checks have passed (`threads` resolved, >= 1): input as
/// validated by ValidateSkinningInput, one row of `weights` per vertex, bone ids below the number
/// of bones and that number a whole multiple of the frames.
void EvaluateCheckedLinearBlendSkinning(const Points& rest, const PoseList& frames,
  const Labels& segments, const std::vector<Transform34>& bones, const SkinningWeights& weights,
  int threads, SkinningErrorResult& result);

/// What FitSkinningWeightsByMoments needs of the animation and the segmentation alone, prepared
/// once for fits that differ only in the bones (RigFit's alternations): the candidate bones of
/// each segment, the vertices in blocks of one segment and each block's positions over the frames.
struct MomentWeightFitLayout
{
  int NumberOfFrames = 0;
  std::vector<std::vector<int>> Candidates; ///< per segment id: it and its neighbours, sorted
  std::vector<int> Order;      ///< the vertices by segment, in vertex order within a segment
  std::vector<int> BlockStart; ///< blocks of Order (one segment, at most 128 vertices), then #V
  /// Per block of a segment with 2 candidates or more: 3k by its size, a column per vertex with
  /// its positions frame by frame (empty for the other blocks).
  std::vector<Eigen::MatrixXd> Targets;
};

/// The layout of FitSkinningWeightsByMoments for this animation and segmentation (`threads`
/// resolved). Input as validated by ValidateSkinningInput.
void PrepareMomentWeightFit(const PoseList& frames, const Labels& segments,
  const Triangles& triangles, int threads, MomentWeightFitLayout& layout);

/// FitSkinningWeights with each vertex's normal equations formed from frame sums instead of its
/// 3k by m prediction matrix P: (P^T P)_cd = [r; 1]^T (sum_f T_cf^T T_df) [r; 1], the 4 by 4 sums
/// once per segment, and P^T a from one product per block of a segment's vertices. The same
/// solve, fallback and influence limit; the same weights up to rounding (`threads` resolved).
/// `layout` from PrepareMomentWeightFit on the same animation and segmentation.
void FitSkinningWeightsByMoments(const Points& rest, const Labels& segments,
  const MomentWeightFitLayout& layout, const std::vector<Transform34>& bones, int maxInfluences,
  const SkinningWeights* previous, int threads, SkinningWeights& weights);
} // namespace animseg

#endif
