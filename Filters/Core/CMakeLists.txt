set(classes
  vtkAnimSegPoseSeries
  vtkAnimSegPoseSeriesAlgorithm
  vtkAnimSegPoseStreaming
  vtkAnimSegPoseStreamingExecutive
  vtkAnimSegPoseSeriesToTimeSteps)
vtk_module_add_module(AnimSeg::Core
  CLASSES ${classes}
  PRIVATE_HEADERS vtkAnimSegEigen.h)
vtk_module_link(AnimSeg::Core PUBLIC AnimSeg::Kernels)
