// The one validation routine (vtkAnimSegPoseSeries::Validate) and the base class that every
// stage uses: one clear message per bad input, naming the pose and file, input never modified.
#include "FilterTestUtilities.h"

#include "vtkAnimSegPoseFeature.h"
#include "vtkAnimSegPoseSeries.h"
#include "vtkCellArray.h"
#include "vtkIdList.h"
#include "vtkMultiBlockDataSet.h"
#include "vtkNew.h"
#include "vtkPartitionedDataSet.h"
#include "vtkPartitionedDataSetCollection.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"
#include "vtkTypeInt64Array.h"
#include "vtkUnstructuredGrid.h"

#include <cmath>
#include <limits>

using animseg_test::MakeSeries;

namespace
{
/// Three poses of a 4 by 3 grid, the second and third translated.
vtkSmartPointer<vtkMultiBlockDataSet> GoodSeries(int poses = 3)
{
  animseg::Points points;
  animseg::Triangles triangles;
  animseg_test::MakeGrid(4, 3, points, triangles);
  animseg::PoseList frames;
  for (int i = 0; i < poses; ++i)
  {
    animseg::Points moved = points;
    moved.col(2).array() += 0.1 * i;
    frames.push_back(moved);
  }
  return MakeSeries(frames, triangles);
}

vtkPolyData* Pose(vtkMultiBlockDataSet* series, int i)
{
  return vtkPolyData::SafeDownCast(series->GetBlock(static_cast<unsigned int>(i)));
}

/// A fresh cell array (unshared) for pose i, so that one pose's connectivity can be edited.
vtkCellArray* OwnCells(vtkMultiBlockDataSet* series, int i)
{
  vtkNew<vtkCellArray> cells;
  cells->DeepCopy(Pose(series, i)->GetPolys());
  Pose(series, i)->SetPolys(cells);
  return cells;
}

/// Sets corner `corner` of cell `cell` to point `id` (in range or not).
void SetCorner(vtkCellArray* cells, vtkIdType cell, int corner, vtkIdType id)
{
  vtkNew<vtkIdList> ids;
  cells->GetCellAtId(cell, ids);
  ids->SetId(corner, id);
  cells->ReplaceCellAtId(cell, ids);
}

std::string Check(vtkDataObject* series, int minimumPoses = 1)
{
  return vtkAnimSegPoseSeries::Validate(series, nullptr, minimumPoses, true);
}
} // namespace

TEST(PoseSeriesValidation, AcceptsAGoodSeries)
{
  EXPECT_EQ(Check(GoodSeries()), "");
}

TEST(PoseSeriesValidation, RejectsNullAndNonTrees)
{
  EXPECT_NE(Check(nullptr).find("no pose series"), std::string::npos);
  vtkNew<vtkPolyData> single;
  EXPECT_NE(Check(single).find("vtkMultiBlockDataSet"), std::string::npos);
}

TEST(PoseSeriesValidation, RejectsEmptySeries)
{
  vtkNew<vtkMultiBlockDataSet> empty;
  EXPECT_NE(Check(empty).find("empty"), std::string::npos);
}

TEST(PoseSeriesValidation, RejectsTooFewPoses)
{
  const std::string fault = Check(GoodSeries(2), 3);
  EXPECT_NE(fault.find("has 2 poses, this stage needs at least 3"), std::string::npos) << fault;
}

TEST(PoseSeriesValidation, RejectsALeafThatIsNotPolyData)
{
  auto series = GoodSeries();
  vtkNew<vtkUnstructuredGrid> grid;
  series->SetBlock(1, grid);
  const std::string fault = Check(series);
  EXPECT_NE(fault.find("pose 1"), std::string::npos) << fault;
  EXPECT_NE(fault.find("vtkUnstructuredGrid"), std::string::npos) << fault;
}

TEST(PoseSeriesValidation, RejectsPointCountMismatchNamingPoseAndFile)
{
  auto series = GoodSeries();
  vtkPolyData* pose = Pose(series, 2);
  vtkNew<vtkPoints> points;
  points->DeepCopy(pose->GetPoints());
  points->InsertNextPoint(9, 9, 9);
  pose->SetPoints(points);
  vtkAnimSegPoseSeries::SetPoseFileName(pose, "0003.obj");
  const std::string fault = Check(series);
  EXPECT_NE(fault.find("pose 2 ('0003.obj') has 13 points, pose 0 has 12"), std::string::npos)
    << fault;
}

