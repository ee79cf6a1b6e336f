#include "vtkAnimSegSyntheticAnimationSource.h"

#include "vtkAnimSegEigen.h"
#include "vtkAnimSegPoseSeries.h"
#include "vtkAnimSegPoseStreaming.h"

#include "FilterTestUtilities.h"
#include "SeriesTestUtilities.h"

#include "vtkCallbackCommand.h"
#include "vtkCellArray.h"
#include "vtkCommand.h"
#include "vtkCompositeDataSet.h"
#include "vtkDoubleArray.h"
#include "vtkExecutive.h"
#include "vtkInformation.h"
#include "vtkIntArray.h"
#include "vtkMultiBlockDataSet.h"
#include "vtkNew.h"
#include "vtkPointData.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"
#include "vtkSmartPointer.h"

#include "animseg/SyntheticAnimation.h"

#include <gtest/gtest.h>

#include <cstring>
#include <set>
#include <sstream>
#include <string>
#include <utility>
#include <vector>

namespace
{
/// Collects the error messages an algorithm reports.
using ErrorCatcher = animseg_test::ErrorTextCatcher;
using animseg_test::Connectivity;

std::string BlockName(vtkMultiBlockDataSet* series, unsigned int block)
{
  vtkInformation* meta = series->HasMetaData(block) ? series->GetMetaData(block) : nullptr;
  return meta && meta->Has(vtkCompositeDataSet::NAME()) ? meta->Get(vtkCompositeDataSet::NAME())
                                                         : std::string();
}

bool SamePoints(vtkPoints* points, const animseg::Points& expected)
{
  auto* data = vtkDoubleArray::SafeDownCast(points->GetData());
  return data && points->GetNumberOfPoints() == expected.rows() &&
    std::memcmp(data->GetPointer(0), expected.data(), sizeof(double) * expected.size()) == 0;
}
} // namespace

TEST(SyntheticAnimationSource, DefaultsAndTwoOutputs)
{
  vtkNew<vtkAnimSegSyntheticAnimationSource> source;
  EXPECT_EQ(source->GetNumberOfInputPorts(), 0);
  EXPECT_EQ(source->GetNumberOfOutputPorts(), 2);
  EXPECT_EQ(source->GetShape(), vtkAnimSegSyntheticAnimationSource::QUADRUPED);
  EXPECT_STREQ(source->GetShapeAsString(), "Quadruped");
  EXPECT_EQ(source->GetNumberOfParts(), 10);
  EXPECT_EQ(source->GetNumberOfPoses(), 24);
  EXPECT_EQ(source->GetResolution(), 16);
  EXPECT_EQ(source->GetNoiseAmplitude(), 0.0);
  EXPECT_EQ(source->GetBlendWidth(), 0.15);
  EXPECT_EQ(source->GetSeed(), 1u);
  EXPECT_STREQ(source->GetTruePartIdArrayName(), "TruePartId");
  source->Update();

  vtkMultiBlockDataSet* series = source->GetOutput();
  vtkPolyData* rest = source->GetRestPoseOutput();
  ASSERT_NE(series, nullptr);
  ASSERT_NE(rest, nullptr);
  EXPECT_EQ(rest, vtkPolyData::SafeDownCast(source->GetOutputDataObject(1)));
  ASSERT_EQ(vtkAnimSegPoseSeries::GetNumberOfPoses(series), 24);
  EXPECT_EQ(vtkAnimSegPoseSeries::Validate(series, rest, 24, true), "");

  // Same mesh as the kernel's default.
  animseg::SyntheticAnimation expected;
  ASSERT_TRUE(animseg::GenerateSyntheticAnimation(animseg::SyntheticAnimationParameters(), expected));
  const vtkIdType nv = expected.Rest.rows();
  EXPECT_EQ(rest->GetNumberOfPoints(), nv);
  EXPECT_EQ(rest->GetNumberOfPolys(), expected.Faces.rows());
  EXPECT_EQ(rest->GetNumberOfPolys(), 2 * nv - 4);
  EXPECT_TRUE(SamePoints(rest->GetPoints(), expected.Rest));

  auto* restIds = vtkIntArray::SafeDownCast(rest->GetPointData()->GetArray("TruePartId"));
  ASSERT_NE(restIds, nullptr);
  ASSERT_EQ(restIds->GetNumberOfTuples(), nv);
  std::set<int> ids;
  for (vtkIdType v = 0; v < nv; ++v)
  {
    ids.insert(restIds->GetValue(v));
    ASSERT_EQ(restIds->GetValue(v), expected.TruePartId[v]);
  }
  EXPECT_EQ(ids.size(), 10u);
  EXPECT_EQ(*ids.begin(), 0);
  EXPECT_EQ(*ids.rbegin(), 9);

  for (int f = 0; f < 24; ++f)
  {
    vtkPolyData* pose = vtkAnimSegPoseSeries::GetPose(series, f);
    ASSERT_NE(pose, nullptr);
    char name[16];
    std::snprintf(name, sizeof(name), "pose_%03d", f);
    EXPECT_EQ(BlockName(series, static_cast<unsigned int>(f)), name);
    EXPECT_EQ(vtkAnimSegPoseSeries::GetPoseTime(pose, -1.0), static_cast<double>(f));
    EXPECT_EQ(pose->GetPoints()->GetDataType(), VTK_DOUBLE);
    EXPECT_TRUE(SamePoints(pose->GetPoints(), expected.Poses[f])) << "frame " << f;
    // One shared part array and one shared cell array for all poses and the rest.
    EXPECT_EQ(pose->GetPointData()->GetArray("TruePartId"), restIds);
    EXPECT_EQ(pose->GetPolys(), rest->GetPolys());
  }
}

