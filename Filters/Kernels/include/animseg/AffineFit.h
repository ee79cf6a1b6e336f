/**
 * @file   AffineFit.h
 * @brief  Sufficient statistics of vertex trajectories for least-squares affine fits
 *         (rest pose -> every frame), their merge, the fitted transforms and the exact residual.
 *
 * For a set S of vertices with rest coordinates x_v (homogeneous x̃_v = [x_v; 1]) and positions
 * y_{v,f} in frame f, the least-squares affine fit of frame f is the 3x4 transform T_f minimising
 * Σ_v w_v ‖y_{v,f} − T_f x̃_v‖². Everything about these fits is determined by the moments
 *   Σ w x̃x̃ᵀ (4x4),  Σ w x̃ y_fᵀ (4x3 per frame),  Σ w ‖y_f‖² (per frame),
 * and the moments of a union of disjoint sets are the sums of the sets' moments.
 *
 * Numerics. The raw moments are never formed during computation: the statistics are stored in
 * centred form (total weight W, mean rest position x̄, mean position ȳ_f of each frame,
 * Sxx = Σ w (x−x̄)(x−x̄)ᵀ, Sxy_f = Σ w (x−x̄)(y_f−ȳ_f)ᵀ, Syy_f = Σ w ‖y_f−ȳ_f‖²), which removes
 * the translation part from the cancellation Syy − explained. Adding a vertex is Welford's update,
 * merging is the pairwise (Chan–Golub–LeVeque) update; both are exactly the sum of the raw moments
 * in exact arithmetic (the raw moments can be read back with HomogeneousMoment(),
 * CrossMoment(), SquaredNorm() for checks). Memory: 13 doubles per frame + 13 per set.
 *
 * Rank deficiency. With fewer than 4 affinely independent rest positions (1, 2 or 3 vertices,
 * collinear or coplanar sets) Sxx is singular and the best fit is not unique. The residual of the
 * best fit is still unique; it is computed with the Moore–Penrose pseudo-inverse of Sxx
 * (eigen-decomposition; eigenvalues ≤ RelativeRankTolerance() · max eigenvalue are treated as
 * zero, and Sxx = 0 means a purely translational fit), and Solve() returns the minimum-norm
 * linear part (the transform that changes nothing along the missing rest directions beyond what
 * the data determine). A set of 1, 2 or 3 vertices (in general position) therefore has residual
 * 0, and the merge cost of two sets is always well defined.
 */
#ifndef animseg_AffineFit_h
#define animseg_AffineFit_h

#include "animseg/Status.h"
#include "animseg/Types.h"

#include <Eigen/Core>

#include <algorithm>
#include <vector>

namespace animseg
{
class Trajectories;

/// One 3x4 affine transform per frame: y ≈ T.leftCols<3>() * x + T.col(3).
using AffineTransforms = std::vector<Eigen::Matrix<double, 3, 4>>;

/// Sufficient statistics of a (weighted) set of vertex trajectories for the per-frame
/// least-squares affine fits from the rest pose. Default-constructed: zero frames, empty.
class AffineFitStatistics
{
public:
  AffineFitStatistics() = default;
  /// An empty set for an animation of `numberOfFrames` frames.
  explicit AffineFitStatistics(int numberOfFrames);

  int NumberOfFrames() const { return this->Frames; }
  /// Total weight (the number of vertices for unit weights).
  double Weight() const { return this->W; }
  bool IsEmpty() const { return this->W <= 0.0; }
  /// Empties the set, keeping the frame count.
  void Clear();

  /// Adds vertex `vertex` of the animation (rest row and the row of every frame) with weight w>0.
  /// @param[in] rest    #V by 3 rest coordinates
  /// @param[in] frames  #frames poses, each #V by 3 (at least NumberOfFrames() of them)
  void AddVertex(int vertex, const Points& rest, const PoseList& frames, double weight = 1.0);
  /// The same from stored trajectories (`scratch`: see Trajectories::Of).
  void AddVertex(int vertex, const Trajectories& trajectories, std::vector<double>& scratch,
    double weight = 1.0);

  /// Adds one trajectory: rest position `x` and `positions` (NumberOfFrames() × 3 doubles,
  /// frame after frame).
  void AddTrajectory(const Eigen::Vector3d& x, const double* positions, double weight = 1.0);

  /// Removes vertex `vertex` (added before with the same weight): the exact inverse of
  /// AddVertex (Welford downdate; removing the last vertex empties the set). Used by the
  /// boundary refinement to move single vertices; accurate while the set stays much larger than
  /// the removed part.
  void RemoveVertex(int vertex, const Points& rest, const PoseList& frames, double weight = 1.0);
  void RemoveVertex(int vertex, const Trajectories& trajectories, std::vector<double>& scratch,
    double weight = 1.0);
  /// The inverse of AddTrajectory.
  void RemoveTrajectory(const Eigen::Vector3d& x, const double* positions, double weight = 1.0);

  /// this ← this ∪ other (the sets are assumed disjoint; the frame counts must match).
  void Merge(const AffineFitStatistics& other);

  /// Σ_f min_T Σ_v w ‖y_{v,f} − T x̃_v‖²: the residual of the best affine fits (≥ 0).
  double Residual() const;
  /// The residual of the best fits of each frame (#frames, sums to Residual()).
  Eigen::VectorXd FrameResiduals() const;
  /// Residual() of this ∪ other without forming the union (O(frames), no allocation).
  static double MergedResidual(const AffineFitStatistics& a, const AffineFitStatistics& b);

