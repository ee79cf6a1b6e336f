# One GoogleTest executable per filter test file (TestXxx.cxx), discovered by ctest.
# tinygltf reads back the rig files of TestRigFit (its imported target is local to IO/GLTF).
find_package(TinyGLTF REQUIRED)
file(GLOB animseg_filter_tests CONFIGURE_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/Test*.cxx")
foreach(test_source IN LISTS animseg_filter_tests)
  get_filename_component(test_name "${test_source}" NAME_WE)
  add_executable(Filter${test_name} "${test_source}" "${CMAKE_CURRENT_SOURCE_DIR}/FilterTestUtilities.h")
  target_include_directories(Filter${test_name} PRIVATE "${CMAKE_CURRENT_SOURCE_DIR}"
    "${PROJECT_SOURCE_DIR}/Testing/Kernels")
  target_link_libraries(Filter${test_name} PRIVATE
    AnimSeg::Core AnimSeg::Segmentation AnimSeg::IO GTest::gtest_main
    VTK::CommonCore VTK::CommonDataModel VTK::CommonExecutionModel VTK::FiltersCore)
  gtest_discover_tests(Filter${test_name} DISCOVERY_TIMEOUT 60
    PROPERTIES LABELS cxx ENVIRONMENT "ANIMSEG_SHARED_DATA=${ANIMSEG_SHARED_DATA}")
endforeach()
target_link_libraries(FilterTestRigFit PRIVATE AnimSeg::IOGLTF VTK::IOGeometry TinyGLTF::TinyGLTF
  Eigen3::Eigen)
target_link_libraries(FilterTestSeriesWriter PRIVATE VTK::IOXML)
target_link_libraries(FilterTestOutputSafety PRIVATE VTK::IOImage)
target_link_libraries(FilterTestMalformedFiles PRIVATE VTK::IOGeometry VTK::IOLegacy VTK::IOXML)
