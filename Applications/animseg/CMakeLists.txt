# The animseg command-line tool: one executable, one file per subcommand (Command*.cxx).
file(GLOB animseg_command_sources CONFIGURE_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/Command*.cxx")
file(GLOB animseg_cli_support_sources CONFIGURE_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/Cli*.cxx")
add_executable(animseg main.cxx ${animseg_command_sources} ${animseg_cli_support_sources})
target_link_libraries(animseg PRIVATE
  AnimSeg::Core AnimSeg::Segmentation AnimSeg::IO AnimSeg::IOGLTF AnimSeg::Rendering
  VTK::CommonCore VTK::CommonDataModel VTK::CommonExecutionModel VTK::CommonSystem
  VTK::FiltersCore VTK::IOXML)
vtk_module_autoinit(TARGETS animseg MODULES AnimSeg::Core AnimSeg::Segmentation AnimSeg::IO
  AnimSeg::IOGLTF AnimSeg::Rendering)
# animseg benchmark (CliBenchmarkReport.cxx) draws its PNG plots with VTK's charts, off-screen.
target_link_libraries(animseg PRIVATE VTK::ChartsCore VTK::ViewsContext2D
  VTK::RenderingContextOpenGL2 VTK::RenderingCore VTK::RenderingOpenGL2 VTK::RenderingFreeType
  VTK::InteractionStyle VTK::IOImage)
vtk_module_autoinit(TARGETS animseg MODULES VTK::RenderingContextOpenGL2 VTK::RenderingOpenGL2
  VTK::RenderingFreeType VTK::InteractionStyle)
if(TARGET VTK::ParallelMPI)
  target_link_libraries(animseg PRIVATE VTK::ParallelMPI)
  target_compile_definitions(animseg PRIVATE ANIMSEG_WITH_MPI)
endif()
if(NOT SKBUILD)
  install(TARGETS animseg RUNTIME DESTINATION "${CMAKE_INSTALL_BINDIR}")
endif()
