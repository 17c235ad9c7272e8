#pragma once

#include <pcl_grasp/pipeline/scene_result.h>

#include <pybind11/pybind11.h>

namespace pcl_grasp_python
{
/** pcl_grasp.SceneResult: what Pipeline.classify_scene found in one frame (ScenePipeline). */
struct PythonSceneResult
{
  pcl_grasp::SceneResult result;
};

}  // namespace pcl_grasp_python
