cmake_minimum_required(VERSION 3.16)
project(AnimSeg VERSION 0.1.0 DESCRIPTION "Multi-resolution segmentation of mesh animations"
  LANGUAGES C CXX) # C: VTK::ChartsCore pulls in VTK::mpi, whose find_package(MPI) needs C

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()
# VTK modules are wrapped for Python, which needs shared libraries.
set(BUILD_SHARED_LIBS ON)

include(GNUInstallDirs)
include(CTest)

option(ANIMSEG_BUILD_VTK "Build the VTK modules, the command line and the Python package (OFF: only the kernel library and its tests)" ON)
option(ANIMSEG_WRAP_PYTHON "Build the Python package 'animseg'" ON)
set(ANIMSEG_WHEEL_DIR "" CACHE PATH
  "Folder with a scikit-build-core wheel for the pip-install test (Utilities/setup.sh fills it)")
set(ANIMSEG_SHARED_DATA "${PROJECT_SOURCE_DIR}/../shared/data" CACHE PATH
  "Folder of the real animations used by tests and benchmarks (tests skip where it is absent)")
# The ParaView plugin (Plugins/ParaView) is a CMake project of its own, because ParaView carries
# its own VTK whose imported targets have the same names (VTK::CommonCore, ...) as the system VTK
# this project uses, and one CMake project cannot import both. With ANIMSEG_PARAVIEW_PLUGIN it is
# built as an ExternalProject in <build>/paraview-plugin (the same module sources, compiled a
# second time against ParaView's VTK) and Testing/ParaView runs its pvbatch test in this ctest.
option(ANIMSEG_PARAVIEW_PLUGIN "Also build the ParaView plugin (Plugins/ParaView) and test it" OFF)
set(ANIMSEG_PARAVIEW_DIR "" CACHE PATH
  "ParaView_DIR for the plugin build (empty: CMake's own search; on Debian 12 Utilities/paraview-sdk.sh makes one)")
set(ANIMSEG_PARAVIEW_PYTHONPATH "" CACHE PATH
  "Where pvbatch finds ParaView's Python modules when python3-paraview is not installed (Utilities/paraview-sdk.sh)")

