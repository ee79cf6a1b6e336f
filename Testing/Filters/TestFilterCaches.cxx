// The filters' shared helpers: one mesh topology per cell array shared by the stages, and the
// input keys their caches compare.
#include "AnimSegInputKey.h"
#include "AnimSegMeshTopology.h"
#include "vtkAnimSegCleaning.h"
#include "vtkAnimSegColorPropagation.h"
#include "vtkAnimSegOverSegmentation.h"
#include "vtkAnimSegPoseClustering.h"
#include "vtkAnimSegPoseFeature.h"

#include "FilterTestUtilities.h"
#include "vtkAnimSegEigen.h"
#include "vtkAnimSegPoseSeries.h"

#include "vtkCellArray.h"
#include "vtkDoubleArray.h"
#include "vtkMultiBlockDataSet.h"
#include "vtkNew.h"
#include "vtkPolyData.h"
#include "vtkSmartPointer.h"
#include "vtkTrivialProducer.h"

#include "animseg/MeshTopology.h"
#include "animseg/SyntheticAnimation.h"

#include <gtest/gtest.h>

namespace
{
struct Animation
{
  animseg::SyntheticAnimation Data;
  vtkSmartPointer<vtkMultiBlockDataSet> Series;
  vtkSmartPointer<vtkPolyData> Rest;

  Animation()
  {
    animseg::SyntheticAnimationParameters parameters;
    parameters.NumberOfPoses = 8;
    parameters.NumberOfParts = 6;
    parameters.Resolution = 10;
    EXPECT_TRUE(animseg::GenerateSyntheticAnimation(parameters, this->Data));
    this->Series = animseg_test::MakeSeries(this->Data.Poses, this->Data.Faces);
    this->Rest = animseg_test::MakePose(this->Data.Rest, this->Data.Faces);
  }
};
} // namespace

TEST(MeshTopology, OnePipelineBuildsOneAdjacency)
{
  Animation a;
  vtkNew<vtkTrivialProducer> producer;
  producer->SetOutput(a.Series);
  vtkNew<vtkAnimSegPoseFeature> feature;
  feature->SetInputConnection(producer->GetOutputPort());
  feature->SetRestPoseData(a.Rest);
  vtkNew<vtkAnimSegPoseClustering> clustering;
  clustering->SetInputConnection(feature->GetOutputPort());
  clustering->SetNumberOfClusters(6);
  vtkNew<vtkAnimSegOverSegmentation> overSegmentation;
  overSegmentation->SetInputConnection(clustering->GetOutputPort());
  vtkNew<vtkAnimSegCleaning> cleaning;
  cleaning->SetInputConnection(overSegmentation->GetOutputPort());
  cleaning->SetTargetNumberOfSegments(6);
  vtkNew<vtkAnimSegColorPropagation> colors;
  colors->SetInputConnection(cleaning->GetOutputPort());

  const int before = AnimSegMeshTopology::GetNumberOfAdjacencyBuilds();
  colors->Update();
  EXPECT_EQ(AnimSegMeshTopology::GetNumberOfAdjacencyBuilds(), before + 1);

  // The same object for the input and every stage's output (their leaves share the cells).
  vtkPolyData* input = vtkAnimSegPoseSeries::GetPose(a.Series, 0);
  const AnimSegMeshTopology::Pointer shared = AnimSegMeshTopology::Of(input);
  EXPECT_EQ(AnimSegMeshTopology::Of(vtkAnimSegPoseSeries::GetPose(colors->GetOutput(), 0)), shared);
  EXPECT_EQ(shared->GetNumberOfVertices(), static_cast<int>(input->GetNumberOfPoints()));
  const animseg::VertexAdjacency direct = animseg::BuildVertexAdjacency(
    static_cast<int>(input->GetNumberOfPoints()), vtkAnimSegEigen::ToTriangles(input));
  EXPECT_EQ(shared->GetAdjacency().Offsets, direct.Offsets);
  EXPECT_EQ(shared->GetAdjacency().Neighbors, direct.Neighbors);

  // A new h re-runs the cleaning and the colours, and builds nothing.
  cleaning->SetTargetNumberOfSegments(0);
  cleaning->SetH(0.3);
  colors->Update();
  EXPECT_EQ(clustering->GetExecutionCount(), 1);
  EXPECT_EQ(AnimSegMeshTopology::GetNumberOfAdjacencyBuilds(), before + 1);
}

TEST(MeshTopology, ModifiedOrNewConnectivityIsAnotherTopology)
{
  Animation a;
  vtkPolyData* pose = vtkAnimSegPoseSeries::GetPose(a.Series, 0);
  const AnimSegMeshTopology::Pointer first = AnimSegMeshTopology::Of(pose);
  EXPECT_EQ(AnimSegMeshTopology::Of(pose), first);
  pose->GetPolys()->GetConnectivityArray()->Modified();
  const AnimSegMeshTopology::Pointer second = AnimSegMeshTopology::Of(pose);
  EXPECT_NE(second, first);

  vtkNew<vtkCellArray> copy;
  copy->DeepCopy(pose->GetPolys());
  vtkSmartPointer<vtkPolyData> other = animseg_test::MakePose(a.Data.Rest, a.Data.Faces);
  other->SetPolys(copy);
  const AnimSegMeshTopology::Pointer third = AnimSegMeshTopology::Of(other);
  EXPECT_NE(third, second);
  EXPECT_TRUE((third->GetTriangles().array() == second->GetTriangles().array()).all());

  // The adjacency is built on first use, once.
  const int before = AnimSegMeshTopology::GetNumberOfAdjacencyBuilds();
  second->GetAdjacency();
  EXPECT_EQ(AnimSegMeshTopology::GetNumberOfAdjacencyBuilds(), before + 1);
  second->GetAdjacency();
  EXPECT_EQ(AnimSegMeshTopology::GetNumberOfAdjacencyBuilds(), before + 1);
}

TEST(InputKey, EqualOnlyForTheSameObjectsTimesAndParameters)
{
  vtkNew<vtkDoubleArray> x, y;
  AnimSegCache::InputKey a, b;
  EXPECT_TRUE(a == b); // both empty
  a.Add(x).AddParameter(3).AddParameterText("name");
  EXPECT_TRUE(a != b);
  b.Add(x).AddParameter(3).AddParameterText("name");
  EXPECT_TRUE(a == b);

  AnimSegCache::InputKey c;
  c.Add(y).AddParameter(3).AddParameterText("name");
  EXPECT_TRUE(a != c); // another object

  x->Modified();
  AnimSegCache::InputKey d;
  d.Add(x).AddParameter(3).AddParameterText("name");
  EXPECT_TRUE(a != d); // modified since

  AnimSegCache::InputKey e, f, g;
  e.Add(x).AddParameter(0.1);
  f.Add(x).AddParameter(0.1 + 1e-15);
  EXPECT_TRUE(e != f); // doubles in full precision
  g.Add(x).AddParameterText(nullptr);
  AnimSegCache::InputKey h;
  h.Add(x).AddParameterText("");
  EXPECT_TRUE(g != h); // no name is not the empty name

  AnimSegCache::ArrayKey key;
  EXPECT_FALSE(key.Matches(x));
  key.Set(x);
  EXPECT_TRUE(key.Matches(x));
  EXPECT_FALSE(key.Matches(y));
  x->Modified();
  EXPECT_FALSE(key.Matches(x));
  a.Clear();
  EXPECT_TRUE(a == AnimSegCache::InputKey());
}
