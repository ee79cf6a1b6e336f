// vtkAnimSegPoseSeriesToTimeSteps: a pose series shown as a temporal source again (the
// ParaView plugin's way back from Group Time Steps), on the VTK the main build uses.
#include "vtkAnimSegPoseSeriesToTimeSteps.h"

#include "vtkAnimSegColorPropagation.h"
#include "vtkAnimSegPoseSeries.h"
#include "vtkAnimSegSyntheticAnimationSource.h"

#include "FilterTestUtilities.h"

#include "vtkCommand.h"
#include "vtkInformation.h"
#include "vtkMultiBlockDataSet.h"
#include "vtkNew.h"
#include "vtkPartitionedDataSet.h"
#include "vtkPartitionedDataSetCollection.h"
#include "vtkPointData.h"
#include "vtkPolyData.h"
#include "vtkStreamingDemandDrivenPipeline.h"

#include <gtest/gtest.h>

#include <vector>

namespace
{
std::vector<double> TimeSteps(vtkAlgorithm* algorithm)
{
  algorithm->UpdateInformation();
  vtkInformation* info = algorithm->GetOutputInformation(0);
  const int n = info->Length(vtkStreamingDemandDrivenPipeline::TIME_STEPS());
  const double* values = info->Get(vtkStreamingDemandDrivenPipeline::TIME_STEPS());
  return n > 0 ? std::vector<double>(values, values + n) : std::vector<double>();
}

/// A series of `n` copies of one pose (the synthetic rest pose), as a partitioned data set
/// collection like vtkGroupTimeStepsFilter makes, with the given field-data times (none if empty).
vtkSmartPointer<vtkPartitionedDataSetCollection> GroupedSeries(
  vtkPolyData* pose, int n, const std::vector<double>& times)
{
  auto collection = vtkSmartPointer<vtkPartitionedDataSetCollection>::New();
  for (int i = 0; i < n; ++i)
  {
    vtkNew<vtkPolyData> copy;
    copy->ShallowCopy(pose);
    copy->GetFieldData()->Initialize();
    if (!times.empty())
    {
      vtkAnimSegPoseSeries::SetPoseTime(copy, times[static_cast<size_t>(i)]);
    }
    collection->SetPartition(static_cast<unsigned int>(i), 0, copy);
  }
  return collection;
}
} // namespace

TEST(PoseSeriesToTimeSteps, OnePosePerTimeStepWithoutReExecutingUpstream)
{
  vtkNew<vtkAnimSegSyntheticAnimationSource> source;
  source->SetNumberOfPoses(8);
  vtkNew<vtkAnimSegColorPropagation> colors;
  colors->SetSegmentArrayName("TruePartId");
  colors->SetInputConnection(source->GetOutputPort(0));
  vtkNew<vtkAnimSegPoseSeriesToTimeSteps> steps;
  steps->SetInputConnection(colors->GetOutputPort());

  source->Update();
  std::vector<double> poseTimes;
  for (vtkPolyData* pose : vtkAnimSegPoseSeries::CollectPoses(source->GetOutputDataObject(0)))
  {
    poseTimes.push_back(vtkAnimSegPoseSeries::GetPoseTime(pose, -1.0));
  }
  const std::vector<double> times = TimeSteps(steps);
  ASSERT_EQ(times.size(), 8u);
  EXPECT_EQ(times, poseTimes) << "the poses' own increasing times are the time steps";
  EXPECT_EQ(steps->GetNumberOfTimeSteps(), 8);
  const int runs = colors->GetExecutionCount();
  EXPECT_EQ(runs, 1);

  for (int i : { 0, 5, 7, 2 })
  {
    steps->UpdateTimeStep(times[static_cast<size_t>(i)]);
    vtkPolyData* out = steps->GetOutput();
    EXPECT_EQ(steps->GetPoseIndex(), i);
    vtkPolyData* pose = vtkAnimSegPoseSeries::GetPose(colors->GetOutputDataObject(0), i);
    EXPECT_EQ(out->GetPoints()->GetData(), pose->GetPoints()->GetData()) << "pose " << i;
    EXPECT_NE(out->GetPointData()->GetArray("SegmentColor"), nullptr);
    EXPECT_EQ(out->GetInformation()->Get(vtkDataObject::DATA_TIME_STEP()), times[static_cast<size_t>(i)]);
  }
  // Between the time steps: the pose at or before; before the first: the first.
  steps->UpdateTimeStep(0.5 * (times[3] + times[4]));
  EXPECT_EQ(steps->GetPoseIndex(), 3);
  steps->UpdateTimeStep(times[0] - 1.0);
  EXPECT_EQ(steps->GetPoseIndex(), 0);
  steps->UpdateTimeStep(times[7] + 1.0);
  EXPECT_EQ(steps->GetPoseIndex(), 7);
  EXPECT_EQ(colors->GetExecutionCount(), runs) << "a time change only picks another pose";

  // A change upstream re-executes it once and updates the time steps.
  source->SetNumberOfPoses(5);
  EXPECT_EQ(TimeSteps(steps).size(), 5u);
  steps->UpdateTimeStep(TimeSteps(steps)[4]);
  EXPECT_EQ(steps->GetPoseIndex(), 4);
  EXPECT_EQ(colors->GetExecutionCount(), runs + 1);
}

TEST(PoseSeriesToTimeSteps, GroupedSeriesWithoutTimesUsesIndices)
{
  vtkNew<vtkAnimSegSyntheticAnimationSource> source;
  source->Update();
  vtkPolyData* rest = vtkPolyData::SafeDownCast(source->GetOutputDataObject(1));

  vtkNew<vtkAnimSegPoseSeriesToTimeSteps> steps;
  steps->SetInputData(GroupedSeries(rest, 4, {}));
  EXPECT_EQ(TimeSteps(steps), (std::vector<double>{ 0, 1, 2, 3 }));
  steps->Update();
  EXPECT_EQ(steps->GetPoseIndex(), 0) << "no time request: DefaultPoseIndex";
  steps->SetDefaultPoseIndex(2);
  steps->Update();
  EXPECT_EQ(steps->GetPoseIndex(), 2);

  // Times that do not increase strictly are not used.
  steps->SetInputData(GroupedSeries(rest, 3, { 0.0, 2.0, 2.0 }));
  EXPECT_EQ(TimeSteps(steps), (std::vector<double>{ 0, 1, 2 }));
  steps->SetInputData(GroupedSeries(rest, 3, { 0.5, 1.5, 4.0 }));
  EXPECT_EQ(TimeSteps(steps), (std::vector<double>{ 0.5, 1.5, 4.0 }));
}

TEST(PoseSeriesToTimeSteps, ErrorsOnBadInput)
{
  vtkNew<vtkAnimSegPoseSeriesToTimeSteps> steps;
  animseg_test::ErrorTextCatcher catcher(steps);
  vtkNew<vtkMultiBlockDataSet> empty;
  steps->SetInputData(empty);
  steps->Update();
  EXPECT_NE(catcher.Text.find("empty"), std::string::npos) << catcher.Text;
  EXPECT_EQ(steps->GetNumberOfTimeSteps(), 0);

  vtkNew<vtkAnimSegSyntheticAnimationSource> source;
  source->SetNumberOfPoses(3);
  catcher.Text.clear();
  steps->SetInputConnection(source->GetOutputPort(0));
  steps->SetDefaultPoseIndex(3);
  steps->Update();
  EXPECT_NE(catcher.Text.find("DefaultPoseIndex 3 is out of range"), std::string::npos)
    << catcher.Text;
}
