/**
 * Filter tests of vtkAnimSegSkinningError and vtkAnimSegGlobalSegmentation: exact answers on the
 * synthetic animation, agreement with the kernels, shared output arrays, tables, bad labels.
 */
#include "vtkAnimSegGlobalSegmentation.h"
#include "vtkAnimSegPoseSeries.h"
#include "vtkAnimSegSkinningError.h"
#include "vtkAnimSegSyntheticAnimationSource.h"

#include "FilterTestUtilities.h"

#include "vtkCallbackCommand.h"
#include "vtkCommand.h"
#include "vtkDoubleArray.h"
#include "vtkFieldData.h"
#include "vtkIntArray.h"
#include "vtkMultiBlockDataSet.h"
#include "vtkNew.h"
#include "vtkPointData.h"
#include "vtkPolyData.h"
#include "vtkSmartPointer.h"
#include "vtkTable.h"

#include "vtkAnimSegEigen.h"

#include "animseg/GlobalSegmentation.h"
#include "animseg/MeshTopology.h"
#include "animseg/SkinningError.h"

#include <gtest/gtest.h>

#include <string>

namespace
{
using ErrorCatcher = animseg_test::ErrorTextCatcher;

vtkSmartPointer<vtkAnimSegSyntheticAnimationSource> MakeSource(int parts, double blend = 0.0)
{
  auto source = vtkSmartPointer<vtkAnimSegSyntheticAnimationSource>::New();
  source->SetShapeToQuadruped();
  source->SetNumberOfParts(parts);
  source->SetNumberOfPoses(12);
  source->SetResolution(8);
  source->SetBlendWidth(blend);
  source->Update();
  return source;
}

animseg::Labels PointLabels(vtkDataObject* series, int pose, const char* name)
{
  vtkPolyData* p = vtkAnimSegPoseSeries::GetPose(series, pose);
  vtkDataArray* a = p ? p->GetPointData()->GetArray(name) : nullptr;
  return a ? vtkAnimSegEigen::ToLabels(a) : animseg::Labels();
}

/// The filter's E_RMS of `source`'s series whose first pose (a copy: the source's poses stay
/// untouched) carries `labels` (none when null); the filter's error text goes to `errorText`.
double ScoreWithLabels(
  vtkAnimSegSyntheticAnimationSource* source, vtkDataArray* labels, std::string& errorText)
{
  vtkMultiBlockDataSet* input = source->GetOutput();
  vtkNew<vtkMultiBlockDataSet> series;
  series->ShallowCopy(input);
  vtkNew<vtkPolyData> first;
  first->DeepCopy(vtkAnimSegPoseSeries::GetPose(input, 0));
  if (labels)
  {
    first->GetPointData()->AddArray(labels);
  }
  series->SetBlock(0, first);
  vtkNew<vtkAnimSegSkinningError> filter;
  ErrorCatcher errors(filter);
  filter->SetInputData(series);
  filter->SetRestPoseConnection(source->GetRestPoseOutputPort());
  filter->Update();
  errorText = errors.Text;
  return filter->GetERMS();
}

/// The kernels' view of a source's output.
void Extract(vtkAnimSegSyntheticAnimationSource* source, animseg::Points& rest,
  animseg::PoseList& frames, animseg::Triangles& faces)
{
  vtkPolyData* r = vtkPolyData::SafeDownCast(source->GetOutputDataObject(1));
  rest = vtkAnimSegEigen::ToPoints(r->GetPoints());
  frames.clear();
  for (vtkPolyData* p : vtkAnimSegPoseSeries::CollectPoses(source->GetOutput()))
  {
    frames.push_back(vtkAnimSegEigen::ToPoints(p->GetPoints()));
  }
  faces = vtkAnimSegEigen::ToTriangles(vtkAnimSegPoseSeries::GetPose(source->GetOutput(), 0));
}
} // namespace

