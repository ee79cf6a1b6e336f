// The public stage filters connected by hand, with their documented settings for the Default
// method (vtkAnimSegPoseFeature: the rotation vector; vtkAnimSegPoseClustering: 20 clusters on
// it; vtkAnimSegOverSegmentation; vtkAnimSegMotionMerge: its defaults), give exactly the SegmentId
// of vtkAnimSegSegmentation's Default method, on the synthetic animation and on the shared horse.
#include "FilterTestUtilities.h"

#include "vtkAnimSegEigen.h"
#include "vtkAnimSegMotionMerge.h"
#include "vtkAnimSegOverSegmentation.h"
#include "vtkAnimSegPoseClustering.h"
#include "vtkAnimSegPoseFeature.h"
#include "vtkAnimSegPoseSeries.h"
#include "vtkAnimSegSegmentation.h"
#include "vtkAnimSegSequenceReader.h"
#include "vtkAnimSegSyntheticAnimationSource.h"
#include "vtkNew.h"
#include "vtkPointData.h"

#include "KernelTestUtilities.h"

#include <gtest/gtest.h>

#include <initializer_list>
#include <string>

namespace
{
animseg::Labels SegmentIds(vtkAlgorithm* algorithm)
{
  vtkPolyData* pose = vtkAnimSegPoseSeries::GetPose(algorithm->GetOutputDataObject(0), 0);
  vtkDataArray* array = pose ? pose->GetPointData()->GetArray("SegmentId") : nullptr;
  return array ? vtkAnimSegEigen::ToLabels(array) : animseg::Labels();
}

/// The Default method as a pipeline of the stage filters, on `producer`'s ports 0 (the poses)
/// and 1 (the rest pose).
struct StagePipeline
{
  vtkNew<vtkAnimSegPoseFeature> Feature;
  vtkNew<vtkAnimSegPoseClustering> Clustering;
  vtkNew<vtkAnimSegOverSegmentation> OverSegmentation;
  vtkNew<vtkAnimSegMotionMerge> Merge;

  explicit StagePipeline(vtkAlgorithm* producer)
  {
    this->Feature->SetInputConnection(0, producer->GetOutputPort(0));
    this->Feature->SetRestPoseConnection(producer->GetOutputPort(1));
    this->Feature->ComputeRotationAngleOff();
    this->Feature->ComputeRotationVectorOn();
    this->Clustering->SetInputConnection(this->Feature->GetOutputPort());
    this->Clustering->SetFeatureArrayName("RotationVector");
    this->Clustering->SetNumberOfClusters(20);
    this->OverSegmentation->SetInputConnection(this->Clustering->GetOutputPort());
    this->Merge->SetInputConnection(0, this->OverSegmentation->GetOutputPort());
    this->Merge->SetRestPoseConnection(producer->GetOutputPort(1));
  }
};

/// Both at their default count, then at each of `counts` (the merge re-cutting its trees).
void ExpectTheSameSegmentIds(vtkAlgorithm* producer, std::initializer_list<int> counts)
{
  StagePipeline stages(producer);
  vtkNew<vtkAnimSegSegmentation> whole;
  whole->SetInputConnection(0, producer->GetOutputPort(0));
  whole->SetRestPoseConnection(producer->GetOutputPort(1));
  ASSERT_EQ(stages.Merge->GetNumberOfSegments(), whole->GetNumberOfSegments());
  stages.Merge->Update();
  whole->Update();
  const animseg::Labels expected = SegmentIds(whole);
  ASSERT_EQ(expected.size(), producer->GetOutputDataObject(1)->GetNumberOfElements(0));
  EXPECT_TRUE(SegmentIds(stages.Merge) == expected) << "at the default count";
  for (const int count : counts)
  {
    stages.Merge->SetNumberOfSegments(count);
    whole->SetNumberOfSegments(count);
    stages.Merge->Update();
    whole->Update();
    EXPECT_TRUE(SegmentIds(stages.Merge) == SegmentIds(whole)) << count << " segments";
  }
  EXPECT_EQ(stages.Merge->GetTreeBuildCount(), 1);
}
} // namespace

TEST(StagePipeline, EqualsTheDefaultMethodOnTheSyntheticAnimation)
{
  vtkNew<vtkAnimSegSyntheticAnimationSource> source;
  source->SetNumberOfPoses(12);
  source->Update();
  const int parts = source->GetNumberOfParts();
  ExpectTheSameSegmentIds(source, { parts, parts + 3, 5 });
}

TEST(StagePipeline, EqualsTheDefaultMethodOnTheHorse)
{
  const std::string dir = animseg_test::SharedDataDirectory();
  if (dir.empty())
  {
    GTEST_SKIP() << "ANIMSEG_SHARED_DATA not set or absent";
  }
  vtkNew<vtkAnimSegSequenceReader> reader;
  reader->SetFileName((dir + "/horse-gallop").c_str());
  reader->Update();
  // 24: a count where the trees from single vertices win on the horse.
  ExpectTheSameSegmentIds(reader, { 24, 10 });
}
