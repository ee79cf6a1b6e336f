# The ParaView plugin's test: pvbatch runs TestParaViewPlugin.py under xvfb-run (Debian's
# ParaView renders only through X) against the plugin built in <build>/paraview-plugin.
# The test is registered in every build; it reports SKIP with the reason where the plugin is not
# built (ANIMSEG_PARAVIEW_PLUGIN off), pvbatch or xvfb-run is missing, or (from the script) the
# shared elephant animation is absent.
set(animseg_paraview_skip "")
if(NOT ANIMSEG_PARAVIEW_PLUGIN)
  set(animseg_paraview_skip "the ParaView plugin is not built: configure with -DANIMSEG_PARAVIEW_PLUGIN=ON (Utilities/setup.sh does when paraview-dev is installed)")
else()
  find_program(ANIMSEG_PVBATCH pvbatch)
  animseg_xvfb_launcher(launcher)
  if(NOT ANIMSEG_PVBATCH)
    set(animseg_paraview_skip "pvbatch (Debian package paraview) not found")
  elseif(NOT launcher)
    set(animseg_paraview_skip "xvfb-run not found: pvbatch cannot render")
  endif()
endif()

if(animseg_paraview_skip)
  add_test(NAME ParaView.Plugin COMMAND "${CMAKE_COMMAND}" -E echo "SKIP: ${animseg_paraview_skip}")
else()
  add_test(NAME ParaView.Plugin
    COMMAND ${launcher} "${ANIMSEG_PVBATCH}" "${CMAKE_CURRENT_SOURCE_DIR}/TestParaViewPlugin.py"
    WORKING_DIRECTORY "${CMAKE_CURRENT_BINARY_DIR}")
  set(animseg_paraview_env
    "ANIMSEG_PARAVIEW_PLUGIN=${CMAKE_BINARY_DIR}/paraview-plugin"
    "ANIMSEG_SHARED_DATA=${ANIMSEG_SHARED_DATA}"
    "ANIMSEG_TEST_OUTPUT=${CMAKE_CURRENT_BINARY_DIR}")
  if(ANIMSEG_PARAVIEW_PYTHONPATH)
    list(APPEND animseg_paraview_env "PYTHONPATH=${ANIMSEG_PARAVIEW_PYTHONPATH}")
  endif()
  set_tests_properties(ParaView.Plugin PROPERTIES ENVIRONMENT "${animseg_paraview_env}" TIMEOUT 600
    RESOURCE_LOCK ${ANIMSEG_XVFB_LOCK})
endif()
set_tests_properties(ParaView.Plugin PROPERTIES SKIP_REGULAR_EXPRESSION "SKIP: ")

# The GUI (paraview --script ... --exit) loads the plugin and runs a small chain; its exit code
# does not reflect the script, so the test passes on the script's last line.
find_program(ANIMSEG_PARAVIEW_GUI paraview)
if(animseg_paraview_skip OR NOT ANIMSEG_PARAVIEW_GUI)
  if(NOT animseg_paraview_skip)
    set(animseg_paraview_skip "the paraview GUI executable was not found")
  endif()
  add_test(NAME ParaView.PluginGUI COMMAND "${CMAKE_COMMAND}" -E echo "SKIP: ${animseg_paraview_skip}")
  set_tests_properties(ParaView.PluginGUI PROPERTIES SKIP_REGULAR_EXPRESSION "SKIP: ")
else()
  animseg_xvfb_launcher(launcher)
  add_test(NAME ParaView.PluginGUI
    COMMAND ${launcher} "${ANIMSEG_PARAVIEW_GUI}"
      "--script=${CMAKE_CURRENT_SOURCE_DIR}/TestParaViewGUI.py" --exit
    WORKING_DIRECTORY "${CMAKE_CURRENT_BINARY_DIR}")
  set_tests_properties(ParaView.PluginGUI PROPERTIES
    ENVIRONMENT "${animseg_paraview_env}"
    PASS_REGULAR_EXPRESSION "GUI-CHECK passed"
    TIMEOUT 300 RESOURCE_LOCK ${ANIMSEG_XVFB_LOCK})
endif()