TEST(SyntheticAnimationSource, PropertiesReachTheKernel)
{
  vtkNew<vtkAnimSegSyntheticAnimationSource> source;
  source->SetShapeToChain();
  EXPECT_STREQ(source->GetShapeAsString(), "Chain");
  source->SetNumberOfParts(4);
  source->SetNumberOfPoses(3);
  source->SetResolution(8);
  source->SetNoiseAmplitude(0.02);
  source->SetBlendWidth(0.3);
  source->SetSeed(42);
  source->SetTruePartIdArrayName("GroundTruth");
  source->SetNumberOfThreads(2);
  source->Update();

  animseg::SyntheticAnimationParameters p;
  p.Shape = animseg::SyntheticShape::Chain;
  p.NumberOfParts = 4;
  p.NumberOfPoses = 3;
  p.Resolution = 8;
  p.NoiseAmplitude = 0.02;
  p.BlendWidth = 0.3;
  p.Seed = 42;
  animseg::SyntheticAnimation expected;
  ASSERT_TRUE(animseg::GenerateSyntheticAnimation(p, expected, 1));

  vtkMultiBlockDataSet* series = source->GetOutput();
  ASSERT_EQ(vtkAnimSegPoseSeries::GetNumberOfPoses(series), 3);
  EXPECT_EQ(vtkAnimSegPoseSeries::Validate(series, source->GetRestPoseOutput(), 1, true), "");
  EXPECT_TRUE(SamePoints(source->GetRestPoseOutput()->GetPoints(), expected.Rest));
  for (int f = 0; f < 3; ++f)
  {
    vtkPolyData* pose = vtkAnimSegPoseSeries::GetPose(series, f);
    EXPECT_TRUE(SamePoints(pose->GetPoints(), expected.Poses[f])) << "frame " << f;
    EXPECT_NE(pose->GetPointData()->GetArray("GroundTruth"), nullptr);
    EXPECT_EQ(pose->GetPointData()->GetArray("TruePartId"), nullptr);
  }

  // Re-executes on a property change, and a different seed moves differently.
  animseg::Points before = expected.Poses[1];
  source->SetSeed(43);
  source->Update();
  EXPECT_FALSE(SamePoints(vtkAnimSegPoseSeries::GetPose(source->GetOutput(), 1)->GetPoints(), before));

  std::ostringstream printed;
  source->Print(printed);
  EXPECT_NE(printed.str().find("Shape: Chain"), std::string::npos);
  EXPECT_NE(printed.str().find("Seed: 43"), std::string::npos);
}

TEST(SyntheticAnimationSource, LargerResolutionAndPoseNames)
{
  vtkNew<vtkAnimSegSyntheticAnimationSource> source;
  source->SetNumberOfPoses(1001);
  source->SetResolution(6);
  source->SetNumberOfParts(6);
  source->Update();
  vtkMultiBlockDataSet* series = source->GetOutput();
  ASSERT_EQ(vtkAnimSegPoseSeries::GetNumberOfPoses(series), 1001);
  EXPECT_EQ(BlockName(series, 0), "pose_0000");
  EXPECT_EQ(BlockName(series, 1000), "pose_1000");
  EXPECT_EQ(vtkAnimSegPoseSeries::Validate(series, source->GetRestPoseOutput(), 1, false), "");
}

