# Rendering tests: one GoogleTest executable per TestXxx.cxx, run as ONE ctest test per executable
# under xvfb-run (Debian's VTK renders only through X). Without xvfb-run the tests are not
# registered (say so), since they cannot open a window.
file(GLOB animseg_rendering_tests CONFIGURE_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/Test*.cxx")
foreach(test_source IN LISTS animseg_rendering_tests)
  get_filename_component(test_name "${test_source}" NAME_WE)
  add_executable(Rendering${test_name} "${test_source}")
  target_include_directories(Rendering${test_name} PRIVATE
    "${PROJECT_SOURCE_DIR}/Testing/Filters" "${PROJECT_SOURCE_DIR}/Testing/Kernels")
  target_link_libraries(Rendering${test_name} PRIVATE
    AnimSeg::Core AnimSeg::Segmentation AnimSeg::Rendering GTest::gtest_main
    VTK::CommonCore VTK::CommonDataModel VTK::CommonExecutionModel VTK::RenderingCore
    VTK::IOImage VTK::InteractionWidgets)
  animseg_xvfb_launcher(launcher)
  if(launcher)
    add_test(NAME Rendering${test_name} COMMAND ${launcher} $<TARGET_FILE:Rendering${test_name}>)
    set_tests_properties(Rendering${test_name} PROPERTIES
      ENVIRONMENT "ANIMSEG_SHARED_DATA=${ANIMSEG_SHARED_DATA};ANIMSEG_TEST_OUTPUT=${CMAKE_CURRENT_BINARY_DIR}"
      TIMEOUT 300 RESOURCE_LOCK ${ANIMSEG_XVFB_LOCK})
  else()
    message(STATUS "xvfb-run not found: Rendering${test_name} is built but not registered with ctest")
  endif()
endforeach()
