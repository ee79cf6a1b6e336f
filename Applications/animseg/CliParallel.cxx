#include "CliParallel.h"

#include "CliModules.h"

#include "vtkMultiProcessController.h"

#include <cstdlib>
#include <exception>
#include <iostream>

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

/// MPI's own plugins resolve MPI's symbols globally: the module is loaded RTLD_GLOBAL.
void* MPIModuleSymbol(const char* symbol)
{
  return CliModuleSymbol("AnimSegCliMPI", symbol, true);
}
} // namespace

ParallelSession::ParallelSession(int* argc, char*** argv)
{
#ifdef ANIMSEG_WITH_MPI
  if (StartedByMPI())
  {
    try
    {
      using Start = void (*)(int*, char***);
      reinterpret_cast<Start>(MPIModuleSymbol("AnimSegCliStartMPI"))(argc, argv);
      this->Started = true;
    }
    catch (const std::exception& error)
    {
      std::cerr << "animseg: started by mpirun, but MPI cannot be started: " << error.what()
                << "\n";
      std::exit(1);
    }
  }
#else
  (void)argc;
  (void)argv;
#endif
}

ParallelSession::~ParallelSession()
{
  if (this->Started)
  {
    using Stop = void (*)();
    reinterpret_cast<Stop>(MPIModuleSymbol("AnimSegCliStopMPI"))();
  }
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
