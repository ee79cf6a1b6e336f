/**
 * The animations the benchmark program measures: read with vtkAnimSegSequenceReader (its
 * rest-pose convention), with the kernels' copies of the rest pose, the frames and the
 * triangles made once, after reading.
 */
#ifndef AnimSegBenchmark_BenchmarkAnimation_h
#define AnimSegBenchmark_BenchmarkAnimation_h

#include "vtkMultiBlockDataSet.h"
#include "vtkPolyData.h"
#include "vtkSmartPointer.h"

#include "animseg/Types.h"

#include <string>
#include <vector>

namespace animseg_benchmark
{
/// The shared animations (folders of the data folder), in the order they are measured.
const std::vector<std::string>& SharedAnimationNames();

/// An animation as VTK data and as the kernels' Eigen copies.
struct BenchmarkAnimation
{
  std::string Name;
  std::string Path;
  std::string RestSource;
  vtkSmartPointer<vtkMultiBlockDataSet> Series; ///< the frames (rest pose not included)
  vtkSmartPointer<vtkPolyData> RestPose;
  animseg::Points Rest;
  animseg::PoseList Frames;
  animseg::Triangles Triangles;
  double ReadSeconds = 0.0;
  double BoundingBoxDiagonal = 0.0;
  int NumberOfVertices() const { return static_cast<int>(this->Rest.rows()); }
};

/// Reads `path` (a folder of frames or a .pvd) as the animation `name`, with `numberOfThreads`
/// reader threads (0: the library default).
/// @return "" on success, else the reader's error message.
std::string LoadBenchmarkAnimation(const std::string& name, const std::string& path,
  int numberOfThreads, BenchmarkAnimation& animation);

/// Makes the kernels' copies (Rest, Frames, Triangles, BoundingBoxDiagonal) of the animation's
/// Series and RestPose.
void MakeKernelCopies(BenchmarkAnimation& animation);
} // namespace animseg_benchmark

#endif
