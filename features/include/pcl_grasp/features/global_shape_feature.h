#pragma once

#include <pcl_grasp/core/errors.h>

#include <pcl/features/feature.h>

#include <Eigen/Core>

#include <cmath>
#include <cstddef>
#include <string>
#include <vector>

namespace pcl_grasp
{
/** Base of the shape-signature features: a global descriptor of the whole object (one output
 * point, like pcl::ESFEstimation), computed from the finite points of the input (or of its
 * indices). Unlike pcl::Feature it builds no search tree, and a missing input or too few usable
 * points is an InputError naming the feature, not a silent empty output. */
template <typename PointInT, typename PointOutT>
class GlobalShapeFeature : public pcl::Feature<PointInT, PointOutT>
{
public:
  using PointCloudOut = typename pcl::Feature<PointInT, PointOutT>::PointCloudOut;

  /** Computes the descriptor into output, a cloud of one point with the input's header; throws
   * InputError on a missing input or too few usable points.
   *
   * Hides pcl::Feature::compute, which first resizes output to one point per input index (a
   * global descriptor then drops all but one): for an object of thousands of points that
   * allocation and its zeroing cost more than some of the features themselves. Called through
   * a pcl::Feature pointer, the base's compute gives the same output. */
  void
  compute(PointCloudOut& output)
  {
    initCompute();
    output.header = this->input_->header;
    this->computeFeature(output);
    deinitCompute();
  }

protected:
  /** pcl::Feature's, made reachable from compute() above (pcl::Feature declares it private). */
  void
  computeFeature(PointCloudOut& output) override = 0;

  explicit GlobalShapeFeature(const std::string& name)
  {
    this->feature_name_ = name;
    this->k_ = 1;  // unused: no neighbourhood search
  }

  bool
  initCompute() override
  {
    if (!this->input_)
      throw InputError(this->getClassName() + ": no input cloud set");
    if (!pcl::PCLBase<PointInT>::initCompute())
      throw InputError(this->getClassName() + ": invalid input or indices");
    return true;
  }

  bool
  deinitCompute() override
  {
    return pcl::PCLBase<PointInT>::deinitCompute();
  }

  /** The finite points of the input (restricted to the indices), in double. Throws InputError if
   * fewer than min_points are left. */
  std::vector<Eigen::Vector3d>
  finitePoints(std::size_t min_points) const
  {
    std::vector<Eigen::Vector3d> points;
    points.reserve(this->indices_->size());
    for (const auto index : *this->indices_) {
      const PointInT& p = (*this->input_)[index];
      if (std::isfinite(p.x) && std::isfinite(p.y) && std::isfinite(p.z))
        points.emplace_back(p.x, p.y, p.z);
    }
    requireFinitePoints(points.size(), min_points);
    return points;
  }

  /** Throws the InputError of finitePoints() if count < min_points. */
  void
  requireFinitePoints(std::size_t count, std::size_t min_points) const
  {
    if (count < min_points)
      throw InputError(this->getClassName() + ": needs at least " + std::to_string(min_points) +
                       " finite points, got " + std::to_string(count));
  }

  /** Makes output the single point of a global descriptor. */
  static void
  makeSinglePoint(PointCloudOut& output)
  {
    output.resize(1);
    output.width = 1;
    output.height = 1;
    output.is_dense = true;
  }
};

}  // namespace pcl_grasp
