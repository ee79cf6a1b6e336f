// animseg info: what an animation holds, and whether AnimSeg accepts it.
#include "CliInput.h"
#include "CliSupport.h"
#include "Commands.h"

#include "vtkAnimSegPoseSeries.h"
#include "vtkAnimSegSequenceReader.h"
#include "vtkCellArray.h"
#include "vtkCellArrayIterator.h"
#include "vtkEdgeTable.h"
#include "vtkMultiBlockDataSet.h"
#include "vtkNew.h"
#include "vtkPolyData.h"
#include "vtkPolyDataConnectivityFilter.h"

#include <cmath>
#include <iostream>

namespace animseg_cli
{
namespace
{
/// The number of distinct edges of the polygons of `mesh`.
vtkIdType CountEdges(vtkPolyData* mesh)
{
  vtkNew<vtkEdgeTable> edges;
  edges->InitEdgeInsertion(mesh->GetNumberOfPoints());
  auto cells = vtk::TakeSmartPointer(mesh->GetPolys()->NewIterator());
  for (cells->GoToFirstCell(); !cells->IsDoneWithTraversal(); cells->GoToNextCell())
  {
    vtkIdType size = 0;
    const vtkIdType* ids = nullptr;
    cells->GetCurrentCell(size, ids);
    for (vtkIdType i = 0; i < size; ++i)
    {
      if (edges->IsEdge(ids[i], ids[(i + 1) % size]) < 0)
      {
        edges->InsertEdge(ids[i], ids[(i + 1) % size]);
      }
    }
  }
  return edges->GetNumberOfEdges();
}

/// The number of connected pieces of `mesh` (polygons sharing a vertex are connected; a valid
/// animation has no vertex outside the polygons).
int CountPieces(vtkPolyData* mesh)
{
  vtkNew<vtkPolyDataConnectivityFilter> connectivity;
  connectivity->SetInputData(mesh);
  connectivity->SetExtractionModeToAllRegions();
  connectivity->Update();
  return connectivity->GetNumberOfExtractedRegions();
}
} // namespace

int RunInfo(const Arguments& arguments)
{
  CommandLine commandLine("info",
    "Prints the number of poses, vertices, triangles, edges and connected components, the rest "
    "pose's bounding-box diagonal and source, and the validation verdict (the first fault found, "
    "naming the pose and file). Exit code 2 when the animation is not valid.");
  AddInputArguments(commandLine);
  AddCommonOptions(commandLine);
  if (!commandLine.Parse(arguments))
  {
    return 0;
  }
  ApplyCommonOptions(commandLine);
  vtkSmartPointer<vtkAnimSegSequenceReader> reader = OpenAnimation(commandLine);
  vtkMultiBlockDataSet* frames = reader->GetSeriesOutput();
  vtkPolyData* rest = reader->GetRestPoseOutput();

  const int poses = vtkAnimSegPoseSeries::GetNumberOfPoses(frames);
  vtkPolyData* first = vtkAnimSegPoseSeries::GetPose(frames, 0);
  std::cout << "input:       " << commandLine.Positional("INPUT") << "\n";
  std::cout << "poses:       " << poses << "\n";
  if (first)
  {
    std::cout << "vertices:    " << first->GetNumberOfPoints() << "\n";
    std::cout << "triangles:   " << first->GetNumberOfPolys() << "\n";
  }
  std::cout << "rest pose:   " << reader->GetRestPoseSource() << "\n";

  const std::string fault = vtkAnimSegPoseSeries::Validate(frames, rest, 1, true);
  if (fault.empty())
  {
    double bounds[6];
    rest->GetBounds(bounds);
    const double diagonal = std::sqrt((bounds[1] - bounds[0]) * (bounds[1] - bounds[0]) +
      (bounds[3] - bounds[2]) * (bounds[3] - bounds[2]) +
      (bounds[5] - bounds[4]) * (bounds[5] - bounds[4]));
    std::cout << "edges:       " << CountEdges(first) << "\n";
    std::cout << "components:  " << CountPieces(first) << "\n";
    std::cout << "diagonal:    " << diagonal << " (rest pose bounding box)\n";
    std::cout << "valid:       yes\n";
    return 0;
  }
  std::cout << "valid:       no: " << fault << "\n";
  std::cerr << "animseg: " << fault << "\n";
  return 2;
}
} // namespace animseg_cli
