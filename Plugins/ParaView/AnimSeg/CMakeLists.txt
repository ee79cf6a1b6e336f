# The plugin: AnimSeg's own VTK modules (their vtk.module files, no copy of the sources), wrapped
# for ParaView's client-server layer, and the server-manager proxies of AnimSeg.xml.
set(animseg_module_files
  "${animseg_root}/Filters/Core/vtk.module"
  "${animseg_root}/Filters/Segmentation/vtk.module"
  "${animseg_root}/IO/Series/vtk.module")
paraview_add_plugin(AnimSeg
  VERSION "${PROJECT_VERSION}"
  MODULES AnimSeg::Core AnimSeg::Segmentation AnimSeg::IO
  MODULE_FILES ${animseg_module_files}
  SERVER_MANAGER_XML AnimSeg.xml
  # The GUI shows the XML's documentation strings as tooltips and in the properties panel; the
  # separate Qt help pages would need Qt5's CMake package (qtbase5-dev) only for that.
  XML_DOCUMENTATION OFF)
