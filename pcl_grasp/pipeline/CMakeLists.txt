# pcl_grasp::pipeline: Pipeline<PointT>, its YAML configuration and registries, and the Classify
# facade; ScenePipeline<PointT> and ClassifyScene for whole frames. Sits above every stage module.
pcl_grasp_add_module(pipeline
  SOURCES
    src/classify.cpp
    src/classify_record.cpp
    src/classify_scene.cpp
    src/file_classification.cpp
    src/filter_stage_registry.cpp
    src/pipeline.cpp
    src/pipeline_config.cpp
    src/result_json.cpp
    src/scene_pipeline.cpp
    src/scene_result_json.cpp
    src/sensor_origin.cpp
  DEPENDS pcl_grasp_segmentation pcl_grasp_grasping pcl_grasp_classifiers pcl_grasp_features
          pcl_grasp_io pcl_grasp_filters pcl_grasp_core yaml-cpp)
# The source tree's models, the last place defaultConfigPath() looks (after an install's).
target_compile_definitions(pcl_grasp_pipeline PRIVATE
  PCL_GRASP_SOURCE_MODELS_DIR="${PROJECT_SOURCE_DIR}/models")
