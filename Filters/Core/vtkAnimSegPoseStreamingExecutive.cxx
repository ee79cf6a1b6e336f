#include "vtkAnimSegPoseStreamingExecutive.h"

#include "vtkObjectFactory.h"

vtkStandardNewMacro(vtkAnimSegPoseStreamingExecutive);

//------------------------------------------------------------------------------
int vtkAnimSegPoseStreamingExecutive::UpdateData(int outputPort)
{
  const int result = this->Superclass::UpdateData(outputPort);
  if (!result)
  {
    // The failed iteration never reached the algorithm, which alone could end the loop.
    this->ContinueExecuting = 0;
  }
  return result;
}