TEST(PoseSeriesValidation, RejectsDifferentConnectivity)
{
  auto series = GoodSeries();
  vtkCellArray* cells = OwnCells(series, 1);
  vtkNew<vtkCellArray> reversed;
  vtkIdType npts;
  const vtkIdType* ids;
  for (cells->InitTraversal(); cells->GetNextCell(npts, ids);)
  {
    const vtkIdType flipped[3] = { ids[0], ids[2], ids[1] };
    reversed->InsertNextCell(3, flipped);
  }
  Pose(series, 1)->SetPolys(reversed);
  const std::string fault = Check(series);
  EXPECT_NE(fault.find("pose 1: connectivity differs from pose 0"), std::string::npos) << fault;
}

TEST(PoseSeriesValidation, RejectsNonTriangleCells)
{
  auto series = GoodSeries();
  for (int i = 0; i < 3; ++i)
  {
    vtkCellArray* cells = OwnCells(series, i);
    const vtkIdType quad[4] = { 0, 1, 5, 4 };
    cells->InsertNextCell(4, quad);
  }
  const std::string fault = Check(series);
  EXPECT_NE(fault.find("pose 0: cell 12 is not a triangle"), std::string::npos) << fault;
}

TEST(PoseSeriesValidation, RejectsNonFiniteCoordinates)
{
  auto series = GoodSeries();
  vtkPolyData* pose = Pose(series, 1);
  vtkNew<vtkPoints> points;
  points->DeepCopy(pose->GetPoints());
  points->SetPoint(5, std::numeric_limits<double>::quiet_NaN(), 0, 0);
  pose->SetPoints(points);
  const std::string fault = Check(series);
  EXPECT_NE(fault.find("pose 1: vertex 5 has a non-finite coordinate"), std::string::npos) << fault;
}

TEST(PoseSeriesValidation, RejectsZeroAreaTriangles)
{
  auto series = GoodSeries();
  vtkPolyData* pose = Pose(series, 2);
  vtkNew<vtkPoints> points;
  points->DeepCopy(pose->GetPoints());
  double p[3];
  points->GetPoint(0, p);
  points->SetPoint(1, p); // triangle 0 = (0, 1, 5) collapses to a segment
  points->SetPoint(5, p[0], p[1], p[2]);
  pose->SetPoints(points);
  const std::string fault = Check(series);
  EXPECT_NE(fault.find("pose 2: triangle 0"), std::string::npos) << fault;
  EXPECT_NE(fault.find("zero area"), std::string::npos) << fault;
}

TEST(PoseSeriesValidation, RejectsPointIdsOutOfRangeBeforeReadingCoordinates)
{
  for (const vtkIdType bad : { vtkIdType(12), vtkIdType(-1), vtkIdType(100000) })
  {
    for (const bool storage64 : { true, false })
    {
      for (const bool geometry : { false, true })
      {
        SCOPED_TRACE("id " + std::to_string(bad) + (storage64 ? ", 64" : ", 32") +
          "-bit ids, geometry " + (geometry ? "on" : "off"));
        // Every pose shares the edited cell array, as the reader makes them.
        auto series = GoodSeries();
        vtkNew<vtkCellArray> cells;
        cells->DeepCopy(Pose(series, 0)->GetPolys());
        ASSERT_TRUE(storage64 ? cells->ConvertTo64BitStorage() : cells->ConvertTo32BitStorage());
        SetCorner(cells, 3, 2, bad);
        for (int i = 0; i < 3; ++i)
        {
          Pose(series, i)->SetPolys(cells);
        }
        const std::string fault = vtkAnimSegPoseSeries::Validate(series, nullptr, 1, geometry);
        EXPECT_NE(fault.find("pose 0: triangle 3 (vertices "), std::string::npos) << fault;
        EXPECT_NE(fault.find("refers to vertex " + std::to_string(bad) +
                    ", but the pose has 12 vertices (ids 0 to 11)"),
          std::string::npos)
          << fault;
      }
    }
  }
  // Only the rest pose has the bad id: its triangles differ from pose 0's.
  auto series = GoodSeries();
  vtkNew<vtkPolyData> rest;
  rest->DeepCopy(Pose(series, 0));
  SetCorner(rest->GetPolys(), 0, 0, 100000);
  const std::string fault = vtkAnimSegPoseSeries::Validate(series, rest, 1, true);
  EXPECT_NE(fault.find("rest pose: connectivity differs from pose 0"), std::string::npos) << fault;
}

