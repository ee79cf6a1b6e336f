# One GoogleTest executable per kernel test file (TestXxx.cxx), discovered by ctest.
file(GLOB animseg_kernel_tests CONFIGURE_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/Test*.cxx")
foreach(test_source IN LISTS animseg_kernel_tests)
  get_filename_component(test_name "${test_source}" NAME_WE)
  add_executable(Kernel${test_name} "${test_source}" "${CMAKE_CURRENT_SOURCE_DIR}/KernelTestUtilities.h")
  target_link_libraries(Kernel${test_name} PRIVATE AnimSeg::Kernels GTest::gtest_main)
  gtest_discover_tests(Kernel${test_name} DISCOVERY_TIMEOUT 60
    PROPERTIES LABELS cxx ENVIRONMENT "ANIMSEG_SHARED_DATA=${ANIMSEG_SHARED_DATA}")
endforeach()

# The kernel layer must stay free of VTK: any '#include <vtk...>' there fails this test.
add_test(NAME KernelsHaveNoVTKInclude
  COMMAND "${CMAKE_COMMAND}" -DKERNEL_DIR=${PROJECT_SOURCE_DIR}/Filters/Kernels
          -P "${CMAKE_CURRENT_SOURCE_DIR}/CheckNoVTKInclude.cmake")
