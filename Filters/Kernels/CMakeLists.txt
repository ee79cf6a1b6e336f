# The algorithm layer: pure C++17 + Eigen + OpenMP, no VTK (Testing/Kernels checks it with a grep).
# Sources are globbed so that one kernel is one header + one source, added by creating the files.
file(GLOB animseg_kernel_sources CONFIGURE_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/src/*.cxx")
file(GLOB animseg_kernel_headers CONFIGURE_DEPENDS
  "${CMAKE_CURRENT_SOURCE_DIR}/include/animseg/*.h")

add_library(AnimSegKernels STATIC ${animseg_kernel_sources} ${animseg_kernel_headers})
add_library(AnimSeg::Kernels ALIAS AnimSegKernels)
set_target_properties(AnimSegKernels PROPERTIES
  POSITION_INDEPENDENT_CODE ON
  EXPORT_NAME Kernels)
target_compile_features(AnimSegKernels PUBLIC cxx_std_17)
target_include_directories(AnimSegKernels PUBLIC
  "$<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>"
  "$<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}/animseg-kernels>")
target_link_libraries(AnimSegKernels PUBLIC Eigen3::Eigen OpenMP::OpenMP_CXX)
# The kernels never read errno nor the floating-point exception flags: without errno, std::sqrt
# compiles to one instruction (no branch to the library call that sets it); without traps, a
# comparison or a division under a condition may be evaluated in every lane. Both let loops be
# vectorised; results are unchanged (IEEE arithmetic with the exceptions masked, the default).
if(CMAKE_CXX_COMPILER_ID MATCHES "GNU|Clang")
  target_compile_options(AnimSegKernels PRIVATE -fno-math-errno -fno-trapping-math)
endif()

# Installed in the export set of the VTK modules (AnimSegTargets, written by vtk_module_build),
# which link it.
if(ANIMSEG_BUILD_VTK)
  install(TARGETS AnimSegKernels EXPORT AnimSegTargets
    ARCHIVE DESTINATION "${CMAKE_INSTALL_LIBDIR}")
  if(NOT SKBUILD)
    install(DIRECTORY include/animseg DESTINATION "${CMAKE_INSTALL_INCLUDEDIR}/animseg-kernels")
  endif()
endif()
