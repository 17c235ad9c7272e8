# Core: errors, mesh and point types, file readers and writers, synthetic objects, dataset manifest.
file(GLOB_RECURSE core_sources CONFIGURE_DEPENDS src/*.cpp)
list(FILTER core_sources EXCLUDE REGEX ".*/src/(object_loader|pipeline|render)/.*")
pcl_grasp_add_module(core SOURCES ${core_sources}
  DEPENDS ${PCL_LIBRARIES} Eigen3::Eigen Boost::boost)
target_include_directories(pcl_grasp_core SYSTEM PUBLIC ${PCL_INCLUDE_DIRS})

# The one-call object loader sits above the filters because meshes are sampled on load.
file(GLOB loader_sources CONFIGURE_DEPENDS src/object_loader/*.cpp)
if(loader_sources)
  pcl_grasp_add_module(io SHARES_HEADERS SOURCES ${loader_sources}
    DEPENDS pcl_grasp_core pcl_grasp_filters)
endif()
