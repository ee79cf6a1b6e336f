#include "vtkAnimSegPoseStreamingExecutive.h"

#include "vtkAlgorithm.h"
#include "vtkDataObject.h"
#include "vtkObjectFactory.h"

vtkStandardNewMacro(vtkAnimSegPoseStreamingExecutive);

//------------------------------------------------------------------------------
int vtkAnimSegPoseStreamingExecutive::UpdateData(int outputPort)
{
  const int result = this->Superclass::UpdateData(outputPort);
  if (!result)
  {
    // The failed iteration never reached the algorithm, which alone could end the loop.
    const bool looping = this->ContinueExecuting != 0;
    this->ContinueExecuting = 0;
    vtkAlgorithm* algorithm = this->GetAlgorithm();
    if (looping && algorithm)
    {
      // What a previous execution produced must not pass for this one's result.
      for (int port = 0; port < algorithm->GetNumberOfOutputPorts(); ++port)
      {
        if (vtkDataObject* output = this->GetOutputData(port))
        {
          output->Initialize();
        }
      }
      vtkErrorWithObjectMacro(algorithm,
        << "the input failed during the loop over the poses (see its error above); the loop "
           "ended there and produced nothing");
    }
  }
  return result;
}
