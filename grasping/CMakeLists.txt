file(GLOB grasping_sources CONFIGURE_DEPENDS src/*.cpp)
if(grasping_sources)
  pcl_grasp_add_module(grasping SOURCES ${grasping_sources}
                       DEPENDS pcl_grasp_features pcl_grasp_filters pcl_grasp_core)
endif()
