# pcl_grasp::render: the headless OpenCV rasteriser behind pcl_grasp_viewer (Debian's VTK has no
# offscreen backend).
pcl_grasp_add_module(render
  SOURCES
    src/camera.cpp
    src/canvas.cpp
    src/confusion_matrix_figure.cpp
    src/evaluation_record.cpp
    src/grasp_verdict_annotations.cpp
    src/object_figure.cpp
    src/object_figure_data.cpp
    src/object_sheet.cpp
    src/scene_figure.cpp
    src/scene_painter.cpp
  DEPENDS pcl_grasp_pipeline pcl_grasp_grasping pcl_grasp_features pcl_grasp_core ${OpenCV_LIBS})
target_include_directories(pcl_grasp_render SYSTEM PUBLIC ${OpenCV_INCLUDE_DIRS})
