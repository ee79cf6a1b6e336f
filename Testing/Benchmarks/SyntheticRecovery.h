/**
 * Ground-truth recovery on the synthetic animation (vtkAnimSegSyntheticAnimationSource with its
 * defaults): both of our methods at the true part count, scored by the adjusted Rand index
 * against TruePartId and by the scale-free E_RMS.
 */
#ifndef AnimSegBenchmark_SyntheticRecovery_h
#define AnimSegBenchmark_SyntheticRecovery_h

#include <string>

namespace animseg_benchmark
{
struct SyntheticResult
{
  bool Ran = false;
  int Parts = 0, Vertices = 0, Poses = 0;
  double DefaultARI = 0.0, FaithfulARI = 0.0;
  int DefaultReached = 0, FaithfulReached = 0;
  double DefaultScaleFree = 0.0, FaithfulScaleFree = 0.0;
  std::string Error; ///< why it did not run
};

SyntheticResult RunSyntheticRecovery(int threads);
} // namespace animseg_benchmark

#endif
