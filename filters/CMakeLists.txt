file(GLOB filter_sources CONFIGURE_DEPENDS src/*.cpp)
pcl_grasp_add_module(filters SOURCES ${filter_sources} DEPENDS pcl_grasp_core)
