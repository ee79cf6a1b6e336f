/**
 * Helpers shared by the filter tests: pose series built from Eigen data, the synthetic animation
 * as a series, and the shared real animations (tests skip with a message where they are absent).
 */
#ifndef animseg_FilterTestUtilities_h
#define animseg_FilterTestUtilities_h

#include "KernelTestUtilities.h"

#include "vtkCallbackCommand.h"
#include "vtkCellArray.h"
#include "vtkCommand.h"
#include "vtkDataArray.h"
#include "vtkDoubleArray.h"
#include "vtkMultiBlockDataSet.h"
#include "vtkNew.h"
#include "vtkPointData.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"
#include "vtkSmartPointer.h"

#include "vtkAnimSegPoseSeries.h"

#include <string>
#include <vector>

namespace animseg_test
{
/// A vtkPolyData pose with the given coordinates and triangles (double points).
inline vtkSmartPointer<vtkPolyData> MakePose(
  const animseg::Points& points, const animseg::Triangles& triangles)
{
  auto pose = vtkSmartPointer<vtkPolyData>::New();
  vtkNew<vtkPoints> vtkpoints;
  vtkpoints->SetDataTypeToDouble();
  vtkpoints->SetNumberOfPoints(points.rows());
  for (Eigen::Index i = 0; i < points.rows(); ++i)
  {
    vtkpoints->SetPoint(i, points(i, 0), points(i, 1), points(i, 2));
  }
  vtkNew<vtkCellArray> cells;
  for (Eigen::Index f = 0; f < triangles.rows(); ++f)
  {
    const vtkIdType ids[3] = { triangles(f, 0), triangles(f, 1), triangles(f, 2) };
    cells->InsertNextCell(3, ids);
  }
  pose->SetPoints(vtkpoints);
  pose->SetPolys(cells);
  return pose;
}

/// A series with one pose per entry of `frames`, sharing one triangle cell array.
inline vtkSmartPointer<vtkMultiBlockDataSet> MakeSeries(
  const animseg::PoseList& frames, const animseg::Triangles& triangles)
{
  auto series = vtkSmartPointer<vtkMultiBlockDataSet>::New();
  series->SetNumberOfBlocks(static_cast<unsigned int>(frames.size()));
  vtkSmartPointer<vtkCellArray> sharedCells;
  for (size_t i = 0; i < frames.size(); ++i)
  {
    vtkSmartPointer<vtkPolyData> pose = MakePose(frames[i], triangles);
    if (!sharedCells)
    {
      sharedCells = pose->GetPolys();
    }
    pose->SetPolys(sharedCells);
    vtkAnimSegPoseSeries::SetPoseTime(pose, static_cast<double>(i));
    series->SetBlock(static_cast<unsigned int>(i), pose);
  }
  return series;
}

/// Copies the coordinates of every pose of a series, to check later that a filter left its
/// input untouched.
inline std::vector<std::vector<double>> SnapshotCoordinates(vtkDataObject* series)
{
  std::vector<std::vector<double>> snapshot;
  for (vtkPolyData* pose : vtkAnimSegPoseSeries::CollectPoses(series))
  {
    std::vector<double> coordinates(static_cast<size_t>(3 * pose->GetNumberOfPoints()));
    for (vtkIdType i = 0; i < pose->GetNumberOfPoints(); ++i)
    {
      pose->GetPoint(i, coordinates.data() + 3 * i);
    }
    snapshot.push_back(coordinates);
  }
  return snapshot;
}

/// Names of the point arrays of every pose, to check that a filter added none to its input.
inline std::vector<int> PointArrayCounts(vtkDataObject* series)
{
  std::vector<int> counts;
  for (vtkPolyData* pose : vtkAnimSegPoseSeries::CollectPoses(series))
  {
    counts.push_back(pose->GetPointData()->GetNumberOfArrays());
  }
  return counts;
}
/// Catches the error events of an object (so they are not printed) and keeps the first message.
class ErrorCatcher
{
public:
  explicit ErrorCatcher(vtkObject* object)
  {
    this->Command->SetCallback(&ErrorCatcher::OnError);
    this->Command->SetClientData(this);
    object->AddObserver(vtkCommand::ErrorEvent, this->Command);
  }
  /// The first error message, "" when there was none.
  const std::string& Message() const { return this->First; }
  bool HasError() const { return !this->First.empty(); }

private:
  static void OnError(vtkObject*, unsigned long, void* clientData, void* callData)
  {
    auto* self = static_cast<ErrorCatcher*>(clientData);
    if (self->First.empty())
    {
      self->First = callData ? static_cast<const char*>(callData) : "error";
    }
  }
  vtkNew<vtkCallbackCommand> Command;
  std::string First;
};

/// Catches the error events of an object (so they are not printed) and appends every message to
/// `Text` (a test may clear it between runs).
struct ErrorTextCatcher
{
  std::string Text;
  vtkNew<vtkCallbackCommand> Callback;
  explicit ErrorTextCatcher(vtkObject* object)
  {
    this->Callback->SetClientData(this);
    this->Callback->SetCallback([](vtkObject*, unsigned long, void* clientData, void* callData) {
      static_cast<ErrorTextCatcher*>(clientData)->Text += static_cast<const char*>(callData);
    });
    object->AddObserver(vtkCommand::ErrorEvent, this->Callback);
  }
};
} // namespace animseg_test

#endif
