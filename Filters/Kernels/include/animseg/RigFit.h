/**
 * @file   RigFit.h
 * @brief  A skinning rig from a segmentation: one rigid bone per segment, smooth weights with at
 *         most MaxInfluences bones per vertex, a bone hierarchy and joint positions.
 *
 * Bones. Bone i is the i-th non-empty segment id in increasing order (BoneSegment). Its initial
 * transform per frame is the segment's Kabsch fit (ComputeSkinningError, Fit = Rigid).
 * Weights. FitSkinningWeights (SkinningError.h): per vertex, <= MaxInfluences non-negative weights
 * summing to 1 over the bones of its own and the adjacent segments (its normal equations formed
 * from per-segment frame sums: the same weights up to rounding).
 * Alternations (NumberOfIterations, as in SSDR, Le & Deng 2012): every bone's rigid transform is
 * refitted per frame given the weights and the other bones (weighted Kabsch on the residual
 * targets q_v = a_vf - sum_{c != b} w_vc T_cf r_v with weights w_vb^2, bones in id order,
 * Gauss-Seidel), then the weights given the bones (a vertex keeps its old weights when they fit
 * better). Both steps are exact minimisations of their block, and the best state seen is kept, so
 * the error never increases.
 * Hierarchy. The segments' adjacency graph weighted by the rest-pose length of their shared
 * boundary (mesh edges between them); the parents are those of a maximum spanning tree grown from
 * the root (Prim, ties to the smaller bone id), the root being the largest segment unless given.
 * Pieces of the mesh not connected to the root's piece hang from the root (no shared boundary).
 * Joint of a bone: the centroid of the rest vertices on the edges it shares with its parent; the
 * root's (and a piece's top bone's) joint is the centroid of its vertices.
 * The error figures are EvaluateLinearBlendSkinning's (the evaluation code). Deterministic for
 * any thread count.
 */
#ifndef animseg_RigFit_h
#define animseg_RigFit_h

#include "animseg/SkinningError.h"
#include "animseg/Status.h"
#include "animseg/Types.h"

#include <vector>

namespace animseg
{
struct RigFitOptions
{
  int MaxInfluences = 4;      ///< 1..16
  int NumberOfIterations = 5; ///< bone/weight alternations after the initial fit, >= 0
  int RootSegment = -1;       ///< segment id of the root bone; -1: the largest segment
  /// Expected number of bones (0: one per non-empty segment, whatever their number). An error
  /// when the segmentation has a different number of non-empty segments.
  int NumberOfBones = 0;
  int NumberOfThreads = 0; ///< 0 = library default
};

struct RigFitResult
{
  int NumberOfBones = 0;
  std::vector<int> BoneSegment; ///< B: the segment id of each bone
  std::vector<int> Parent;      ///< B: parent bone, -1 for the root
  int Root = 0;                 ///< the root bone
  /// B by 3: rest position of each bone's joint.
  Eigen::Matrix<double, Eigen::Dynamic, 3, Eigen::RowMajor> Joints;
  /// B * k rigid transforms (rotation, det +1, and translation), bone-major: Transforms[b * k + f]
  /// maps the rest pose to frame f.
  std::vector<Transform34> Transforms;
  SkinningWeights Weights; ///< per-vertex bone indices (0..B-1, -1 unused) and weights
  SkinningErrorResult Error; ///< of the returned rig (Transforms = the bones)
  /// E_RMS of the initial fit, then after each alternation (bones and weights).
  std::vector<double> IterationERMS;
  int BestIteration = 0; ///< index into IterationERMS of the returned rig
};

/**
 * Fits the rig.
 * @param[in] rest       #V by 3 rest pose
 * @param[in] frames     k >= 2 frames, #V by 3 each
 * @param[in] triangles  #F by 3 mesh triangles
 * @param[in] segments   #V segment ids >= 0 (need not be compact)
 * @param[out] result    the rig
 * Errors: bad sizes or ids, fewer than 2 frames, MaxInfluences out of range, negative
 * NumberOfIterations, a RootSegment without vertices, a NumberOfBones the segmentation does not
 * have.
 */
Status FitRig(const Points& rest, const PoseList& frames, const Triangles& triangles,
  const Labels& segments, const RigFitOptions& options, RigFitResult& result);
} // namespace animseg

#endif