TEST(SyntheticAnimationSource, RejectsPartsOutOfRangeForTheShape)
{
  vtkNew<vtkAnimSegSyntheticAnimationSource> source;
  ErrorCatcher errors(source);
  source->SetNumberOfParts(5); // fine for a chain, too few for a quadruped
  source->Update();
  EXPECT_NE(errors.Text.find("NumberOfParts 5 is out of range [6, 24]"), std::string::npos)
    << errors.Text;
  EXPECT_EQ(vtkAnimSegPoseSeries::GetNumberOfPoses(source->GetOutput()), 0);

  errors.Text.clear();
  source->SetShapeToChain();
  source->Update();
  EXPECT_EQ(errors.Text, "");
  EXPECT_EQ(vtkAnimSegPoseSeries::GetNumberOfPoses(source->GetOutput()), 24);

  errors.Text.clear();
  source->SetTruePartIdArrayName("");
  source->Update();
  EXPECT_NE(errors.Text.find("TruePartIdArrayName"), std::string::npos) << errors.Text;
}

namespace
{
/// The times that `source` advertises on port 0 (empty when it does not stream).
std::vector<double> AdvertisedTimes(vtkAnimSegSyntheticAnimationSource* source)
{
  source->UpdateInformation();
  return vtkAnimSegPoseStreaming::GetPoseTimes(source->GetOutputInformation(0));
}

/// Counts the executions of an algorithm.
struct ExecutionCounter
{
  int Count = 0;
  vtkNew<vtkCallbackCommand> Callback;
  explicit ExecutionCounter(vtkObject* object)
  {
    this->Callback->SetClientData(this);
    this->Callback->SetCallback(
      [](vtkObject*, unsigned long, void* clientData, void*) { ++static_cast<ExecutionCounter*>(clientData)->Count; });
    object->AddObserver(vtkCommand::EndEvent, this->Callback);
  }
};
} // namespace

TEST(SyntheticAnimationSource, StreamedPosesEqualTheWholeSeries)
{
  for (int shape : { vtkAnimSegSyntheticAnimationSource::QUADRUPED,
         vtkAnimSegSyntheticAnimationSource::CHAIN })
  {
    SCOPED_TRACE(shape);
    auto configure = [shape](vtkAnimSegSyntheticAnimationSource* source) {
      source->SetShape(shape);
      source->SetNumberOfPoses(7);
      source->SetResolution(12);
      source->SetNoiseAmplitude(0.05);
      source->SetSeed(5);
    };
    vtkNew<vtkAnimSegSyntheticAnimationSource> whole;
    configure(whole);
    whole->Update();
    EXPECT_TRUE(AdvertisedTimes(whole).empty()); // off: no time steps
    vtkMultiBlockDataSet* series = whole->GetOutput();

    vtkNew<vtkAnimSegSyntheticAnimationSource> streamed;
    configure(streamed);
    streamed->StreamPosesOn();
    EXPECT_EQ(AdvertisedTimes(streamed), (std::vector<double>{ 0, 1, 2, 3, 4, 5, 6 }));
    // Pose 6 first, then in order, then requests between and beyond the time steps.
    const std::vector<std::pair<double, int>> requests = { { 6.0, 6 }, { 0.0, 0 }, { 1.0, 1 },
      { 2.0, 2 }, { 3.0, 3 }, { 4.0, 4 }, { 5.0, 5 }, { 2.5, 2 }, { -1.0, 0 }, { 99.0, 6 } };
    for (const auto& [time, expected] : requests)
    {
      SCOPED_TRACE(time);
      ASSERT_TRUE(streamed->UpdateTimeStep(time));
      vtkMultiBlockDataSet* one = streamed->GetOutput();
      ASSERT_EQ(vtkAnimSegPoseSeries::GetNumberOfPoses(one), 1);
      EXPECT_EQ(BlockName(one, 0), BlockName(series, static_cast<unsigned int>(expected)));
      EXPECT_EQ(one->GetInformation()->Get(vtkDataObject::DATA_TIME_STEP()), expected);
      vtkPolyData* pose = vtkAnimSegPoseSeries::GetPose(one, 0);
      vtkPolyData* reference = vtkAnimSegPoseSeries::GetPose(series, expected);
      EXPECT_EQ(vtkAnimSegPoseSeries::GetPoseTime(pose, -1.0),
        vtkAnimSegPoseSeries::GetPoseTime(reference, -2.0));
      EXPECT_TRUE(SamePoints(pose->GetPoints(), vtkAnimSegEigen::ToPoints(reference->GetPoints())));
      auto* ids = vtkIntArray::SafeDownCast(pose->GetPointData()->GetArray("TruePartId"));
      auto* referenceIds = vtkIntArray::SafeDownCast(reference->GetPointData()->GetArray("TruePartId"));
      ASSERT_TRUE(ids && referenceIds);
      ASSERT_EQ(ids->GetNumberOfValues(), referenceIds->GetNumberOfValues());
      EXPECT_EQ(std::memcmp(ids->GetPointer(0), referenceIds->GetPointer(0),
                  sizeof(int) * ids->GetNumberOfValues()),
        0);
      EXPECT_EQ(Connectivity(pose), Connectivity(reference));
      // The pose shares the rest pose's cells and part array, as the whole series' poses do.
      EXPECT_EQ(pose->GetPolys(), streamed->GetRestPoseOutput()->GetPolys());
      EXPECT_EQ(ids, streamed->GetRestPoseOutput()->GetPointData()->GetArray("TruePartId"));
    }
    EXPECT_TRUE(SamePoints(streamed->GetRestPoseOutput()->GetPoints(),
      vtkAnimSegEigen::ToPoints(whole->GetRestPoseOutput()->GetPoints())));
    EXPECT_EQ(Connectivity(streamed->GetRestPoseOutput()), Connectivity(whole->GetRestPoseOutput()));
  }
}

