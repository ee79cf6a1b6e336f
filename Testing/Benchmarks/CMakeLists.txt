# Benchmarks are programs, not tests: they print tables of per-stage times and quality.
file(GLOB animseg_benchmarks CONFIGURE_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/*.cxx")
foreach(benchmark_source IN LISTS animseg_benchmarks)
  get_filename_component(benchmark "${benchmark_source}" NAME_WE)
  add_executable(${benchmark} "${benchmark_source}")
  target_link_libraries(${benchmark} PRIVATE AnimSeg::Core AnimSeg::Segmentation AnimSeg::IO
    VTK::CommonCore VTK::CommonDataModel VTK::CommonExecutionModel VTK::CommonSystem)
  vtk_module_autoinit(TARGETS ${benchmark} MODULES AnimSeg::Core AnimSeg::Segmentation AnimSeg::IO)
endforeach()

# AnimSegBenchmark times the viewer (AnimSeg::Rendering) and its --report shares the report of `animseg benchmark` (Applications/animseg/
# CliBenchmarkReport.cxx, with CliProcess.cxx), which draws its PNG plots with VTK's charts (off-screen; needs X).
if(TARGET AnimSegBenchmark)
  target_sources(AnimSegBenchmark PRIVATE
    "${PROJECT_SOURCE_DIR}/Applications/animseg/CliBenchmarkReport.cxx"
    "${PROJECT_SOURCE_DIR}/Applications/animseg/CliProcess.cxx")
  target_include_directories(AnimSegBenchmark PRIVATE "${PROJECT_SOURCE_DIR}/Applications/animseg")
  target_link_libraries(AnimSegBenchmark PRIVATE AnimSeg::Rendering VTK::ChartsCore VTK::ViewsContext2D
    VTK::RenderingContextOpenGL2 VTK::RenderingCore VTK::RenderingOpenGL2
    VTK::RenderingFreeType VTK::InteractionStyle VTK::IOImage)
  vtk_module_autoinit(TARGETS AnimSegBenchmark MODULES VTK::RenderingContextOpenGL2
    VTK::RenderingOpenGL2 VTK::RenderingFreeType VTK::InteractionStyle)
endif()