TEST(PoseSeriesValidation, RejectsATriangleArrayWhoseOffsetsDoNotMatchItsIds)
{
  auto series = GoodSeries(1);
  vtkCellArray* cells = OwnCells(series, 0);
  ASSERT_TRUE(cells->ConvertTo64BitStorage());
  // The offsets describe 12 triangles, the connectivity holds the ids of 11.
  vtkNew<vtkTypeInt64Array> offsets, connectivity;
  offsets->DeepCopy(cells->GetOffsetsArray());
  connectivity->DeepCopy(cells->GetConnectivityArray());
  connectivity->SetNumberOfValues(connectivity->GetNumberOfValues() - 3);
  cells->SetData(offsets, connectivity);
  for (const bool geometry : { false, true })
  {
    const std::string fault = vtkAnimSegPoseSeries::Validate(series, nullptr, 1, geometry);
    EXPECT_NE(fault.find("pose 0: malformed triangle array"), std::string::npos) << fault;
  }
}

TEST(PoseSeriesValidation, ZeroAreaIsRelativeToTheTriangleNotTheMesh)
{
  // One vertex 1e7 away, reached by one triangle: the unit triangles of the grid are not
  // "zero area" because of it.
  auto series = GoodSeries();
  for (int i = 0; i < 3; ++i)
  {
    vtkCellArray* cells = OwnCells(series, i);
    const vtkIdType far[3] = { 3, 7, 12 };
    cells->InsertNextCell(3, far);
    vtkNew<vtkPoints> points;
    points->DeepCopy(Pose(series, i)->GetPoints());
    points->InsertNextPoint(1e7, 1e7, 3e6);
    Pose(series, i)->SetPoints(points);
  }
  EXPECT_EQ(Check(series), "");
  // A triangle whose corners are collinear is zero area however small or large the mesh.
  for (const double scale : { 1e-6, 1e6 })
  {
    auto scaled = GoodSeries();
    for (int i = 0; i < 3; ++i)
    {
      vtkNew<vtkPoints> points;
      points->DeepCopy(Pose(scaled, i)->GetPoints());
      for (vtkIdType v = 0; v < points->GetNumberOfPoints(); ++v)
      {
        double p[3];
        points->GetPoint(v, p);
        points->SetPoint(v, scale * p[0], scale * p[1], scale * p[2]);
      }
      Pose(scaled, i)->SetPoints(points);
    }
    EXPECT_EQ(Check(scaled), "") << scale;
    vtkPoints* points = Pose(scaled, 1)->GetPoints();
    double a[3], b[3];
    points->GetPoint(0, a);
    points->GetPoint(5, b);
    points->SetPoint(1, 0.5 * (a[0] + b[0]), 0.5 * (a[1] + b[1]), 0.5 * (a[2] + b[2]));
    points->Modified();
    const std::string fault = Check(scaled);
    EXPECT_NE(fault.find("pose 1: triangle 0 (vertices 0, 1, 5) has zero area"), std::string::npos)
      << scale << ": " << fault;
  }
}

TEST(PoseSeriesValidation, RejectsUnusedVertices)
{
  auto series = GoodSeries();
  for (int i = 0; i < 3; ++i)
  {
    vtkPolyData* pose = Pose(series, i);
    vtkNew<vtkPoints> points;
    points->DeepCopy(pose->GetPoints());
    points->InsertNextPoint(5, 5, 5);
    pose->SetPoints(points);
  }
  const std::string fault = Check(series);
  EXPECT_NE(fault.find("vertex 12 is used by no triangle"), std::string::npos) << fault;
}

TEST(PoseSeriesValidation, RejectsAMismatchedRestPose)
{
  auto series = GoodSeries();
  animseg::Points points;
  animseg::Triangles triangles;
  animseg_test::MakeGrid(3, 3, points, triangles);
  auto rest = animseg_test::MakePose(points, triangles);
  const std::string fault = vtkAnimSegPoseSeries::Validate(series, rest, 1, true);
  EXPECT_NE(fault.find("rest pose has 9 points"), std::string::npos) << fault;
}

