#pragma once

#include <pcl/point_cloud.h>

#include <Eigen/Geometry>

#include <memory>
#include <string>

namespace pcl_grasp
{
/** One step of a point-cloud pipeline: a named cloud -> cloud operation, built from a configuration
 * and run in sequence. A stage that moves the points (an alignment) reports how through transform(),
 * so that results computed downstream can be mapped back to the input frame. */
template <typename PointT>
class FilterStage
{
public:
  using Ptr = std::shared_ptr<FilterStage<PointT>>;
  using ConstPtr = std::shared_ptr<const FilterStage<PointT>>;
  using PointCloud = pcl::PointCloud<PointT>;

  virtual ~FilterStage() = default;

  /** The stage's name as given in the configuration; every error message starts with it. */
  virtual std::string name() const = 0;

  /** Runs the stage. output may be the same object as *input. Throws InputError for a missing
   * input or one the stage cannot process. */
  virtual void apply(const typename PointCloud::ConstPtr& input, PointCloud& output) = 0;

  /** Input frame -> output frame of the last apply(); identity for stages that do not move points. */
  virtual Eigen::Affine3f transform() const { return Eigen::Affine3f::Identity(); }
};

}  // namespace pcl_grasp
