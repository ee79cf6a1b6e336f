/**
 * @file   RigidFitStatistics.h
 * @brief  Additive sufficient statistics of the rigid fits (rotation + translation, det R = +1)
 *         from the rest pose to every frame, for many segments at once, filled frame by frame.
 *
 * One flat block per segment: [n, Σr (3), Σ‖r‖², Σ_f Σ‖a_f‖², then per frame Σa_f (3),
 * Σ a_f rᵀ (9, row-major) and Σ‖a_f‖²], with r the rest position centred on the rest pose's
 * centroid and a_f the frame-f position centred on frame f's centroid (limits the cancellation).
 * The rigid residual of a segment, min over R, t of Σ_v Σ_f ‖y − R x − t‖², follows in O(frames)
 * (Kabsch through the singular values of the centred cross moment), and the statistics of a union
 * of disjoint segments are the sums. Used by the bottom-up baseline (GlobalSegmentation.h); the
 * motion merge's rigid cost takes the same residual from its affine statistics
 * (AffineFitStatistics::RigidResidual), which hold the moments it needs.
 *
 * Frame by frame: Begin sets the rest part, AddFrame fills one frame (calls for different frames
 * may run concurrently, and the frames may come from different processes: FrameData is a plain
 * array whose per-frame parts can be summed), Finish totals Σ‖a_f‖² over the frames in frame
 * order. Every sum is in vertex order, so the result does not depend on the order or the thread
 * that the frames come in. Memory: 6 + 13 #frames doubles per segment.
 */
#ifndef animseg_RigidFitStatistics_h
#define animseg_RigidFitStatistics_h

#include "animseg/Status.h"
#include "animseg/Types.h"

#include <vector>

namespace animseg
{
class RigidFitStatistics
{
public:
  /// The rest part of `numberOfSegments` segments (labels #V in [0, numberOfSegments)) of an
  /// animation of `numberOfFrames` (≥ 1) frames; the frame parts zero.
  Status Begin(
    const Points& rest, const Labels& labels, int numberOfSegments, int numberOfFrames);
  /// Frame `frame`'s part from its positions (#V by 3) and the labels given to Begin.
  void AddFrame(int frame, const Points& pose, const Labels& labels);
  /// Totals over the frames; after the last AddFrame (or the last sum into FrameData).
  void Finish();

  int NumberOfSegments() const { return this->Segments; }
  int NumberOfFrames() const { return this->Frames; }

  /// The vertex count of slot s.
  double NumberOfVertices(int s) const { return this->Stats(s)[0]; }
  /// slot `into` ← slot `into` ∪ slot `from`.
  void Merge(int into, int from);
  /// Rigid fit residual of slot a (or of a ∪ b when b ≥ 0), ≥ 0.
  double Residual(int a, int b = -1) const;

  /// Every segment's block, one after the other (for sums over processes between AddFrame and
  /// Finish: a frame's entries are zero on a process that did not add it).
  std::vector<double>& FrameData() { return this->Data; }
  /// Zeroes the rest part of every block (on every process but one before such a sum, so that it
  /// is counted once).
  void ClearRestPart();

private:
  const double* Stats(int s) const;
  double* Stats(int s);

  int Segments = 0;
  int Frames = 0;
  int Stride = 0;
  Points CentredRest;
  std::vector<double> Data;
};
} // namespace animseg

#endif
