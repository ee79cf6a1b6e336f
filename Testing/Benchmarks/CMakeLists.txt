# The benchmark program AnimSegBenchmark (a program, not a test: it prints tables of per-stage
# times and quality, and never fails because a machine is slow). Its report mode is what
# `animseg benchmark` runs (Applications/animseg/CommandBenchmark.cxx), from animseg's folder:
# it is built beside animseg and installed beside it. It shares the command line's support
# (AnimSegCliSupport: argument parser, common options, progress, interrupts) and, as a lab tool,
# reads the kernels' private conversions (vtkAnimSegEigen.h). Its plots are VTK charts drawn
# off-screen, which needs X.
add_executable(AnimSegBenchmark
  AnimSegBenchmark.cxx
  AnimationReport.cxx
  BenchmarkAnimation.cxx
  BenchmarkClock.cxx
  BenchmarkReport.cxx
  JsonValue.cxx
  PaperStageTimes.cxx
  QualityMethods.cxx
  QualityRuns.cxx
  ReferenceFigures.cxx
  ReportCommand.cxx
  ReportJson.cxx
  ReportMarkdown.cxx
  ReportPlots.cxx
  ReportProgress.cxx
  SpeedCommand.cxx
  SpeedStages.cxx
  SpeedTable.cxx
  SpeedViewer.cxx
  SyntheticRecovery.cxx)
target_link_libraries(AnimSegBenchmark PRIVATE AnimSegCliSupport
  AnimSeg::Core AnimSeg::Segmentation AnimSeg::IO AnimSeg::Rendering
  VTK::CommonCore VTK::CommonDataModel VTK::CommonExecutionModel VTK::CommonSystem
  VTK::ChartsCore VTK::ViewsContext2D VTK::RenderingContextOpenGL2 VTK::RenderingCore
  VTK::RenderingOpenGL2 VTK::RenderingFreeType VTK::InteractionStyle VTK::IOImage
  OpenMP::OpenMP_CXX)
vtk_module_autoinit(TARGETS AnimSegBenchmark MODULES AnimSeg::Core AnimSeg::Segmentation
  AnimSeg::IO AnimSeg::Rendering VTK::RenderingContextOpenGL2 VTK::RenderingOpenGL2
  VTK::RenderingFreeType VTK::InteractionStyle)
# `animseg benchmark` runs it: building the tool builds it.
add_dependencies(animseg AnimSegBenchmark)
install(TARGETS AnimSegBenchmark RUNTIME DESTINATION "${CMAKE_INSTALL_BINDIR}")
