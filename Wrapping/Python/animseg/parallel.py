"""Several processes (mpirun): the controller that the streamed segmentation shares poses over."""


def mpi_controller():
    """Initialises MPI (through mpi4py) and returns a ``vtkMPIController`` of all the processes
    of the run, made VTK's global controller so that ``segment_streamed`` uses it.

    Run the script with ``mpirun -np R python3 script.py``; outside mpirun it is one process.
    Calling it again returns the same controller.
    """
    from mpi4py import MPI  # noqa: F401  (MPI_Init; vtkMPIController.Initialize() expects it)
    from vtkmodules.vtkParallelCore import vtkMultiProcessController
    from vtkmodules.vtkParallelMPI import vtkMPIController

    controller = vtkMultiProcessController.GetGlobalController()
    if controller is None or not controller.IsA("vtkMPIController"):
        controller = vtkMPIController()
        controller.Initialize()
        vtkMultiProcessController.SetGlobalController(controller)
    return controller