TEST(PoseSeriesValidation, AcceptsPartitionedDataSetCollections)
{
  auto series = GoodSeries();
  vtkNew<vtkPartitionedDataSetCollection> collection;
  for (unsigned int i = 0; i < 3; ++i)
  {
    vtkNew<vtkPartitionedDataSet> partitioned;
    partitioned->SetPartition(0, series->GetBlock(i));
    collection->SetPartitionedDataSet(i, partitioned);
  }
  EXPECT_EQ(Check(collection), "");
  EXPECT_EQ(vtkAnimSegPoseSeries::GetNumberOfPoses(collection), 3);

  vtkNew<vtkAnimSegPoseFeature> feature;
  feature->SetInputDataObject(collection);
  feature->Update();
  EXPECT_EQ(vtkAnimSegPoseSeries::GetNumberOfPoses(feature->GetOutputDataObject(0)), 3);
}

TEST(PoseSeriesValidation, CopySeriesNeverTouchesTheInput)
{
  auto series = GoodSeries();
  const auto before = animseg_test::PointArrayCounts(series);
  vtkSmartPointer<vtkMultiBlockDataSet> copy;
  copy.TakeReference(vtkAnimSegPoseSeries::CopySeries(series));
  vtkNew<vtkDoubleArray> extra;
  extra->SetName("Extra");
  extra->SetNumberOfValues(12);
  vtkAnimSegPoseSeries::GetPose(copy, 0)->GetPointData()->AddArray(extra);
  EXPECT_EQ(animseg_test::PointArrayCounts(series), before);
  EXPECT_NE(vtkAnimSegPoseSeries::GetPose(copy, 0), Pose(series, 0));
  EXPECT_EQ(vtkAnimSegPoseSeries::GetPoseTime(vtkAnimSegPoseSeries::GetPose(copy, 2), -1), 2.0);
}

TEST(PoseSeriesValidation, AFilterFailsWithTheMessageAndLeavesNoOutput)
{
  auto series = GoodSeries();
  vtkPolyData* pose = Pose(series, 1);
  vtkNew<vtkPoints> points;
  points->DeepCopy(pose->GetPoints());
  points->SetPoint(3, std::numeric_limits<double>::infinity(), 0, 0);
  pose->SetPoints(points);
  vtkNew<vtkAnimSegPoseFeature> feature;
  feature->SetInputDataObject(series);
  animseg_test::ErrorCatcher errors(feature);
  feature->Update();
  const std::string message = errors.Message();
  EXPECT_NE(message.find("pose 1: vertex 3 has a non-finite coordinate"), std::string::npos)
    << message;
  EXPECT_EQ(vtkAnimSegPoseSeries::GetNumberOfPoses(feature->GetOutputDataObject(0)), 0);
}

// A stage re-executing on the same unmodified input skips the checks (they passed); any
// modification of a pose, in place with Modified() or by replacing an object, is checked again.
TEST(PoseSeriesValidation, ReExecutionOnAModifiedInputIsCheckedAgain)
{
  auto series = GoodSeries();
  vtkNew<vtkAnimSegPoseFeature> feature;
  feature->SetInputDataObject(series);
  feature->Update();
  ASSERT_EQ(vtkAnimSegPoseSeries::GetNumberOfPoses(feature->GetOutputDataObject(0)), 3);
  feature->ComputeStretchOn(); // re-executes on the same input
  feature->Update();
  ASSERT_EQ(feature->GetExecutionCount(), 2);

  vtkPoints* points = Pose(series, 2)->GetPoints();
  points->SetPoint(5, std::nan(""), 0, 0);
  points->Modified();
  animseg_test::ErrorCatcher errors(feature);
  feature->Modified();
  feature->Update();
  EXPECT_NE(errors.Message().find("pose 2: vertex 5 has a non-finite coordinate"),
    std::string::npos)
    << errors.Message();
  EXPECT_EQ(vtkAnimSegPoseSeries::GetNumberOfPoses(feature->GetOutputDataObject(0)), 0);
}

// Geometry that passed is not checked again while its point and cell arrays are unmodified (the
// stages of a pipeline pass the same arrays on), and is checked again once they are modified.
TEST(PoseSeriesValidation, GeometryIsCheckedAgainOnceModified)
{
  auto series = GoodSeries();
  ASSERT_EQ(Check(series), "");
  ASSERT_EQ(Check(series), "");
  vtkPoints* points = Pose(series, 1)->GetPoints();
  double original[3];
  points->GetPoint(5, original);
  points->SetPoint(5, std::nan(""), 0, 0);
  points->Modified();
  const std::string fault = Check(series);
  EXPECT_NE(fault.find("pose 1: vertex 5 has a non-finite coordinate"), std::string::npos) << fault;
  EXPECT_EQ(Check(series), fault);
  points->SetPoint(5, original);
  points->Modified();
  EXPECT_EQ(Check(series), "");
}
