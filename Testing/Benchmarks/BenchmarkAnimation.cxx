#include "BenchmarkAnimation.h"

#include "BenchmarkClock.h"

#include "vtkAnimSegEigen.h"
#include "vtkAnimSegPoseSeries.h"
#include "vtkAnimSegSequenceReader.h"
#include "vtkNew.h"

#include "animseg/SkinningError.h"

namespace animseg_benchmark
{
const std::vector<std::string>& SharedAnimationNames()
{
  static const std::vector<std::string> names = { "horse-gallop", "elephant-gallop" };
  return names;
}

std::string LoadBenchmarkAnimation(const std::string& name, const std::string& path,
  int numberOfThreads, BenchmarkAnimation& animation)
{
  vtkNew<vtkAnimSegSequenceReader> reader;
  reader->SetFileName(path.c_str());
  reader->SetNumberOfThreads(numberOfThreads);
  Clock clock;
  reader->Update();
  const double ms = clock.Ms();
  vtkMultiBlockDataSet* series = reader->GetSeriesOutput();
  vtkPolyData* rest = reader->GetRestPoseOutput();
  if (!series || vtkAnimSegPoseSeries::GetNumberOfPoses(series) == 0 || !rest ||
    rest->GetNumberOfPoints() == 0)
  {
    return "could not read '" + path + "'";
  }
  const std::string fault = vtkAnimSegPoseSeries::Validate(series, rest, 1, true);
  if (!fault.empty())
  {
    return path + ": " + fault;
  }
  animation.Name = name;
  animation.Path = path;
  animation.RestSource = reader->GetRestPoseSource();
  animation.ReadSeconds = ms / 1000.0;
  animation.Series = series;
  animation.RestPose = rest;
  MakeKernelCopies(animation);
  return "";
}

void MakeKernelCopies(BenchmarkAnimation& animation)
{
  animation.Rest = vtkAnimSegEigen::ToPoints(animation.RestPose->GetPoints());
  animation.Frames.clear();
  for (vtkPolyData* pose : vtkAnimSegPoseSeries::CollectPoses(animation.Series))
  {
    animation.Frames.push_back(vtkAnimSegEigen::ToPoints(pose->GetPoints()));
  }
  animation.Triangles =
    vtkAnimSegEigen::ToTriangles(vtkAnimSegPoseSeries::GetPose(animation.Series, 0));
  animation.BoundingBoxDiagonal = animseg::BoundingBoxDiagonal(animation.Rest);
}
} // namespace animseg_benchmark