TEST(SkinningErrorFilter, TruePartsScoreZeroAndArraysAreShared)
{
  auto source = MakeSource(10);
  vtkMultiBlockDataSet* input = source->GetOutput();
  const auto snapshot = animseg_test::SnapshotCoordinates(input);
  const auto arrayCounts = animseg_test::PointArrayCounts(input);
  vtkNew<vtkAnimSegSkinningError> filter;
  filter->SetInputConnection(source->GetOutputPort(0));
  filter->SetRestPoseConnection(source->GetRestPoseOutputPort());
  filter->SetSegmentArrayName("TruePartId");
  filter->Update();
  EXPECT_LT(filter->GetERMS(), 1e-8);
  EXPECT_LT(filter->GetScaleFreeERMS(), 1e-8);
  vtkMultiBlockDataSet* output = vtkMultiBlockDataSet::SafeDownCast(filter->GetOutputDataObject(0));
  ASSERT_NE(output, nullptr);
  const auto poses = vtkAnimSegPoseSeries::CollectPoses(output);
  ASSERT_EQ(poses.size(), 12u);
  vtkDataArray* first = poses[0]->GetPointData()->GetArray("SkinningError");
  ASSERT_NE(first, nullptr);
  for (vtkPolyData* p : poses)
  {
    EXPECT_EQ(p->GetPointData()->GetArray("SkinningError"), first);
  }
  EXPECT_EQ(animseg_test::SnapshotCoordinates(input), snapshot);
  EXPECT_EQ(animseg_test::PointArrayCounts(input), arrayCounts);

  vtkTable* summary = filter->GetSummaryTable();
  ASSERT_NE(summary, nullptr);
  EXPECT_EQ(summary->GetNumberOfRows(), 1);
  EXPECT_EQ(summary->GetValueByName(0, "NumberOfSegments").ToInt(), 10);
  EXPECT_EQ(summary->GetValueByName(0, "NumberOfFrames").ToInt(), 12);
  EXPECT_EQ(filter->GetFrameTable()->GetNumberOfRows(), 12);
  EXPECT_EQ(filter->GetSegmentTable()->GetNumberOfRows(), 10);
  EXPECT_EQ(vtkDoubleArray::SafeDownCast(output->GetFieldData()->GetArray("ERMS"))->GetValue(0),
    filter->GetERMS());
}

TEST(SkinningErrorFilter, MatchesTheKernelAndRigidIsWorse)
{
  auto source = MakeSource(10, 0.2);
  animseg::Points rest;
  animseg::PoseList frames;
  animseg::Triangles faces;
  Extract(source, rest, frames, faces);
  // Score a k-means segmentation made by the global segmentation filter.
  vtkNew<vtkAnimSegGlobalSegmentation> segmentation;
  segmentation->SetInputConnection(source->GetOutputPort(0));
  segmentation->SetRestPoseConnection(source->GetRestPoseOutputPort());
  segmentation->SetNumberOfSegments(6);
  vtkNew<vtkAnimSegSkinningError> filter;
  filter->SetInputConnection(segmentation->GetOutputPort(0));
  filter->SetRestPoseConnection(source->GetRestPoseOutputPort());
  filter->Update();
  const animseg::Labels labels = PointLabels(segmentation->GetOutput(), 0, "SegmentId");
  ASSERT_EQ(labels.size(), rest.rows());
  animseg::SkinningErrorResult expected;
  ASSERT_TRUE(animseg::ComputeSkinningError(rest, frames, labels, {}, expected).IsOk());
  EXPECT_DOUBLE_EQ(filter->GetERMS(), expected.ERMS);
  EXPECT_DOUBLE_EQ(filter->GetScaleFreeERMS(), expected.ScaleFreeERMS);
  EXPECT_DOUBLE_EQ(filter->GetMaxError(), expected.MaxError);
  vtkTable* frameTable = filter->GetFrameTable();
  for (int f = 0; f < 12; ++f)
  {
    EXPECT_DOUBLE_EQ(frameTable->GetValueByName(f, "ERMS").ToDouble(), expected.FrameERMS[f]);
  }
  vtkTable* segmentTable = filter->GetSegmentTable();
  ASSERT_EQ(segmentTable->GetNumberOfRows(), expected.NumberOfSegments);
  for (int s = 0; s < expected.NumberOfSegments; ++s)
  {
    EXPECT_DOUBLE_EQ(segmentTable->GetValueByName(s, "ERMS").ToDouble(), expected.SegmentERMS[s]);
    EXPECT_EQ(segmentTable->GetValueByName(s, "NumberOfPoints").ToInt(), expected.SegmentSize[s]);
  }
  const double affine = filter->GetERMS();
  filter->SetFitToRigid();
  filter->Update();
  EXPECT_GE(filter->GetERMS(), affine);
  filter->SetFitToAffine();
  filter->SmoothOn();
  filter->Update();
  EXPECT_LE(filter->GetERMS(), affine * (1.0 + 1e-9));
  vtkPolyData* pose = vtkAnimSegPoseSeries::GetPose(filter->GetOutputDataObject(0), 3);
  vtkDataArray* weights = pose->GetPointData()->GetArray("SkinningWeights");
  ASSERT_NE(weights, nullptr);
  EXPECT_EQ(weights->GetNumberOfComponents(), 4);
  for (vtkIdType i = 0; i < weights->GetNumberOfTuples(); ++i)
  {
    double sum = 0.0;
    for (int c = 0; c < 4; ++c)
    {
      EXPECT_GE(weights->GetComponent(i, c), 0.0);
      sum += weights->GetComponent(i, c);
    }
    EXPECT_NEAR(sum, 1.0, 1e-12);
  }
}

