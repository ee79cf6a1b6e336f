// A C++ AnimSeg pipeline, stage by stage:
//   reader (or the synthetic source) -> feature -> per-pose clustering -> over-segmentation
//   -> motion merge -> boundary refinement -> writer
// Usage: SegmentAnimation [INPUT] [OUTPUT_DIR] [SEGMENTS]
//   INPUT: a folder of frames or a .pvd (default: the built-in synthetic animation)
#include "vtkAnimSegBoundaryRefinement.h"
#include "vtkAnimSegMotionMerge.h"
#include "vtkAnimSegOverSegmentation.h"
#include "vtkAnimSegPoseClustering.h"
#include "vtkAnimSegPoseFeature.h"
#include "vtkAnimSegSequenceReader.h"
#include "vtkAnimSegSeriesWriter.h"
#include "vtkAnimSegSyntheticAnimationSource.h"
#include "vtkAlgorithm.h"
#include "vtkExecutive.h"
#include "vtkNew.h"
#include "vtkSmartPointer.h"

#include <cstdlib>
#include <iostream>
#include <string>

int main(int argc, char* argv[])
{
  // The animation: frames on output port 0, rest pose on port 1.
  vtkSmartPointer<vtkAlgorithm> source;
  if (argc > 1 && std::string(argv[1]) != "-")
  {
    auto reader = vtkSmartPointer<vtkAnimSegSequenceReader>::New();
    reader->SetFileName(argv[1]);
    source = reader;
  }
  else
  {
    source = vtkSmartPointer<vtkAnimSegSyntheticAnimationSource>::New();
  }
  const int segments = argc > 3 ? std::atoi(argv[3]) : 10;

  vtkNew<vtkAnimSegPoseFeature> feature;
  feature->SetInputConnection(source->GetOutputPort(0));
  feature->SetRestPoseConnection(source->GetOutputPort(1));
  feature->SetComputeRotationAngle(false);
  feature->SetComputeRotationVector(true);

  vtkNew<vtkAnimSegPoseClustering> clustering;
  clustering->SetInputConnection(feature->GetOutputPort());
  clustering->SetFeatureArrayName("RotationVector");
  clustering->SetNumberOfClusters(10);

  vtkNew<vtkAnimSegOverSegmentation> overSegmentation;
  overSegmentation->SetInputConnection(clustering->GetOutputPort());

  vtkNew<vtkAnimSegMotionMerge> merge;
  merge->SetInputConnection(overSegmentation->GetOutputPort());
  merge->SetRestPoseConnection(source->GetOutputPort(1));
  merge->SetNumberOfSegments(segments);

  vtkNew<vtkAnimSegBoundaryRefinement> refinement;
  refinement->SetInputConnection(merge->GetOutputPort());
  refinement->SetRestPoseConnection(source->GetOutputPort(1));

  if (!refinement->GetExecutive()->Update())
  {
    std::cerr << "the pipeline failed (see the error above)\n";
    return 1;
  }
  std::cout << "over-segmentation: " << overSegmentation->GetNumberOfSegments() << " segments\n";
  std::cout << "after motion merge and refinement: " << segments << " segments, "
            << refinement->GetIterationsRun() << " refinement rounds\n";

  // Changing the count re-runs only the merge (re-targeting its tree) and the refinement.
  merge->SetNumberOfSegments(segments + 4);
  refinement->Update();
  std::cout << "re-targeted to " << segments + 4 << " segments; the clustering ran "
            << clustering->GetExecutionCount() << " time(s)\n";

  if (argc > 2)
  {
    vtkNew<vtkAnimSegSeriesWriter> writer;
    writer->SetInputConnection(0, refinement->GetOutputPort());
    writer->SetInputConnection(1, source->GetOutputPort(1));
    writer->SetFileName(argv[2]);
    if (!writer->Write())
    {
      return 1;
    }
    std::cout << "written to " << argv[2] << "\n";
  }
  return 0;
}