  /// Σ_f min over rotations R and translations t of Σ_v w ‖y_{v,f} − R x_v − t‖² (det R = +1,
  /// Kabsch): the residual of the best RIGID fits, from the same moments (≥ Residual()).
  double RigidResidual() const;
  /// RigidResidual() of this ∪ other without forming the union (O(frames), no allocation).
  static double MergedRigidResidual(const AffineFitStatistics& a, const AffineFitStatistics& b);

  /// The best per-frame transforms (minimum-norm linear part when rank deficient; an empty set
  /// gives identity transforms).
  void Solve(AffineTransforms& transforms) const;

  ///@{
  /// The raw moments, for checks: Σ w x̃x̃ᵀ, Σ w x̃ y_fᵀ, Σ_f Σ w ‖y_f‖².
  Eigen::Matrix4d HomogeneousMoment() const;
  Eigen::Matrix<double, 4, 3> CrossMoment(int frame) const;
  double SquaredNorm() const;
  ///@}

  /// Eigenvalues of Sxx at or below this fraction of the largest are treated as zero (1e-12).
  static double RelativeRankTolerance() { return 1e-12; }

  /// Statistics of every segment, computed in two passes (means, then centred products) in a
  /// fixed vertex order, parallel over frames: identical for any thread count.
  /// @param[in] rest    #V by 3
  /// @param[in] frames  #frames poses, #V by 3 each
  /// @param[in] labels  #V segment ids in [0, numberOfSegments)
  /// @param[out] statistics  numberOfSegments entries (segments without vertices are empty)
  static Status ComputeSegments(const Points& rest, const PoseList& frames, const Labels& labels,
    int numberOfSegments, std::vector<AffineFitStatistics>& statistics, int numberOfThreads = 0);
  /// The same from stored trajectories (same results).
  static Status ComputeSegments(const Trajectories& trajectories, const Labels& labels,
    int numberOfSegments, std::vector<AffineFitStatistics>& statistics, int numberOfThreads = 0);
  ///@{
  /// ComputeSegments frame by frame, for frames that arrive one at a time (identical results):
  /// BeginSegments sets the rest part of every segment (weights, means, Sxx) for
  /// `numberOfFrames` frames; AddSegmentsFrame then fills frame `frame` from its pose (#V by 3),
  /// concurrently for different frames (each call its own `buffer`).
  static Status BeginSegments(const Points& rest, const Labels& labels, int numberOfSegments,
    int numberOfFrames, std::vector<AffineFitStatistics>& statistics);
  static void AddSegmentsFrame(int frame, const Points& pose, const Points& rest,
    const Labels& labels, std::vector<AffineFitStatistics>& statistics,
    std::vector<double>& buffer);
  /// After BeginSegments: every frame of the stored trajectories at once, read vertex by vertex
  /// (identical to AddSegmentsFrame for each frame, without gathering the frames).
  static void AddSegmentsTrajectories(const Trajectories& trajectories, const Labels& labels,
    std::vector<AffineFitStatistics>& statistics, int numberOfThreads = 0);
  ///@}

  /// The memory of one set's statistics for `numberOfFrames` frames, in bytes: 13 doubles per
  /// frame and 13 for the rest part (weight, mean, Sxx), without the vector's own few bytes.
  static double SizeInBytes(int numberOfFrames)
  {
    return static_cast<double>(sizeof(double)) * Stride * (std::max(0, numberOfFrames) + 1.0);
  }

  /// The per-frame entries (13 doubles per frame), for sums over processes of statistics whose
  /// frames were added on different processes (zero where not added); the rest part must agree.
  std::vector<double>& FrameData() { return this->Data; }

private:
  // Per frame f, Data[13 f + 0..2] = ȳ_f, [3..11] = Sxy_f (row-major 3x3: row i = rest coord i),
  // [12] = Syy_f.
  static constexpr int Stride = 13;
  int Frames = 0;
  double W = 0.0;
  Eigen::Vector3d MeanX = Eigen::Vector3d::Zero();
  Eigen::Matrix3d Sxx = Eigen::Matrix3d::Zero();
  std::vector<double> Data;

  friend struct AffineFitAccess;
};

/// Checks that `rest` and every frame have the same number of rows and that there is a frame.
Status CheckTrajectories(const Points& rest, const PoseList& frames);

/// Σ_f ‖y_{v,f} − T_f x̃_v‖² of vertex `vertex` under the given per-frame transforms.
double VertexResidual(
  int vertex, const Points& rest, const PoseList& frames, const AffineTransforms& transforms);
/// The same for one trajectory: rest position `x` and `trajectory` (the positions frame after
/// frame, e.g. Trajectories::Of), over the first `numberOfFrames` transforms.
double VertexResidual(const Eigen::Vector3d& x, const double* trajectory, size_t numberOfFrames,
  const AffineTransforms& transforms);
///@{
/// The same, summed only until the sum reaches `bound` (then that partial sum, ≥ bound, is
/// returned): the terms are non-negative, so whether the residual is below `bound` is decided
/// exactly, and a residual below it is the full one. For float32 trajectories (Trajectories::Read)
/// the positions are converted one by one (exact), the result the same as from doubles.
double VertexResidual(const Eigen::Vector3d& x, const double* trajectory, size_t numberOfFrames,
  const AffineTransforms& transforms, double bound);
double VertexResidual(const Eigen::Vector3d& x, const float* trajectory, size_t numberOfFrames,
  const AffineTransforms& transforms, double bound);
///@}
} // namespace animseg

#endif
