# The animseg command-line tool: one executable, one file per subcommand (Command*.cxx). The
# commands that draw and a run under mpirun need large libraries that the other commands never
# use; they are modules loaded on demand (CliModules.h), so that segment, rig and the rest start
# without linking them.
set(animseg_cli_module_dir "${CMAKE_BINARY_DIR}/${CMAKE_INSTALL_LIBDIR}/animseg")
file(RELATIVE_PATH animseg_cli_module_relative_dir
  "${CMAKE_BINARY_DIR}/${CMAKE_INSTALL_BINDIR}" "${animseg_cli_module_dir}")

# The support of the subcommands that the benchmark program (Testing/Benchmarks/AnimSegBenchmark,
# whose report mode `animseg benchmark` runs) shares: the argument parser, the common options,
# progress and VTK's messages, interrupts, facts about the process. Compiled once, linked into
# both executables.
add_library(AnimSegCliSupport OBJECT CommandLine.cxx CliInterrupts.cxx CliProcess.cxx
  CliSupport.cxx)
target_include_directories(AnimSegCliSupport PUBLIC "${CMAKE_CURRENT_SOURCE_DIR}")
target_link_libraries(AnimSegCliSupport PUBLIC AnimSeg::Core AnimSeg::IO
  VTK::CommonCore VTK::CommonExecutionModel VTK::IOCore)

add_executable(animseg main.cxx CommandBenchmark.cxx CommandDemo.cxx CommandEvaluate.cxx
  CommandInfo.cxx CommandRig.cxx CommandSegment.cxx CommandSynth.cxx CliInput.cxx
  CliMethodSettings.cxx CliModules.cxx CliOutputs.cxx CliParallel.cxx)
# The modules take the CLI's helpers (CommandLine, CliSupport, ...) from the executable, resolved
# when it loads them (they do not link it: building the tool builds them).
set_target_properties(animseg PROPERTIES ENABLE_EXPORTS ON)
target_compile_definitions(animseg PRIVATE
  "ANIMSEG_CLI_MODULE_DIR=\"${animseg_cli_module_relative_dir}\"")
target_link_libraries(animseg PRIVATE AnimSegCliSupport
  AnimSeg::Core AnimSeg::Segmentation AnimSeg::IO AnimSeg::IOGLTF
  VTK::CommonCore VTK::CommonDataModel VTK::CommonExecutionModel VTK::CommonSystem
  VTK::FiltersCore VTK::IOXML VTK::ParallelCore ${CMAKE_DL_LIBS})
vtk_module_autoinit(TARGETS animseg MODULES AnimSeg::Core AnimSeg::Segmentation AnimSeg::IO
  AnimSeg::IOGLTF)

# Module AnimSegCliRendering: render and view.
add_library(AnimSegCliRendering MODULE CliRenderingModule.cxx CommandRender.cxx CommandView.cxx)
target_link_libraries(AnimSegCliRendering PRIVATE
  AnimSeg::Core AnimSeg::Segmentation AnimSeg::IO AnimSeg::Rendering VTK::RenderingCore
  VTK::RenderingOpenGL2 VTK::RenderingFreeType VTK::InteractionStyle)
vtk_module_autoinit(TARGETS AnimSegCliRendering MODULES AnimSeg::Rendering
  VTK::RenderingOpenGL2 VTK::RenderingFreeType VTK::InteractionStyle)
set(animseg_cli_modules AnimSegCliRendering)

# Module AnimSegCliMPI: the MPI controller of a run under mpirun.
if(TARGET VTK::ParallelMPI)
  add_library(AnimSegCliMPI MODULE CliMPIModule.cxx)
  target_link_libraries(AnimSegCliMPI PRIVATE VTK::ParallelMPI VTK::ParallelCore)
  target_compile_definitions(animseg PRIVATE ANIMSEG_WITH_MPI)
  list(APPEND animseg_cli_modules AnimSegCliMPI)
endif()

# Installed, the modules find the AnimSeg libraries one folder up.
set_target_properties(${animseg_cli_modules} PROPERTIES
  LIBRARY_OUTPUT_DIRECTORY "${animseg_cli_module_dir}" INSTALL_RPATH "$ORIGIN/..")
# Building the tool builds its modules: the tests run `animseg render` and friends.
add_dependencies(animseg ${animseg_cli_modules})
if(NOT SKBUILD)
  install(TARGETS animseg RUNTIME DESTINATION "${CMAKE_INSTALL_BINDIR}")
  install(TARGETS ${animseg_cli_modules} LIBRARY DESTINATION "${CMAKE_INSTALL_LIBDIR}/animseg")
endif()
