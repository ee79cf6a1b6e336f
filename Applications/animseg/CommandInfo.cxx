// animseg info: what an animation holds, and whether AnimSeg accepts it.
#include "CliInput.h"
#include "CliSupport.h"
#include "Commands.h"

#include "vtkAnimSegEigen.h"
#include "vtkAnimSegPoseSeries.h"
#include "vtkAnimSegSequenceReader.h"
#include "vtkMultiBlockDataSet.h"
#include "vtkPolyData.h"

#include "animseg/MeshTopology.h"

#include <cmath>
#include <iostream>

namespace animseg_cli
{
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
    const animseg::Triangles triangles = vtkAnimSegEigen::ToTriangles(first);
    const animseg::VertexAdjacency adjacency =
      animseg::BuildVertexAdjacency(static_cast<int>(first->GetNumberOfPoints()), triangles);
    animseg::Labels components;
    const int componentCount = animseg::ConnectedComponents(adjacency, components);
    double bounds[6];
    rest->GetBounds(bounds);
    const double diagonal = std::sqrt((bounds[1] - bounds[0]) * (bounds[1] - bounds[0]) +
      (bounds[3] - bounds[2]) * (bounds[3] - bounds[2]) +
      (bounds[5] - bounds[4]) * (bounds[5] - bounds[4]));
    std::cout << "edges:       " << adjacency.NumberOfEdges() << "\n";
    std::cout << "components:  " << componentCount << "\n";
    std::cout << "diagonal:    " << diagonal << " (rest pose bounding box)\n";
    std::cout << "valid:       yes\n";
    return 0;
  }
  std::cout << "valid:       no: " << fault << "\n";
  std::cerr << "animseg: " << fault << "\n";
  return 2;
}
} // namespace animseg_cli