TEST(SkinningErrorFilter, RejectsBadLabels)
{
  auto source = MakeSource(6);
  vtkMultiBlockDataSet* input = source->GetOutput();
  const vtkIdType n = vtkAnimSegPoseSeries::GetPose(input, 0)->GetNumberOfPoints();
  auto run = [&](vtkIntArray* labels, const char* expected) {
    std::string text;
    EXPECT_EQ(ScoreWithLabels(source, labels, text), 0.0);
    EXPECT_NE(text.find(expected), std::string::npos) << text;
  };
  run(nullptr, "no point array 'SegmentId'");
  vtkNew<vtkIntArray> shortArray;
  shortArray->SetName("SegmentId");
  shortArray->SetNumberOfValues(n - 1);
  shortArray->FillValue(0);
  run(shortArray, "values for");
  vtkNew<vtkIntArray> negative;
  negative->SetName("SegmentId");
  negative->SetNumberOfValues(n);
  negative->FillValue(0);
  negative->SetValue(5, -1);
  run(negative, "at point 5");
}

TEST(SkinningErrorFilter, SparseIdsAreCompactedAndFractionsRefused)
{
  auto source = MakeSource(6);
  vtkMultiBlockDataSet* input = source->GetOutput();
  const vtkIdType n = vtkAnimSegPoseSeries::GetPose(input, 0)->GetNumberOfPoints();
  const animseg::Labels truth = PointLabels(input, 0, "TruePartId");
  std::string ignored;
  auto score = [&](vtkDataArray* labels, std::string* errorText) {
    return ScoreWithLabels(source, labels, errorText ? *errorText : ignored);
  };
  // The true parts, once as 0..5 and once spread up to 2e9: the same score, no huge allocation.
  vtkNew<vtkIntArray> dense, sparse;
  dense->SetName("SegmentId");
  sparse->SetName("SegmentId");
  for (vtkIdType i = 0; i < n; ++i)
  {
    dense->InsertNextValue(truth[i]);
    sparse->InsertNextValue(truth[i] * 400000000);
  }
  const double expected = score(dense, nullptr);
  EXPECT_GT(expected, 0.0);
  EXPECT_EQ(score(sparse, nullptr), expected);

  vtkNew<vtkDoubleArray> fractional;
  fractional->SetName("SegmentId");
  for (vtkIdType i = 0; i < n; ++i)
  {
    fractional->InsertNextValue(i == 7 ? 0.5 : truth[i]);
  }
  std::string text;
  EXPECT_EQ(score(fractional, &text), 0.0);
  EXPECT_NE(text.find("value 0.5 at point 7"), std::string::npos) << text;
}

TEST(GlobalSegmentationFilter, MethodsConnectedAndShared)
{
  auto source = MakeSource(10);
  animseg::Points rest;
  animseg::PoseList frames;
  animseg::Triangles faces;
  Extract(source, rest, frames, faces);
  for (int method : { vtkAnimSegGlobalSegmentation::KMEANS, vtkAnimSegGlobalSegmentation::SPECTRAL,
         vtkAnimSegGlobalSegmentation::BOTTOM_UP })
  {
    vtkNew<vtkAnimSegGlobalSegmentation> filter;
    filter->SetInputConnection(source->GetOutputPort(0));
    filter->SetRestPoseConnection(source->GetRestPoseOutputPort());
    filter->SetMethod(method);
    filter->SetNumberOfSegments(7);
    filter->ConnectedOn();
    filter->Update();
    vtkMultiBlockDataSet* output = filter->GetOutput();
    const auto poses = vtkAnimSegPoseSeries::CollectPoses(output);
    ASSERT_EQ(poses.size(), 12u);
    vtkDataArray* first = poses[0]->GetPointData()->GetArray("SegmentId");
    ASSERT_NE(first, nullptr);
    for (vtkPolyData* p : poses)
    {
      EXPECT_EQ(p->GetPointData()->GetArray("SegmentId"), first);
    }
    const animseg::Labels labels = vtkAnimSegEigen::ToLabels(first);
    EXPECT_EQ(labels.maxCoeff() + 1, 7);
    EXPECT_EQ(animseg::CountDisconnectedSegments(static_cast<int>(rest.rows()), faces, labels), 0);
    EXPECT_EQ(vtkIntArray::SafeDownCast(output->GetFieldData()->GetArray("NumberOfSegments"))
                ->GetValue(0),
      7);
    // Same as the kernel.
    animseg::GlobalSegmentationOptions o;
    o.Method = static_cast<animseg::GlobalSegmentationMethod>(method);
    o.NumberOfSegments = 7;
    o.Connected = true;
    animseg::Labels expected;
    ASSERT_TRUE(animseg::ComputeGlobalSegmentation(rest, frames, faces, o, expected).IsOk());
    EXPECT_TRUE(expected == labels);
  }
  // Bad parameter: more segments than points.
  vtkNew<vtkAnimSegGlobalSegmentation> filter;
  ErrorCatcher errors(filter);
  filter->SetInputConnection(source->GetOutputPort(0));
  filter->SetNumberOfSegments(100000);
  filter->Update();
  EXPECT_NE(errors.Text.find("exceeds the number of points"), std::string::npos) << errors.Text;
}
