# One class per vtkAnimSeg*.h/.cxx pair; the class list is the set of such files.
file(GLOB class_sources CONFIGURE_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/vtkAnimSeg*.cxx")
set(classes)
foreach(source IN LISTS class_sources)
  get_filename_component(class "${source}" NAME_WE)
  list(APPEND classes "${class}")
endforeach()
list(SORT classes)
vtk_module_add_module(AnimSeg::IOGLTF CLASSES ${classes})
# Debian ships tinygltf as a shared library (libtinygltf-dev, with its JSON and stb
# dependencies built in), so no TINYGLTF_IMPLEMENTATION translation unit is needed here.
vtk_module_find_package(PRIVATE PACKAGE TinyGLTF)
vtk_module_link(AnimSeg::IOGLTF PRIVATE TinyGLTF::TinyGLTF Eigen3::Eigen)
