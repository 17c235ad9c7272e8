# The pcl_grasp Python package (docs/python.md): pcl_grasp/ (its Python files) and the pybind11
# extension pcl_grasp._pcl_grasp built from src/. Both go to ${PCL_GRASP_PYTHON_BUILD_DIR}/pcl_grasp
# (so PYTHONPATH=<build>/python imports it from the build tree) and are installed to
# <prefix>/${PCL_GRASP_PYTHON_INSTALL_DIR}/pcl_grasp.
pybind11_add_module(pcl_grasp_python MODULE NO_EXTRAS
  src/module.cpp
  src/grasp_binding.cpp
  src/gripper_binding.cpp
  src/io_binding.cpp
  src/points_view.cpp
  src/python_errors.cpp
  src/python_pipeline.cpp
  src/python_result.cpp
  src/python_scene_result.cpp
  src/python_values.cpp
  src/signature_binding.cpp)
target_link_libraries(pcl_grasp_python PRIVATE pcl_grasp::pipeline)
target_compile_options(pcl_grasp_python PRIVATE -Wall -Wextra)
target_compile_definitions(pcl_grasp_python PRIVATE PCL_GRASP_VERSION="${PROJECT_VERSION}")

# The installed extension finds the project's libraries in <prefix>/<libdir> from wherever the
# package folder is.
file(RELATIVE_PATH _libdir_from_package
     "${CMAKE_INSTALL_PREFIX}/${PCL_GRASP_PYTHON_INSTALL_DIR}/pcl_grasp"
     "${CMAKE_INSTALL_PREFIX}/${CMAKE_INSTALL_LIBDIR}")
set_target_properties(pcl_grasp_python PROPERTIES
  OUTPUT_NAME _pcl_grasp
  LIBRARY_OUTPUT_DIRECTORY ${PCL_GRASP_PYTHON_BUILD_DIR}/pcl_grasp
  CXX_VISIBILITY_PRESET hidden
  VISIBILITY_INLINES_HIDDEN ON
  INSTALL_RPATH "$ORIGIN/${_libdir_from_package}")

set(package_files pcl_grasp/__init__.py)
foreach(file ${package_files})
  configure_file(${file} ${PCL_GRASP_PYTHON_BUILD_DIR}/${file} COPYONLY)
endforeach()

install(TARGETS pcl_grasp_python LIBRARY DESTINATION ${PCL_GRASP_PYTHON_INSTALL_DIR}/pcl_grasp)
install(FILES ${package_files} DESTINATION ${PCL_GRASP_PYTHON_INSTALL_DIR}/pcl_grasp)
