add_subdirectory(Kernels)
add_subdirectory(Filters)
if(TARGET AnimSeg::Rendering)
  add_subdirectory(Rendering) # rendering tests, under xvfb-run
endif()
if(ANIMSEG_WRAP_PYTHON)
  add_subdirectory(Python)
endif()
