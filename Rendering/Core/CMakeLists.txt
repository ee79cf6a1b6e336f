# One class per vtkAnimSeg*.h/.cxx pair; the class list is the set of such files.
file(GLOB class_sources CONFIGURE_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/vtkAnimSeg*.cxx")
set(classes)
foreach(source IN LISTS class_sources)
  get_filename_component(class "${source}" NAME_WE)
  list(APPEND classes "${class}")
endforeach()
list(SORT classes)
vtk_module_add_module(AnimSeg::Rendering CLASSES ${classes}
  SOURCES AnimSegMarkedPNG.cxx PRIVATE_HEADERS AnimSegMarkedPNG.h)
