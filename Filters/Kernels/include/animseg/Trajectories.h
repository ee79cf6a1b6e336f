/**
 * @file   Trajectories.h
 * @brief  The vertex trajectories of an animation (every frame's position of every vertex),
 *         stored vertex by vertex, in single or double precision.
 *
 * The motion merge and the boundary refinement read one vertex at a time across all frames
 * (adding a vertex to a segment's fit statistics, the residual of a vertex under a segment's
 * transforms). A PoseList stores frame by frame, so those reads touch one cache line per frame;
 * here a vertex's #frames × 3 coordinates are contiguous.
 *
 * Precision. Single keeps float32 coordinates (half the memory: 12 bytes per vertex and frame,
 * 6 GB for a million vertices × 500 frames) and is exact for animations whose points are float32
 * (the usual file format); every read converts to double, so the results are the same as with
 * Double for those animations. A double frame given to Single storage promotes the whole storage
 * to Double first, so no value is ever rounded.
 *
 * Frames can be given all at once (Assign) or one at a time as they stream in (Reset, then
 * SetFrame for each frame, in any order).
 */
#ifndef animseg_Trajectories_h
#define animseg_Trajectories_h

#include "animseg/Status.h"
#include "animseg/Types.h"

#include <Eigen/Core>

#include <cstdint>
#include <functional>
#include <vector>

namespace animseg
{
class Trajectories
{
public:
  enum class Precision
  {
    Single = 0, ///< float32 coordinates (exact for float32 input)
    Double = 1  ///< float64 coordinates
  };

  /// Every frame of an in-memory animation (#V by 3 rest, #frames poses of #V by 3), Double.
  /// Errors: no frame, no vertex, a frame whose vertex count is not the rest pose's.
  Status Assign(const Points& rest, const PoseList& frames, int numberOfThreads = 0);

  /// An animation of `numberOfFrames` (≥ 1) frames of rest.rows() vertices whose frames come
  /// later through SetFrame (unset frames are zero).
  Status Reset(const Points& rest, int numberOfFrames, Precision precision);

  ///@{
  /// Frame `frame`: `numberOfVertices` points, x y z after one another (row-major #V by 3).
  Status SetFrame(int frame, const float* xyz, std::int64_t numberOfVertices);
  Status SetFrame(int frame, const double* xyz, std::int64_t numberOfVertices);
  ///@}

  ///@{
  /// Every frame at once, frame f from xyz[f] (as SetFrame), copied in parallel over the
  /// vertices: the storage is vertex-major, so one frame's copy writes one value per cache line
  /// (and frames copied in parallel would share the lines). The same storage as SetFrame for
  /// each frame; xyz.size() must be NumberOfFrames().
  Status SetFrames(
    const std::vector<const float*>& xyz, std::int64_t numberOfVertices, int numberOfThreads = 0);
  Status SetFrames(
    const std::vector<const double*>& xyz, std::int64_t numberOfVertices, int numberOfThreads = 0);
  ///@}

  ///@{
  /// Copies frame `frame` out (#V × 3, x y z after one another); float32 only from Single
  /// storage (an error otherwise: it would round).
  Status GetFrame(int frame, float* xyz) const;
  Status GetFrame(int frame, double* xyz) const;
  ///@}

  int NumberOfVertices() const { return static_cast<int>(this->Rest.rows()); }
  int NumberOfFrames() const { return this->Frames; }
  Precision GetPrecision() const { return this->Storage; }
  /// The rest pose (#V by 3).
  const Points& RestPose() const { return this->Rest; }
  Eigen::Vector3d RestPosition(int v) const { return this->Rest.row(v).transpose(); }

  /// Vertex v's positions frame after frame (#frames × 3 doubles): a pointer into the storage
  /// (Double), or into `scratch`, resized and filled (Single). Valid until the next call with
  /// the same scratch or the next change of the trajectories.
  const double* Of(int v, std::vector<double>& scratch) const;
  /// Calls read(positions) with vertex v's positions frame after frame (#frames × 3) in their
  /// stored precision (const float* or const double*), without a copy; returns what read returns.
  template <class Reader>
  auto Read(int v, Reader&& read) const
  {
    return this->Storage == Precision::Single ? read(this->Single.data() + this->Offset(v))
                                              : read(this->Double.data() + this->Offset(v));
  }

  /// Calls visit(frame, pose, scratch) once for every frame, frames in parallel over
  /// `numberOfThreads` threads: `pose` is the frame gathered as #V by 3, `scratch` a vector of
  /// the calling thread's for the visitor's own use.
  void ForEachFrame(
    const std::function<void(int frame, const Points& pose, std::vector<double>& scratch)>& visit,
    int numberOfThreads = 0) const;

  /// Frame f's position of vertex v.
  Eigen::Vector3d Position(int v, int f) const;

  /// Bytes of the stored coordinates.
  double MemoryBytes() const;

private:
  Status CheckFrame(int frame, std::int64_t numberOfVertices) const;
  /// Single storage becomes Double, exactly, before double coordinates are stored (rather than
  /// rounding them); Double storage is left as it is.
  void PromoteToDouble();
  template <typename Input>
  Status StoreFrames(const std::vector<const Input*>& xyz, std::int64_t numberOfVertices,
    int numberOfThreads);
  std::size_t Offset(int v) const
  {
    return static_cast<std::size_t>(v) * 3 * static_cast<std::size_t>(this->Frames);
  }

  Points Rest;
  int Frames = 0;
  Precision Storage = Precision::Double;
  std::vector<float> Single;  ///< #V × #frames × 3 (Single storage)
  std::vector<double> Double; ///< #V × #frames × 3 (Double storage)
};
} // namespace animseg

#endif
