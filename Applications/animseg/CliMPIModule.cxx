// The command-line module AnimSegCliMPI (CliModules.h, CliParallel.h): a vtkMPIController as the
// global controller of a run under mpirun.
#include "vtkMPIController.h"
#include "vtkMultiProcessController.h"

namespace
{
vtkMPIController* TheController = nullptr;
}

extern "C"
{
  void AnimSegCliStartMPI(int* argc, char*** argv)
  {
    TheController = vtkMPIController::New();
    TheController->Initialize(argc, argv);
    vtkMultiProcessController::SetGlobalController(TheController);
  }

  void AnimSegCliStopMPI()
  {
    if (TheController)
    {
      vtkMultiProcessController::SetGlobalController(nullptr);
      TheController->Finalize();
      TheController->Delete();
      TheController = nullptr;
    }
  }
}
