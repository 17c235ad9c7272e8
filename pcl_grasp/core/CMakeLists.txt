# pcl_grasp::core, the ground floor: errors, the triangle mesh, the name registry, per-thread
# buffers. Depends on PCL and Eigen only.
pcl_grasp_add_module(core
  SOURCES
    src/triangle_mesh.cpp
  DEPENDS ${PCL_LIBRARIES} Eigen3::Eigen Boost::boost)
target_include_directories(pcl_grasp_core SYSTEM PUBLIC ${PCL_INCLUDE_DIRS})
