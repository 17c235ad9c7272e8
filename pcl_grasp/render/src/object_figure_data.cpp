#include <pcl_grasp/core/errors.h>
#include <pcl_grasp/features/cylinder_handle_estimation.h>
#include <pcl_grasp/grasping/plate_rim_grasp.h>
#include <pcl_grasp/render/object_figure_data.h>

#include <algorithm>
#include <cmath>
#include <limits>

namespace pcl_grasp
{
ObjectFigureData
ObjectFigureData::fromResult(const PipelineResult& result, const std::string& name,
                             const GripperModel& gripper)
{
  if (!result.aligned_cloud)
    throw InputError("ObjectFigureData: " + name + ": the pipeline result has no aligned cloud");
  ObjectFigureData data;
  data.name = name;
  data.cloud = result.aligned_cloud;
  data.label = result.label;
  data.classes = result.classes;
  data.margins = result.margins;
  data.rejected = result.rejected;
  data.has_grasp = result.has_grasp;
  if (result.has_grasp)
    data.grasp = result.grasp.transformed(result.input_to_aligned);
  if (result.sensor_origin)
    data.sensor_origin = result.input_to_aligned * *result.sensor_origin;
  data.gripper = gripper;
  data.timings_ms = result.timings_ms;
  data.warnings = result.warnings;
  data.computeRoles();
  return data;
}

void
ObjectFigureData::computeRoles()
{
  handle_indices.clear();
  has_cylinder = false;
  bucket_maxima.clear();
  if (!cloud || cloud->empty())
    return;

  CylinderHandleEstimation<pcl::PointXYZ> estimation;
  estimation.setInputCloud(cloud);
  pcl::PointCloud<pcl::Histogram<1>> value;
  try {
    estimation.compute(value);
    handle_indices = estimation.getHandleIndices();
    float z_min = std::numeric_limits<float>::infinity(), z_max = -z_min;
    for (const auto& p : *cloud)
      if (std::isfinite(p.x) && std::isfinite(p.y) && std::isfinite(p.z)) {
        z_min = std::min(z_min, p.z);
        z_max = std::max(z_max, p.z);
      }
    cylinder.axis_point = estimation.getAxisPoint().cast<float>();
    cylinder.axis_direction = estimation.getAxisDirection().cast<float>().normalized();
    cylinder.radius = static_cast<float>(estimation.getRadius());
    cylinder.height = z_max - z_min;
    has_cylinder = cylinder.radius > 0.f && std::isfinite(cylinder.radius) &&
                   cylinder.axis_point.allFinite() && std::isfinite(cylinder.height);
  }
  catch (const Error& e) {
    warnings.push_back(std::string("viewer: no cylinder fit: ") + e.what());
  }

  if (label == "plate" || (has_grasp && grasp.strategy == "plate_rim")) {
    PlateRimGrasp rim;
    try {
      rim.estimate({cloud, "plate", gripper, std::nullopt});
    }
    catch (const Error& e) {
      warnings.push_back(std::string("viewer: no rim buckets: ") + e.what());
    }
    bucket_maxima = rim.getBucketMaxima();
  }
}

}  // namespace pcl_grasp
