#pragma once

#include <pcl_grasp/filters/filter_stage.h>

#include <memory>
#include <string>

namespace pcl_grasp
{
/** An alignment filter (UprightAlignment, PrincipalAxesAlignment) as a stage whose transform() is
 * the alignment's getTransform() from the last apply(). Unlike PclFilterStage, the alignment sees
 * the whole input and applies its own rules: non-finite points are dropped, and an input with fewer
 * than 3 finite points is an InputError. */
template <typename PointT, typename AlignmentT>
class AlignmentStage : public FilterStage<PointT>
{
public:
  using Ptr = std::shared_ptr<AlignmentStage<PointT, AlignmentT>>;
  using ConstPtr = std::shared_ptr<const AlignmentStage<PointT, AlignmentT>>;
  using PointCloud = typename FilterStage<PointT>::PointCloud;

  /** Throws ParameterError for an empty name or a null alignment. */
  AlignmentStage(const std::string& name, const std::shared_ptr<AlignmentT>& alignment);

  std::string name() const override { return name_; }
  void apply(const typename PointCloud::ConstPtr& input, PointCloud& output) override;
  Eigen::Affine3f transform() const override { return alignment_->getTransform(); }

  const std::shared_ptr<AlignmentT>& getAlignment() const { return alignment_; }

private:
  std::string name_;
  std::shared_ptr<AlignmentT> alignment_;
};

}  // namespace pcl_grasp
