# Benchmarks are programs, not tests: they print tables of per-stage times and quality.
file(GLOB animseg_benchmarks CONFIGURE_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/*.cxx")
foreach(benchmark_source IN LISTS animseg_benchmarks)
  get_filename_component(benchmark "${benchmark_source}" NAME_WE)
  add_executable(${benchmark} "${benchmark_source}")
  target_link_libraries(${benchmark} PRIVATE AnimSeg::Core AnimSeg::Segmentation AnimSeg::IO
    VTK::CommonCore VTK::CommonDataModel VTK::CommonExecutionModel VTK::CommonSystem)
  vtk_module_autoinit(TARGETS ${benchmark} MODULES AnimSeg::Core AnimSeg::Segmentation AnimSeg::IO)
endforeach()