TEST(SyntheticAnimationSource, StreamingKeepsTheRestPoseAndTheRig)
{
  vtkNew<vtkAnimSegSyntheticAnimationSource> source;
  source->SetNumberOfPoses(5);
  source->StreamPosesOn();
  ExecutionCounter executions(source);
  source->UpdateTimeStep(0.0);
  source->GetExecutive()->Update(1);
  vtkPolyData* rest = source->GetRestPoseOutput();
  const vtkMTimeType restTime = rest->GetMTime();
  vtkCellArray* cells = rest->GetPolys();
  ASSERT_EQ(executions.Count, 1);

  // Another pose: one execution, the rest pose untouched (same object, same time), same cells.
  for (double t : { 3.0, 1.0, 4.0 })
  {
    source->UpdateTimeStep(t);
    source->GetExecutive()->Update(1);
    EXPECT_EQ(source->GetRestPoseOutput(), rest);
    EXPECT_EQ(rest->GetMTime(), restTime);
    EXPECT_EQ(rest->GetPolys(), cells);
    EXPECT_EQ(vtkAnimSegPoseSeries::GetPose(source->GetOutput(), 0)->GetPolys(), cells);
  }
  EXPECT_EQ(executions.Count, 4);
  source->UpdateTimeStep(4.0); // already there
  EXPECT_EQ(executions.Count, 4);

  // A property change remakes the rig and the rest pose; the new pose equals the whole series'.
  source->SetSeed(9);
  source->UpdateTimeStep(2.0);
  source->GetExecutive()->Update(1);
  EXPECT_EQ(executions.Count, 5);
  EXPECT_GT(rest->GetMTime(), restTime);
  vtkNew<vtkAnimSegSyntheticAnimationSource> whole;
  whole->SetNumberOfPoses(5);
  whole->SetSeed(9);
  whole->Update();
  EXPECT_TRUE(SamePoints(vtkAnimSegPoseSeries::GetPose(source->GetOutput(), 0)->GetPoints(),
    vtkAnimSegEigen::ToPoints(vtkAnimSegPoseSeries::GetPose(whole->GetOutput(), 2)->GetPoints())));

  // Back to the whole series: no time steps, every frame.
  source->StreamPosesOff();
  EXPECT_TRUE(AdvertisedTimes(source).empty());
  source->Update();
  EXPECT_EQ(vtkAnimSegPoseSeries::GetNumberOfPoses(source->GetOutput()), 5);
  EXPECT_EQ(vtkAnimSegPoseSeries::Validate(source->GetOutput(), source->GetRestPoseOutput(), 5, true), "");

  // A bad property is reported when the time steps are asked for.
  source->StreamPosesOn();
  source->SetNumberOfParts(30);
  ErrorCatcher errors(source);
  ErrorCatcher executiveErrors(source->GetExecutive());
  source->UpdateInformation();
  EXPECT_NE(errors.Text.find("NumberOfParts 30"), std::string::npos) << errors.Text;
}
