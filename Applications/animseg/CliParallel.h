/**
 * Several processes for the command line: when animseg runs under mpirun (and was built with
 * VTK::ParallelMPI), a vtkMPIController is the global controller of the whole run, so that the
 * streamed segmentation shares the poses among the processes. It lives in the module
 * AnimSegCliMPI (CliMPIModule.cxx, see CliModules.h), loaded only then. Outside mpirun nothing
 * is loaded or initialised and everything runs in one process.
 */
#ifndef animseg_CliParallel_h
#define animseg_CliParallel_h

namespace animseg_cli
{
/// Initialises MPI for the lifetime of the object when the process was started by mpirun.
class ParallelSession
{
public:
  ParallelSession(int* argc, char*** argv);
  ~ParallelSession();
  ParallelSession(const ParallelSession&) = delete;
  ParallelSession& operator=(const ParallelSession&) = delete;

private:
  bool Started = false;
};

/// The number of processes of the run (1 outside mpirun) and this one's rank (0 outside).
int NumberOfProcesses();
int ProcessRank();
} // namespace animseg_cli

#endif
