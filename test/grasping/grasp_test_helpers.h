#pragma once

// Generated objects for the grasp tests: surface samples, stood upright by UprightAlignment (with
// yaw normalisation) as the pipeline does, with the transform back to the generator's frame.

#include <pcl_grasp/core/triangle_mesh.h>
#include <pcl_grasp/filters/mesh_sampler.h>
#include <pcl_grasp/filters/upright_alignment.h>
#include <pcl_grasp/grasping/grasp.h>

#include <pcl/common/transforms.h>
#include <pcl/point_types.h>

#include <Eigen/Geometry>

#include <cmath>
#include <cstdint>
#include <memory>

namespace pcl_grasp_test
{
using XYZCloud = pcl::PointCloud<pcl::PointXYZ>;

struct AlignedObject
{
  XYZCloud::Ptr cloud;        ///< in the aligned frame
  Eigen::Affine3f to_input;   ///< aligned frame -> the frame the cloud was given in
};

/** n surface points of the mesh (seeded), moved by input_pose (generator frame -> input frame),
 * then aligned with the input's up direction input_pose * Z. */
inline AlignedObject
alignedSample(const pcl_grasp::TriangleMesh& mesh, std::size_t n = 5000,
              const Eigen::Affine3f& input_pose = Eigen::Affine3f::Identity(),
              std::uint32_t seed = 1)
{
  pcl_grasp::MeshSampler sampler;
  sampler.setInputMesh(std::make_shared<pcl_grasp::TriangleMesh>(mesh));
  sampler.setParameters({n, seed});
  auto generated = std::make_shared<XYZCloud>();
  sampler.sample(*generated);
  auto input = std::make_shared<XYZCloud>();
  pcl::transformPointCloud(*generated, *input, input_pose);

  pcl_grasp::UprightAlignment<pcl::PointXYZ> align;
  pcl_grasp::UprightAlignmentParameters parameters;
  parameters.up = input_pose.linear() * Eigen::Vector3f::UnitZ();
  parameters.normalize_yaw = true;
  align.setParameters(parameters);
  align.setInputCloud(input);
  AlignedObject object{std::make_shared<XYZCloud>(), Eigen::Affine3f::Identity()};
  align.filter(*object.cloud);
  object.to_input = align.getInverseTransform();
  return object;
}

inline double
angleDeg(const Eigen::Vector3f& a, const Eigen::Vector3f& b)
{
  const double c = a.normalized().dot(b.normalized());
  return std::acos(std::max(-1.0, std::min(1.0, c))) * 180.0 / M_PI;
}

/** The frame is orthonormal and right-handed. */
inline bool
isRotation(const Eigen::Matrix3f& frame, float tolerance = 1e-4f)
{
  return (frame.transpose() * frame - Eigen::Matrix3f::Identity()).cwiseAbs().maxCoeff() <
             tolerance &&
         std::abs(frame.determinant() - 1.f) < tolerance;
}

}  // namespace pcl_grasp_test
