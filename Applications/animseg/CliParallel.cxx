#include "CliParallel.h"

#include "vtkMultiProcessController.h"

#ifdef ANIMSEG_WITH_MPI
#include "vtkMPIController.h"
#endif

#include <cstdlib>

namespace animseg_cli
{
namespace
{
/// mpirun (Open MPI, MPICH, Hydra, PMIx launchers) tells its processes so in the environment;
/// initialising MPI in a process started otherwise would only cost time.
bool StartedByMPI()
{
  for (const char* variable : { "OMPI_COMM_WORLD_SIZE", "PMI_SIZE", "PMIX_RANK" })
  {
    if (std::getenv(variable))
    {
      return true;
    }
  }
  return false;
}

#ifdef ANIMSEG_WITH_MPI
vtkMPIController* TheController = nullptr;
#endif
} // namespace

ParallelSession::ParallelSession(int* argc, char*** argv)
{
#ifdef ANIMSEG_WITH_MPI
  if (StartedByMPI())
  {
    TheController = vtkMPIController::New();
    TheController->Initialize(argc, argv);
    vtkMultiProcessController::SetGlobalController(TheController);
  }
#else
  (void)argc;
  (void)argv;
#endif
}

ParallelSession::~ParallelSession()
{
#ifdef ANIMSEG_WITH_MPI
  if (TheController)
  {
    vtkMultiProcessController::SetGlobalController(nullptr);
    TheController->Finalize();
    TheController->Delete();
    TheController = nullptr;
  }
#endif
}

int NumberOfProcesses()
{
  vtkMultiProcessController* controller = vtkMultiProcessController::GetGlobalController();
  return controller ? controller->GetNumberOfProcesses() : 1;
}

int ProcessRank()
{
  vtkMultiProcessController* controller = vtkMultiProcessController::GetGlobalController();
  return controller ? controller->GetLocalProcessId() : 0;
}
} // namespace animseg_cli
