# Tests that render run under xvfb-run (Debian's VTK renders only through X). Each such test gets
# its own starting display number: two `xvfb-run -a` started at the same moment by a parallel
# ctest would otherwise both pick :99 and one of them fails with "bad X server connection".
# Xvfb runs with -noreset: by default the server resets when its last client disconnects, and a
# test that closes one window and opens the next can hit that reset and fail with the same
# message (RenderingTestRenderer's second window, 9 of 15 runs on a loaded machine, 0 of 15 with
# -noreset). The tests under xvfb-run also hold one lock (ANIMSEG_XVFB_LOCK) and run one at a
# time; the others run beside them.
set(ANIMSEG_XVFB_LOCK animseg_x_server)
find_program(ANIMSEG_XVFB_RUN xvfb-run)
set_property(GLOBAL PROPERTY animseg_next_display 120)
function(animseg_xvfb_launcher out_var)
  if(NOT ANIMSEG_XVFB_RUN)
    set(${out_var} "" PARENT_SCOPE)
    return()
  endif()
  get_property(display GLOBAL PROPERTY animseg_next_display)
  math(EXPR next "${display} + 10")
  set_property(GLOBAL PROPERTY animseg_next_display ${next})
  set(${out_var} "${ANIMSEG_XVFB_RUN};-a;-n;${display};-s;-screen 0 1600x1200x24 -noreset" PARENT_SCOPE)
endfunction()

add_subdirectory(Kernels)
add_subdirectory(Filters)
if(TARGET AnimSeg::Rendering)
  add_subdirectory(Rendering) # rendering tests, under xvfb-run
endif()
if(ANIMSEG_WRAP_PYTHON)
  add_subdirectory(Python)
endif()
add_subdirectory(ParaView) # the ParaView plugin's test (skips unless ANIMSEG_PARAVIEW_PLUGIN)
