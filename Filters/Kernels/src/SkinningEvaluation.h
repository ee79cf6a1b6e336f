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

/// FitSkinningWeights with each vertex's normal equations formed from frame sums instead of its
/// 3k by m prediction matrix P: (P^T P)_cd = [r; 1]^T (sum_f T_cf^T T_df) [r; 1], the 4 by 4 sums
/// once per segment, and P^T a from one product per block of a segment's vertices. The same
/// solve, fallback and influence limit; the same weights up to rounding (`threads` resolved).
void FitSkinningWeightsByMoments(const Points& rest, const PoseList& frames,
  const Labels& segments, const Triangles& triangles, const std::vector<Transform34>& bones,
  int maxInfluences, const SkinningWeights* previous, int threads, SkinningWeights& weights);
} // namespace animseg

#endif
