# The Python package `animseg`: the wrapped VTK modules (animseg.AnimSegCore, ...) plus the
# pure-Python helpers of Wrapping/Python/animseg, laid out together in the build tree so that
# PYTHONPATH=<build>/<ANIMSEG_PYTHON_DESTINATION> works before installing.
if(SKBUILD)
  # pip install . (scikit-build-core): the wheel's root is site-packages; the shared libraries
  # go inside the package and find each other through $ORIGIN.
  set(ANIMSEG_PYTHON_DESTINATION "." CACHE STRING "")
  set(animseg_python_library_destination "animseg")
else()
  vtk_module_python_default_destination(animseg_default_python_destination MAJOR_VERSION 3)
  set(ANIMSEG_PYTHON_DESTINATION "${animseg_default_python_destination}" CACHE STRING
    "Where the animseg package goes, relative to the build and install prefixes")
  set(animseg_python_library_destination "${CMAKE_INSTALL_LIBDIR}")
endif()

vtk_module_wrap_python(
  MODULES ${animseg_modules}
  TARGET AnimSeg::Python
  WRAPPED_MODULES animseg_wrapped_modules
  PYTHON_PACKAGE "animseg"
  MODULE_DESTINATION "${ANIMSEG_PYTHON_DESTINATION}"
  LIBRARY_DESTINATION "${animseg_python_library_destination}"
  CMAKE_DESTINATION "${CMAKE_INSTALL_LIBDIR}/cmake/AnimSeg"
  INSTALL_HEADERS OFF
  INSTALL_EXPORT AnimSegPython
  BUILD_STATIC OFF)

set(animseg_python_files
  animseg/__init__.py
  animseg/errors.py
  animseg/series.py
  animseg/parallel.py
  animseg/pipeline.py
  animseg/rig.py
  animseg/viewer.py)
set(animseg_python_outputs)
foreach(file IN LISTS animseg_python_files)
  set(output "${CMAKE_BINARY_DIR}/${ANIMSEG_PYTHON_DESTINATION}/${file}")
  add_custom_command(OUTPUT "${output}"
    COMMAND "${CMAKE_COMMAND}" -E copy_if_different "${CMAKE_CURRENT_SOURCE_DIR}/${file}" "${output}"
    DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/${file}"
    COMMENT "Copying ${file}")
  list(APPEND animseg_python_outputs "${output}")
endforeach()
add_custom_target(AnimSegPythonPackage ALL DEPENDS ${animseg_python_outputs})
install(FILES ${animseg_python_files} DESTINATION "${ANIMSEG_PYTHON_DESTINATION}/animseg"
  COMPONENT python)
set(ANIMSEG_PYTHONPATH "${CMAKE_BINARY_DIR}/${ANIMSEG_PYTHON_DESTINATION}" CACHE INTERNAL
  "PYTHONPATH for the animseg package in the build tree")
