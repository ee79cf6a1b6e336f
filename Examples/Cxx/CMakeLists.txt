# C++ pipeline examples; each is built here and run by the tests (Testing/CMakeLists.txt).
file(GLOB animseg_cxx_examples CONFIGURE_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/*.cxx")
foreach(example_source IN LISTS animseg_cxx_examples)
  get_filename_component(example "${example_source}" NAME_WE)
  add_executable(${example} "${example_source}")
  target_link_libraries(${example} PRIVATE AnimSeg::Core AnimSeg::Segmentation AnimSeg::IO
    VTK::CommonCore VTK::CommonDataModel VTK::CommonExecutionModel)
  vtk_module_autoinit(TARGETS ${example} MODULES AnimSeg::Core AnimSeg::Segmentation AnimSeg::IO)
endforeach()
