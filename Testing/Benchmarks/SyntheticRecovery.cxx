#include "SyntheticRecovery.h"

#include "BenchmarkAnimation.h"
#include "QualityRuns.h"

#include "vtkAnimSegEigen.h"
#include "vtkAnimSegPoseSeries.h"
#include "vtkAnimSegSegmentation.h"
#include "vtkAnimSegSyntheticAnimationSource.h"
#include "vtkDataArray.h"
#include "vtkNew.h"
#include "vtkPointData.h"

#include "animseg/PartitionComparison.h"

namespace animseg_benchmark
{
namespace
{
struct Recovery
{
  double ARI = 0.0;
  int Reached = 0;
  double ScaleFree = 0.0;
};

/// Our `method` at the true part count `count`, against the true parts.
Recovery RecoverParts(const BenchmarkAnimation& animation, const animseg::Labels& parts,
  int count, int method, int threads)
{
  PipelineRun run = RunPipeline(animation, method, count, threads);
  QualityRow row;
  row.Method = "synthetic";
  row.Target = count;
  Score(animation, run.Labels, threads, row);
  return { animseg::AdjustedRandIndex(run.Labels, parts), row.Reached, row.ScaleFree };
}
} // namespace

SyntheticResult RunSyntheticRecovery(int threads)
{
  SyntheticResult result;
  vtkNew<vtkAnimSegSyntheticAnimationSource> source;
  source->Update();
  auto* series = vtkMultiBlockDataSet::SafeDownCast(source->GetOutputDataObject(0));
  vtkPolyData* rest = source->GetRestPoseOutput();
  vtkPolyData* first = series ? vtkAnimSegPoseSeries::GetPose(series, 0) : nullptr;
  vtkDataArray* truth =
    first ? first->GetPointData()->GetArray(source->GetTruePartIdArrayName()) : nullptr;
  if (!truth || !rest)
  {
    result.Error = "the synthetic animation source produced no TruePartId";
    return result;
  }
  BenchmarkAnimation animation;
  animation.Name = "synthetic";
  animation.Series = series;
  animation.RestPose = rest;
  MakeKernelCopies(animation);
  const animseg::Labels parts = vtkAnimSegEigen::ToLabels(truth);
  result.Parts = CountLabels(parts);
  result.Vertices = animation.NumberOfVertices();
  result.Poses = static_cast<int>(animation.Frames.size());
  const Recovery ours =
    RecoverParts(animation, parts, result.Parts, vtkAnimSegSegmentation::DEFAULT, threads);
  result.DefaultARI = ours.ARI;
  result.DefaultReached = ours.Reached;
  result.DefaultScaleFree = ours.ScaleFree;
  const Recovery faithful =
    RecoverParts(animation, parts, result.Parts, vtkAnimSegSegmentation::FAITHFUL, threads);
  result.FaithfulARI = faithful.ARI;
  result.FaithfulReached = faithful.Reached;
  result.FaithfulScaleFree = faithful.ScaleFree;
  result.Ran = true;
  return result;
}
} // namespace animseg_benchmark
