#pragma once

#include <pcl_grasp/grasping/grasp_quality.h>
#include <pcl_grasp/render/figure_annotations.h>

#include <Eigen/Geometry>

namespace pcl_grasp
{
/** What an ObjectFigure shows of a GraspQuality verdict: each contact found as a kContact marker
 * ("c0", "c1") with its outward normal as an arrow normal_length_m long, and caption lines: the
 * verdict ("check: success" in kSuccess, or "check: failed: <names>" in kFailure), every check's
 * value (lengths in mm), and the first failed check's detail.
 *
 * to_figure maps the verdict's frame (the grasp's and the mesh's) to the figure's, e.g.
 * PipelineResult::input_to_aligned for a grasp checked in the input frame. */
FigureAnnotations
makeGraspVerdictAnnotations(const GraspVerdict& verdict,
                            const Eigen::Affine3f& to_figure = Eigen::Affine3f::Identity(),
                            float normal_length_m = 0.02f);

}  // namespace pcl_grasp
