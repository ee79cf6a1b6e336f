# pytest tests of the Python package, one ctest per test file, run with Debian's python3 against
# the package in the build tree.
# Everything runs under xvfb-run where it exists (animseg_xvfb_launcher, Testing/CMakeLists.txt).
file(GLOB animseg_python_tests CONFIGURE_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/test_*.py")
set(animseg_python_environment "PYTHONPATH=${ANIMSEG_PYTHONPATH}"
  "ANIMSEG_SHARED_DATA=${ANIMSEG_SHARED_DATA}" "ANIMSEG_EXECUTABLE=$<TARGET_FILE:animseg>"
  "ANIMSEG_SOURCE_DIR=${PROJECT_SOURCE_DIR}" "ANIMSEG_BINARY_DIR=${CMAKE_BINARY_DIR}"
  "ANIMSEG_WHEEL_DIR=${ANIMSEG_WHEEL_DIR}")
if(ANIMSEG_SANITIZE)
  list(APPEND animseg_python_environment "LD_PRELOAD=${ANIMSEG_ASAN_LIBRARY}")
endif()
foreach(test_file IN LISTS animseg_python_tests)
  get_filename_component(test_name "${test_file}" NAME_WE)
  animseg_xvfb_launcher(launcher)
  add_test(NAME Python.${test_name}
    COMMAND ${launcher} "${Python3_EXECUTABLE}" -m pytest -q -p no:cacheprovider "${test_file}"
    WORKING_DIRECTORY "${CMAKE_CURRENT_BINARY_DIR}")
  set_tests_properties(Python.${test_name} PROPERTIES RESOURCE_LOCK ${ANIMSEG_XVFB_LOCK} ENVIRONMENT
    "${animseg_python_environment}")
endforeach()
