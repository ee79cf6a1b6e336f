# The AnimSeg ParaView plugin: the same VTK modules as the main build (Filters/Core,
# Filters/Segmentation, IO/Series, and the kernel library they link), compiled a second time
# against ParaView's own VTK and wrapped for ParaView's client-server layer, plus server-manager
# XML proxies (AnimSeg/AnimSeg.xml).
#
# This is a project of its own because ParaView carries its own VTK (9.2 for ParaView 5.11) whose
# imported targets have the same names (VTK::CommonCore, ...) as the system VTK 9.1 that the main
# build uses; one CMake project cannot hold both. Build it directly:
#   cmake -S Plugins/ParaView -B build-paraview -G Ninja -DCMAKE_BUILD_TYPE=Release \
#     [-DParaView_DIR=$(Utilities/paraview-sdk.sh build-paraview/sdk | tail -n 1)]
#   cmake --build build-paraview
# (on Debian 12 with libvtk9-dev installed, paraview-dev's CMake package needs the files of
# python3-paraview, which cannot be installed beside python3-vtk9: Utilities/paraview-sdk.sh)
# or from the main build with -DANIMSEG_PARAVIEW_PLUGIN=ON (an ExternalProject in
# <build>/paraview-plugin, whose tests the main build's ctest runs).
# The plugin is <build>/lib/paraview-5.11/plugins/AnimSeg/AnimSeg.so.
cmake_minimum_required(VERSION 3.16)
project(AnimSegParaView VERSION 0.1.0 DESCRIPTION "AnimSeg filters as a ParaView plugin"
  LANGUAGES C CXX)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()
set(BUILD_SHARED_LIBS ON)
include(GNUInstallDirs)

# Only the components a server-manager plugin links: without COMPONENTS, ParaView's CMake package
# also looks for the development files of every library its GUI and readers use (Qt5, GDAL, HDF5,
# NetCDF, FFMPEG, ...), which Debian's paraview-dev does not depend on.
find_package(ParaView 5.11 REQUIRED COMPONENTS RemotingCore RemotingServerManager)
find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(OpenMP REQUIRED COMPONENTS CXX)

get_filename_component(animseg_root "${CMAKE_CURRENT_SOURCE_DIR}/../.." ABSOLUTE)
set(ANIMSEG_BUILD_VTK OFF) # Filters/Kernels: no install rules, the plugin links it statically
add_subdirectory("${animseg_root}/Filters/Kernels" "${CMAKE_CURRENT_BINARY_DIR}/Kernels")

set(CMAKE_RUNTIME_OUTPUT_DIRECTORY "${CMAKE_BINARY_DIR}/${CMAKE_INSTALL_BINDIR}")
set(CMAKE_LIBRARY_OUTPUT_DIRECTORY "${CMAKE_BINARY_DIR}/${CMAKE_INSTALL_LIBDIR}")
set(CMAKE_ARCHIVE_OUTPUT_DIRECTORY "${CMAKE_BINARY_DIR}/${CMAKE_INSTALL_LIBDIR}")

paraview_plugin_scan(
  PLUGIN_FILES "${CMAKE_CURRENT_SOURCE_DIR}/AnimSeg/paraview.plugin"
  PROVIDES_PLUGINS animseg_plugins
  ENABLE_BY_DEFAULT ON
  HIDE_PLUGINS_FROM_CACHE ON)
paraview_plugin_build(
  PLUGINS ${animseg_plugins}
  RUNTIME_DESTINATION "${CMAKE_INSTALL_BINDIR}"
  LIBRARY_DESTINATION "${CMAKE_INSTALL_LIBDIR}"
  LIBRARY_SUBDIRECTORY "${PARAVIEW_PLUGIN_SUBDIR}"
  PLUGINS_FILE_NAME "animseg.paraview.plugins.xml")

message(STATUS "AnimSeg ParaView plugin: ParaView ${ParaView_VERSION}, VTK ${VTK_VERSION}; plugin in ${CMAKE_BINARY_DIR}/${CMAKE_INSTALL_LIBDIR}/${PARAVIEW_PLUGIN_SUBDIR}/AnimSeg")
