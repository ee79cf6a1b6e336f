# One class per vtkAnimSeg*.h/.cxx pair; the class list is the set of such files.
file(GLOB class_sources CONFIGURE_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/vtkAnimSeg*.cxx")
set(classes)
foreach(source IN LISTS class_sources)
  get_filename_component(class "${source}" NAME_WE)
  list(APPEND classes "${class}")
endforeach()
list(SORT classes)
# The filters' private helpers (not wrapped): the shared mesh topology, the cache keys.
vtk_module_add_module(AnimSeg::Segmentation
  CLASSES ${classes}
  SOURCES AnimSegMeshTopology.cxx
  PRIVATE_HEADERS AnimSegMeshTopology.h AnimSegInputKey.h)
