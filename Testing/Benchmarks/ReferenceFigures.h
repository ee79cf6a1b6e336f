/**
 * The published and earlier figures the report compares with: the paper's Table 1 (elephant
 * gallop), the prototype's and its fair baseline's scale-free E_RMS (issue 7) and the k-means
 * reference (issue 6), at 10 / 18 / 30 segments.
 */
#ifndef AnimSegBenchmark_ReferenceFigures_h
#define AnimSegBenchmark_ReferenceFigures_h

#include <string>

namespace animseg_benchmark
{
/// One row of the paper's Table 1, in seconds (i7-870, multi-threaded).
struct PaperRow
{
  int Clusters;
  double Feature, Clustering, Colors, Variable, VariableColors, OverSegmentation;
  int OverSegments;
  double Cleaning;
  int Cleaned;
  double RealTime, Offline;
};

/// The paper's Table 1 rows of the elephant gallop (42,321 vertices, 24 poses): 5 and 10
/// clusters.
extern const PaperRow PaperElephant[2];

/// The scale-free E_RMS at ReferenceCounts of one shared animation.
struct ReferenceFigures
{
  const char* Animation;
  double Prototype[3];
  double FairBaseline[3];
  double KMeans[3];
};

/// 10, 18 and 30 segments.
extern const int ReferenceCounts[3];

/// The figures of the shared animation `name`, or nullptr.
const ReferenceFigures* FindReference(const std::string& name);
} // namespace animseg_benchmark

#endif
