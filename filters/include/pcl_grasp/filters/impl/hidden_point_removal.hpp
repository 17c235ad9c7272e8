#pragma once

#include <pcl_grasp/core/errors.h>
#include <pcl_grasp/filters/hidden_point_removal.h>

#include <pcl/PointIndices.h>
#include <pcl/point_types.h>
#include <pcl/surface/convex_hull.h>

#include <algorithm>
#include <cmath>
#include <sstream>
#include <string>
#include <vector>

namespace pcl_grasp
{
template <typename PointT>
void
HiddenPointRemoval<PointT>::setParameters(const Parameters& parameters)
{
  const std::string who = getClassName();
  if (!parameters.viewpoint.allFinite())
    throw ParameterError(who + ": viewpoint must be finite");
  if (!(parameters.radius_factor > 1.0) || !std::isfinite(parameters.radius_factor)) {
    std::ostringstream message;
    message << who << ": radius_factor must be a finite number > 1 (got "
            << parameters.radius_factor << ")";
    throw ParameterError(message.str());
  }
  parameters_ = parameters;
}

template <typename PointT>
void
HiddenPointRemoval<PointT>::requireInput() const
{
  if (!this->input_)
    throw InputError(std::string(getClassName()) + ": no input cloud set");
}

template <typename PointT>
void
HiddenPointRemoval<PointT>::filter(PointCloud& output)
{
  requireInput();
  pcl::FilterIndices<PointT>::filter(output);
}

template <typename PointT>
void
HiddenPointRemoval<PointT>::filter(pcl::Indices& indices)
{
  requireInput();
  pcl::FilterIndices<PointT>::filter(indices);
}

template <typename PointT>
void
HiddenPointRemoval<PointT>::applyFilter(pcl::Indices& indices)
{
  const std::string who = getClassName();
  const pcl::Indices& selected = *this->indices_;
  if (selected.empty())
    throw InputError(who + ": the input cloud (or its selection) is empty");
  if (selected.size() < 4)
    throw InputError(who + ": needs at least 4 points for a 3D convex hull (got " +
                     std::to_string(selected.size()) + ")");

  // Relative to the viewpoint, in double: with R a hundred times the object's distance the
  // flipped points of one object differ by far less than float resolution at R.
  const Eigen::Vector3d viewpoint = parameters_.viewpoint.cast<double>();
  std::vector<Eigen::Vector3d> relative(selected.size());
  std::vector<double> distance(selected.size());
  double max_distance = 0.0;
  for (std::size_t k = 0; k < selected.size(); ++k) {
    const PointT& point = (*this->input_)[selected[k]];
    if (!std::isfinite(point.x) || !std::isfinite(point.y) || !std::isfinite(point.z))
      throw InputError(who + ": point " + std::to_string(selected[k]) +
                       " is not finite (remove NaN points first, e.g. "
                       "pcl::removeNaNFromPointCloud)");
    relative[k] = point.getVector3fMap().template cast<double>() - viewpoint;
    distance[k] = relative[k].norm();
    if (!(distance[k] > 0.0))
      throw InputError(who + ": point " + std::to_string(selected[k]) +
                       " lies at the viewpoint");
    max_distance = std::max(max_distance, distance[k]);
  }

  // Katz et al.'s spherical flipping, in double. The flipped points lie in a thin shell near
  // radius 2R, so they are handed to qhull (in float) relative to their centroid and scaled by
  // 1 / R: the shell's thickness and curvature, which decide the hull, would otherwise drown in
  // float rounding of coordinates of order 2R.
  const double radius = parameters_.radius_factor * max_distance;
  std::vector<Eigen::Vector3d> flipped_points(selected.size() + 1, Eigen::Vector3d::Zero());
  Eigen::Vector3d centroid = Eigen::Vector3d::Zero();
  for (std::size_t k = 0; k < selected.size(); ++k) {
    flipped_points[k] = relative[k] * ((2.0 * radius - distance[k]) / (distance[k] * radius));
    centroid += flipped_points[k];
  }
  centroid /= static_cast<double>(selected.size());
  const std::size_t viewpoint_index = selected.size();  // the viewpoint stays at the origin
  pcl::PointCloud<pcl::PointXYZ>::Ptr flipped(new pcl::PointCloud<pcl::PointXYZ>);
  flipped->resize(flipped_points.size());
  for (std::size_t k = 0; k < flipped_points.size(); ++k)
    (*flipped)[k].getVector3fMap() = (flipped_points[k] - centroid).cast<float>();

  pcl::ConvexHull<pcl::PointXYZ> hull;
  hull.setDimension(3);
  hull.setComputeAreaVolume(false);
  hull.setInputCloud(flipped);
  pcl::PointCloud<pcl::PointXYZ> hull_points;
  std::vector<pcl::Vertices> polygons;
  hull.reconstruct(hull_points, polygons);
  pcl::PointIndices hull_indices;
  hull.getHullPointIndices(hull_indices);
  if (hull_indices.indices.empty())
    throw InputError(who + ": the points and the viewpoint are degenerate (coplanar or "
                           "collinear); qhull found no 3D hull");

  std::vector<char> visible(selected.size(), 0);
  bool viewpoint_on_hull = false;
  for (const auto index : hull_indices.indices) {
    if (static_cast<std::size_t>(index) == viewpoint_index)
      viewpoint_on_hull = true;
    else
      visible[index] = 1;
  }
  // The viewpoint is a hull vertex exactly when every point direction lies in an open half-space,
  // that is when the viewpoint is outside the convex hull of the points (flipping only rescales
  // each point along its direction).
  if (!viewpoint_on_hull)
    throw InputError(who + ": the viewpoint lies inside the convex hull of the points; hidden-"
                           "point removal needs a camera outside the object");

  indices.clear();
  indices.reserve(selected.size());
  if (this->extract_removed_indices_)
    this->removed_indices_->clear();
  // Ascending input order whatever the order of the selection.
  std::vector<std::size_t> order(selected.size());
  for (std::size_t k = 0; k < order.size(); ++k)
    order[k] = k;
  std::sort(order.begin(), order.end(),
            [&selected](std::size_t a, std::size_t b) { return selected[a] < selected[b]; });
  for (const std::size_t k : order) {
    if (static_cast<bool>(visible[k]) != this->negative_)
      indices.push_back(selected[k]);
    else if (this->extract_removed_indices_)
      this->removed_indices_->push_back(selected[k]);
  }
}

}  // namespace pcl_grasp
