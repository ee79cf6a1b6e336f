# One class per vtkAnimSeg*.h/.cxx pair; the class list is the set of such files.
file(GLOB class_sources CONFIGURE_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/vtkAnimSeg*.cxx")
set(classes)
foreach(source IN LISTS class_sources)
  get_filename_component(class "${source}" NAME_WE)
  list(APPEND classes "${class}")
endforeach()
list(SORT classes)
# The output-safety helpers (plain C++, not wrapped): what every writer of AnimSeg, the command
# line and the other modules use to never remove or overwrite what AnimSeg did not write.
set(output_safety AnimSegOutputManifest AnimSegOutputMarks AnimSegOutputSafety AnimSegStagedFile
  AnimSegStagedFolder AnimSegTemporaryRegistry)
# File checks and the PLY parser are private helpers (not wrapped, not installed).
vtk_module_add_module(AnimSeg::IO CLASSES ${classes} NOWRAP_CLASSES ${output_safety}
  PRIVATE_CLASSES AnimSegFileChecks AnimSegPLYReader
  SOURCES AnimSegStagedNames.cxx AnimSegVTPChecks.cxx
  PRIVATE_HEADERS AnimSegStagedNames.h AnimSegIOUtilities.h)
# The generator name that marks AnimSeg's files (AnimSegOutputMarks.h).
vtk_module_definitions(AnimSeg::IO PRIVATE "ANIMSEG_VERSION=\"${PROJECT_VERSION}\"")
