# pcl_grasp::pipeline: headers in pcl_grasp/include/pcl_grasp/pipeline (installed with core's),
# sources in pcl_grasp/src/pipeline. Defined after the modules it chains.
file(GLOB pipeline_sources CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/pcl_grasp/src/pipeline/*.cpp)
if(pipeline_sources)
  pcl_grasp_add_module(pipeline SHARES_HEADERS INCLUDE_DIR ${PROJECT_SOURCE_DIR}/pcl_grasp/include
    SOURCES ${pipeline_sources}
    DEPENDS pcl_grasp_grasping pcl_grasp_classifiers pcl_grasp_features pcl_grasp_io
            pcl_grasp_filters pcl_grasp_core yaml-cpp)
  # The source tree's models, the last place defaultConfigPath() looks (after an install's).
  target_compile_definitions(pcl_grasp_pipeline PRIVATE
    PCL_GRASP_SOURCE_MODELS_DIR="${PROJECT_SOURCE_DIR}/models")
endif()

# pcl_grasp::render: the headless OpenCV rasteriser behind pcl_grasp_viewer (headers in
# pcl_grasp/include/pcl_grasp/render, sources in pcl_grasp/src/render).
file(GLOB render_sources CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/pcl_grasp/src/render/*.cpp)
if(render_sources AND pipeline_sources)
  pcl_grasp_add_module(render SHARES_HEADERS INCLUDE_DIR ${PROJECT_SOURCE_DIR}/pcl_grasp/include
    SOURCES ${render_sources}
    DEPENDS pcl_grasp_pipeline pcl_grasp_grasping pcl_grasp_features pcl_grasp_core ${OpenCV_LIBS})
  target_include_directories(pcl_grasp_render SYSTEM PUBLIC ${OpenCV_INCLUDE_DIRS})
endif()