# A build whose tests run under AddressSanitizer and UndefinedBehaviorSanitizer (Utilities/test.sh
# runs its C++ tests, label "cxx", and the fuzz and data-safety tests; the Python tests preload
# the ASan runtime, since the interpreter is not instrumented).
option(ANIMSEG_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
if(ANIMSEG_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-sanitize-recover=undefined
    -fno-omit-frame-pointer)
  add_link_options(-fsanitize=address,undefined)
  execute_process(COMMAND ${CMAKE_CXX_COMPILER} -print-file-name=libasan.so
    OUTPUT_VARIABLE ANIMSEG_ASAN_LIBRARY OUTPUT_STRIP_TRAILING_WHITESPACE)
endif()

find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(OpenMP REQUIRED COMPONENTS CXX)
if(NOT ANIMSEG_BUILD_VTK)
  add_subdirectory(Filters/Kernels)
  if(BUILD_TESTING)
    find_package(GTest 1.10 REQUIRED)
    include(GoogleTest)
    add_subdirectory(Testing/Kernels)
  endif()
  return()
endif()

set(animseg_vtk_components
  CommonCore CommonDataModel CommonExecutionModel CommonMisc CommonSystem ParallelCore
  FiltersCore FiltersGeneral FiltersSources
  IOCore IOGeometry IOLegacy IOPLY IOXML
  InteractionStyle InteractionWidgets RenderingAnnotation RenderingCore RenderingFreeType
  RenderingOpenGL2 RenderingUI
  ChartsCore ViewsContext2D RenderingContextOpenGL2 IOImage)
if(ANIMSEG_WRAP_PYTHON)
  list(APPEND animseg_vtk_components Python WrappingPythonCore)
endif()
# ParallelMPI (Debian's VTK has it, over OpenMPI): `mpirun animseg segment` shares the poses
# among the processes; without it the command line runs in one process.
find_package(VTK 9.1 REQUIRED COMPONENTS ${animseg_vtk_components}
  OPTIONAL_COMPONENTS ParallelMPI)

if(ANIMSEG_WRAP_PYTHON)
  find_package(Python3 3.7 REQUIRED COMPONENTS Interpreter Development.Module)
endif()

set(CMAKE_RUNTIME_OUTPUT_DIRECTORY "${CMAKE_BINARY_DIR}/${CMAKE_INSTALL_BINDIR}")
set(CMAKE_LIBRARY_OUTPUT_DIRECTORY "${CMAKE_BINARY_DIR}/${CMAKE_INSTALL_LIBDIR}")
set(CMAKE_ARCHIVE_OUTPUT_DIRECTORY "${CMAKE_BINARY_DIR}/${CMAKE_INSTALL_LIBDIR}")

# Installed libraries find each other (and the Python modules find them) relative to themselves.
# A wheel (pip install ., scikit-build-core sets SKBUILD) holds only the Python package: the VTK
# module libraries go inside it, next to the wrapped modules.
if(SKBUILD)
  set(animseg_library_destination "animseg")
  set(animseg_install_headers OFF)
  set(CMAKE_INSTALL_RPATH "$ORIGIN")
else()
  set(animseg_library_destination "${CMAKE_INSTALL_LIBDIR}")
  set(animseg_install_headers ON)
  if(NOT DEFINED CMAKE_INSTALL_RPATH)
    set(CMAKE_INSTALL_RPATH "$ORIGIN;$ORIGIN/../${CMAKE_INSTALL_LIBDIR}")
  endif()
endif()

add_subdirectory(Filters/Kernels)

# The VTK modules: Filters/Core (pose-series data model), Filters/Segmentation (the stages),
# IO/Series (readers and writers), IO/GLTF (the rig's glTF writer: the only module that needs
# tinygltf, libtinygltf-dev).
vtk_module_find_modules(animseg_module_files "${CMAKE_CURRENT_SOURCE_DIR}")
vtk_module_scan(
  MODULE_FILES ${animseg_module_files}
  REQUEST_MODULES AnimSeg::Core AnimSeg::Segmentation AnimSeg::IO AnimSeg::IOGLTF AnimSeg::Rendering
  PROVIDES_MODULES animseg_modules
  ENABLE_TESTS OFF)
vtk_module_build(
  MODULES ${animseg_modules}
  INSTALL_EXPORT AnimSegTargets
  ARCHIVE_DESTINATION "${CMAKE_INSTALL_LIBDIR}"
  LIBRARY_DESTINATION "${animseg_library_destination}"
  RUNTIME_DESTINATION "${CMAKE_INSTALL_BINDIR}"
  INSTALL_HEADERS ${animseg_install_headers}
  HEADERS_DESTINATION "${CMAKE_INSTALL_INCLUDEDIR}/animseg"
  CMAKE_DESTINATION "${CMAKE_INSTALL_LIBDIR}/cmake/AnimSeg"
  LICENSE_DESTINATION "${CMAKE_INSTALL_DATAROOTDIR}/licenses/AnimSeg"
  HIERARCHY_DESTINATION "${CMAKE_INSTALL_LIBDIR}/vtk/hierarchy/AnimSeg"
  LIBRARY_NAME_SUFFIX "${PROJECT_VERSION_MAJOR}.${PROJECT_VERSION_MINOR}"
  VERSION "${PROJECT_VERSION}"
  SOVERSION "${PROJECT_VERSION_MAJOR}")

if(ANIMSEG_WRAP_PYTHON)
  add_subdirectory(Wrapping/Python)
endif()

add_subdirectory(Applications/animseg)
if(SKBUILD)
  return()
endif()
if(ANIMSEG_PARAVIEW_PLUGIN)
  include(ExternalProject)
  set(animseg_paraview_args
    "-DCMAKE_BUILD_TYPE=${CMAKE_BUILD_TYPE}"
    "-DCMAKE_C_COMPILER=${CMAKE_C_COMPILER}"
    "-DCMAKE_CXX_COMPILER=${CMAKE_CXX_COMPILER}")
  if(ANIMSEG_PARAVIEW_DIR)
    list(APPEND animseg_paraview_args "-DParaView_DIR=${ANIMSEG_PARAVIEW_DIR}")
  endif()
  ExternalProject_Add(AnimSegParaViewPlugin
    SOURCE_DIR "${PROJECT_SOURCE_DIR}/Plugins/ParaView"
    BINARY_DIR "${CMAKE_BINARY_DIR}/paraview-plugin"
    CMAKE_ARGS ${animseg_paraview_args}
    INSTALL_COMMAND ""
    BUILD_ALWAYS ON # the sources are this project's: let the plugin's own build decide what is stale
    USES_TERMINAL_CONFIGURE ON
    USES_TERMINAL_BUILD ON)
endif()
add_subdirectory(Examples/Cxx)
add_subdirectory(Testing/Benchmarks)

if(BUILD_TESTING)
  find_package(GTest 1.10 REQUIRED)
  include(GoogleTest)
  add_subdirectory(Testing)
endif()

include(CMakePackageConfigHelpers)
configure_package_config_file(CMake/AnimSegConfig.cmake.in
  "${CMAKE_BINARY_DIR}/AnimSegConfig.cmake"
  INSTALL_DESTINATION "${CMAKE_INSTALL_LIBDIR}/cmake/AnimSeg")
write_basic_package_version_file("${CMAKE_BINARY_DIR}/AnimSegConfigVersion.cmake"
  COMPATIBILITY SameMajorVersion)
install(FILES "${CMAKE_BINARY_DIR}/AnimSegConfig.cmake" "${CMAKE_BINARY_DIR}/AnimSegConfigVersion.cmake"
  DESTINATION "${CMAKE_INSTALL_LIBDIR}/cmake/AnimSeg")
