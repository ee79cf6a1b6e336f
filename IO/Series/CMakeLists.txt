# One class per vtkAnimSeg*.h/.cxx pair; the class list is the set of such files.
file(GLOB class_sources CONFIGURE_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/vtkAnimSeg*.cxx")
set(classes)
foreach(source IN LISTS class_sources)
  get_filename_component(class "${source}" NAME_WE)
  list(APPEND classes "${class}")
endforeach()
list(SORT classes)
# File checks and the PLY parser are private helpers (not wrapped, not installed).
vtk_module_add_module(AnimSeg::IO CLASSES ${classes}
  PRIVATE_CLASSES AnimSegFileChecks AnimSegPLYReader
  SOURCES AnimSegVTPChecks.cxx
  PRIVATE_HEADERS AnimSegIOUtilities.h)
