#pragma once

#include <pcl_grasp/core/errors.h>
#include <pcl_grasp/segmentation/tabletop_object_extraction.h>

#include <pcl/PointIndices.h>
#include <pcl/point_types.h>
#include <pcl/search/kdtree.h>
#include <pcl/segmentation/euclidean_cluster_comparator.h>
#include <pcl/segmentation/extract_clusters.h>
#include <pcl/segmentation/extract_polygonal_prism_data.h>
#include <pcl/segmentation/organized_connected_component_segmentation.h>

#include <algorithm>
#include <cmath>
#include <functional>
#include <limits>
#include <numeric>
#include <sstream>

namespace pcl_grasp
{
namespace tabletop_detail
{
inline std::string
text(double value)
{
  std::ostringstream out;
  out << value;
  return out.str();
}

/** Two unit vectors that span the plane of the normal. */
inline void
planeAxes(const Eigen::Vector3f& normal, Eigen::Vector3f& u, Eigen::Vector3f& v)
{
  u = normal.unitOrthogonal();
  v = normal.cross(u);
}

/** Union-find over surface ids. */
inline int
findRoot(std::vector<int>& parent, int i)
{
  while (parent[i] != i) {
    parent[i] = parent[parent[i]];
    i = parent[i];
  }
  return i;
}
}  // namespace tabletop_detail

template <typename PointT>
void
TabletopObjectExtraction<PointT>::setParameters(const Parameters& p)
{
  using tabletop_detail::text;
  const std::string who = std::string(getClassName()) + ": ";
  if (!(std::isfinite(p.min_height_m) && p.min_height_m >= 0.f))
    throw ParameterError(who + "min_height_m (" + text(p.min_height_m) + ") must be finite and >= 0");
  if (!(std::isfinite(p.max_height_m) && p.max_height_m > p.min_height_m))
    throw ParameterError(who + "max_height_m (" + text(p.max_height_m) +
                         ") must be finite and > min_height_m (" + text(p.min_height_m) + ")");
  if (!(std::isfinite(p.cluster_tolerance_m) && p.cluster_tolerance_m > 0.f))
    throw ParameterError(who + "cluster_tolerance_m (" + text(p.cluster_tolerance_m) +
                         ") must be finite and > 0");
  if (!(std::isfinite(p.surface_tolerance_m) && p.surface_tolerance_m > 0.f &&
        p.surface_tolerance_m <= p.cluster_tolerance_m))
    throw ParameterError(who + "surface_tolerance_m (" + text(p.surface_tolerance_m) +
                         ") must lie in (0, cluster_tolerance_m = " + text(p.cluster_tolerance_m) +
                         "]");
  if (p.min_surface_points < 1)
    throw ParameterError(who + "min_surface_points must be >= 1");
  if (p.min_cluster_points < 1)
    throw ParameterError(who + "min_cluster_points must be >= 1");
  if (p.max_cluster_points < p.min_cluster_points)
    throw ParameterError(who + "max_cluster_points (" + std::to_string(p.max_cluster_points) +
                         ") must be >= min_cluster_points (" +
                         std::to_string(p.min_cluster_points) + ")");
  parameters_ = p;
}

template <typename PointT>
void
TabletopObjectExtraction<PointT>::setTable(const TablePlane& table)
{
  const std::string who = getClassName();
  if (!table.found)
    throw InputError(who + ": setTable: no table (" +
                     (table.problem.empty() ? std::string("not found") : table.problem) + ")");
  if (table.hull.size() < 3)
    throw InputError(who + ": setTable: the table's hull has " +
                     std::to_string(table.hull.size()) + " vertices, fewer than 3");
  if (!table.coefficients.allFinite() || !(table.normal().norm() > 0.f))
    throw InputError(who + ": setTable: the table's plane is not finite");
  table_ = table;
  table_.coefficients /= table.normal().norm();
  table_.inliers.clear();
  has_table_ = true;
}

template <typename PointT>
void
TabletopObjectExtraction<PointT>::extractAboveTable()
{
  above_.clear();
  const Eigen::Vector3f normal = table_.normal();
  Eigen::Vector3f u, v;
  tabletop_detail::planeAxes(normal, u, v);
  Eigen::Vector2f lo = Eigen::Vector2f::Constant(std::numeric_limits<float>::max()), hi = -lo;
  for (const auto& vertex : table_.hull) {
    const Eigen::Vector2f q(u.dot(vertex), v.dot(vertex));
    lo = lo.cwiseMin(q);
    hi = hi.cwiseMax(q);
  }
  // The cheap tests first: the prism then projects and tests against the polygon only these.
  auto candidates = std::make_shared<pcl::Indices>();
  for (std::size_t i = 0; i < input_->size(); ++i) {
    const Eigen::Vector3f p = (*input_)[i].getVector3fMap();
    if (!p.allFinite())
      continue;
    const float h = table_.height(p);
    if (!(h > parameters_.min_height_m && h <= parameters_.max_height_m))
      continue;
    const Eigen::Vector2f q(u.dot(p), v.dot(p));
    if ((q.array() >= lo.array()).all() && (q.array() <= hi.array()).all())
      candidates->push_back(static_cast<pcl::index_t>(i));
  }
  if (candidates->empty())
    return;
  auto hull = std::make_shared<PointCloud>();
  for (const auto& vertex : table_.hull) {
    PointT p;
    p.getVector3fMap() = vertex;
    hull->push_back(p);
  }
  // The viewpoint on the table's upper side, so that the prism's heights have the table's sign.
  const Eigen::Vector3f above_point = table_.hull.front() + normal;
  pcl::ExtractPolygonalPrismData<PointT> prism;
  prism.setInputCloud(input_);
  prism.setIndices(candidates);
  prism.setInputPlanarHull(hull);
  prism.setHeightLimits(parameters_.min_height_m, parameters_.max_height_m);
  prism.setViewPoint(above_point.x(), above_point.y(), above_point.z());
  pcl::PointIndices inside;
  prism.segment(inside);
  above_ = std::move(inside.indices);
  // The prism keeps the candidates' (ascending) order; sorted in case a version does not.
  if (!std::is_sorted(above_.begin(), above_.end()))
    std::sort(above_.begin(), above_.end());
}

template <typename PointT>
std::vector<pcl::Indices>
TabletopObjectExtraction<PointT>::clusterOrganized() const
{
  const std::size_t width = input_->width;
  const auto measured = measuredPoint();
  // The masked bounding rectangle of the points above the table: the rest of the image is NaN,
  // which the connected components skip.
  std::size_t u0 = width, u1 = 0, v0 = input_->height, v1 = 0;
  for (const auto i : above_) {
    const std::size_t u = static_cast<std::size_t>(i) % width,
                      v = static_cast<std::size_t>(i) / width;
    u0 = std::min(u0, u);
    u1 = std::max(u1, u);
    v0 = std::min(v0, v);
    v1 = std::max(v1, v);
  }
  const std::size_t crop_width = u1 - u0 + 1, crop_height = v1 - v0 + 1;
  pcl::PointXYZ nan;
  nan.x = nan.y = nan.z = std::numeric_limits<float>::quiet_NaN();
  auto crop = std::make_shared<pcl::PointCloud<pcl::PointXYZ>>(
      static_cast<std::uint32_t>(crop_width), static_cast<std::uint32_t>(crop_height), nan);
  crop->is_dense = false;
  for (const auto i : above_) {
    const std::size_t u = static_cast<std::size_t>(i) % width,
                      v = static_cast<std::size_t>(i) / width;
    (*crop)[(v - v0) * crop_width + (u - u0)].getVector3fMap() = (*input_)[i].getVector3fMap();
  }
  auto comparator = std::make_shared<pcl::EuclideanClusterComparator<pcl::PointXYZ, pcl::Label>>();
  comparator->setInputCloud(crop);
  comparator->setDistanceThreshold(parameters_.surface_tolerance_m, false);
  pcl::OrganizedConnectedComponentSegmentation<pcl::PointXYZ, pcl::Label> components(comparator);
  components.setInputCloud(crop);
  pcl::PointCloud<pcl::Label> labels;
  std::vector<pcl::PointIndices> surfaces_in_crop;
  components.segment(labels, surfaces_in_crop);

  // Surfaces, in input indices, with their bounds.
  std::vector<pcl::Indices> surfaces;
  std::vector<Eigen::Vector3f> lo, hi;
  for (const auto& surface : surfaces_in_crop) {
    if (surface.indices.size() < parameters_.min_surface_points)
      continue;
    pcl::Indices indices;
    indices.reserve(surface.indices.size());
    Eigen::Vector3f a = Eigen::Vector3f::Constant(std::numeric_limits<float>::max()), b = -a;
    for (const auto k : surface.indices) {
      const std::size_t u = static_cast<std::size_t>(k) % crop_width + u0,
                        v = static_cast<std::size_t>(k) / crop_width + v0;
      indices.push_back(static_cast<pcl::index_t>(v * width + u));
      const Eigen::Vector3f q = measured((*crop)[k].getVector3fMap());
      a = a.cwiseMin(q);
      b = b.cwiseMax(q);
    }
    surfaces.push_back(std::move(indices));
    lo.push_back(a);
    hi.push_back(b);
  }

  // Join surfaces closer than the cluster tolerance (only the points of each near the other's
  // bounds can be that close).
  const float tolerance = parameters_.cluster_tolerance_m;
  std::vector<int> parent(surfaces.size());
  std::iota(parent.begin(), parent.end(), 0);
  std::vector<Eigen::Vector3f> a_near, b_near;
  for (std::size_t i = 0; i < surfaces.size(); ++i)
    for (std::size_t j = i + 1; j < surfaces.size(); ++j) {
      if (((lo[i].array() - tolerance) > hi[j].array()).any() ||
          ((lo[j].array() - tolerance) > hi[i].array()).any())
        continue;
      if (tabletop_detail::findRoot(parent, static_cast<int>(i)) ==
          tabletop_detail::findRoot(parent, static_cast<int>(j)))
        continue;
      const auto near = [&](const pcl::Indices& from, std::size_t other,
                            std::vector<Eigen::Vector3f>& out) {
        out.clear();
        for (const auto k : from) {
          const Eigen::Vector3f p = measured((*input_)[k].getVector3fMap());
          if (((p.array() >= lo[other].array() - tolerance) &&
               (p.array() <= hi[other].array() + tolerance))
                  .all())
            out.push_back(p);
        }
      };
      near(surfaces[i], j, a_near);
      near(surfaces[j], i, b_near);
      if (!a_near.empty() && !b_near.empty() &&
          tabletop_detail::closerThan(a_near, b_near, tolerance))
        parent[tabletop_detail::findRoot(parent, static_cast<int>(j))] =
            tabletop_detail::findRoot(parent, static_cast<int>(i));
    }
  std::vector<pcl::Indices> clusters;
  std::vector<int> cluster_of(surfaces.size(), -1);
  for (std::size_t i = 0; i < surfaces.size(); ++i) {
    const int root = tabletop_detail::findRoot(parent, static_cast<int>(i));
    if (cluster_of[root] < 0) {
      cluster_of[root] = static_cast<int>(clusters.size());
      clusters.emplace_back();
    }
    pcl::Indices& cluster = clusters[cluster_of[root]];
    cluster.insert(cluster.end(), surfaces[i].begin(), surfaces[i].end());
  }
  return clusters;
}

template <typename PointT>
std::function<Eigen::Vector3f(const Eigen::Vector3f&)>
TabletopObjectExtraction<PointT>::measuredPoint() const
{
  if (!parameters_.measure_along_table)
    return [](const Eigen::Vector3f& p) { return p; };
  Eigen::Vector3f u, v;
  tabletop_detail::planeAxes(table_.normal(), u, v);
  return [u, v](const Eigen::Vector3f& p) { return Eigen::Vector3f(u.dot(p), v.dot(p), 0.f); };
}

template <typename PointT>
std::vector<pcl::Indices>
TabletopObjectExtraction<PointT>::clusterUnorganized() const
{
  // The points as the clustering measures them (seen from above, or as they are), in above_'s
  // order: the clusters' indices map back through it.
  const auto measured = measuredPoint();
  auto points = std::make_shared<pcl::PointCloud<pcl::PointXYZ>>();
  points->resize(above_.size());
  for (std::size_t k = 0; k < above_.size(); ++k)
    (*points)[k].getVector3fMap() = measured((*input_)[above_[k]].getVector3fMap());
  auto tree = std::make_shared<pcl::search::KdTree<pcl::PointXYZ>>(false);
  pcl::EuclideanClusterExtraction<pcl::PointXYZ> extraction;
  extraction.setInputCloud(points);
  extraction.setSearchMethod(tree);
  extraction.setClusterTolerance(parameters_.cluster_tolerance_m);
  extraction.setMinClusterSize(1);
  extraction.setMaxClusterSize(std::numeric_limits<pcl::uindex_t>::max());
  std::vector<pcl::PointIndices> found;
  extraction.extract(found);
  std::vector<pcl::Indices> clusters;
  for (const auto& cluster : found) {
    pcl::Indices indices;
    indices.reserve(cluster.indices.size());
    for (const auto k : cluster.indices)
      indices.push_back(above_[k]);
    clusters.push_back(std::move(indices));
  }
  return clusters;
}

template <typename PointT>
TabletopObject
TabletopObjectExtraction<PointT>::describe(pcl::Indices indices) const
{
  TabletopObject object;
  std::sort(indices.begin(), indices.end());
  object.indices = std::move(indices);
  const Eigen::Vector3f normal = table_.normal();
  Eigen::Vector3f u, v;
  tabletop_detail::planeAxes(normal, u, v);
  Eigen::Vector3d sum = Eigen::Vector3d::Zero();
  for (const auto i : object.indices)
    sum += (*input_)[i].getVector3fMap().template cast<double>();
  const Eigen::Vector3d mean = sum / static_cast<double>(object.indices.size());
  object.centroid = mean.cast<float>();
  // The major axis of the spread along the table.
  double suu = 0.0, svv = 0.0, suv = 0.0;
  for (const auto i : object.indices) {
    const Eigen::Vector3d d = (*input_)[i].getVector3fMap().template cast<double>() - mean;
    const double a = d.dot(u.cast<double>()), b = d.dot(v.cast<double>());
    suu += a * a;
    svv += b * b;
    suv += a * b;
  }
  const float angle = static_cast<float>(0.5 * std::atan2(2.0 * suv, suu - svv));
  const Eigen::Vector3f x = std::cos(angle) * u + std::sin(angle) * v;
  const Eigen::Vector3f y = normal.cross(x);
  Eigen::Matrix3f rotation;
  rotation << x, y, normal;
  Eigen::Vector3f lo = Eigen::Vector3f::Constant(std::numeric_limits<float>::max()), hi = -lo;
  for (const auto i : object.indices) {
    const Eigen::Vector3f local = rotation.transpose() * ((*input_)[i].getVector3fMap());
    lo = lo.cwiseMin(local);
    hi = hi.cwiseMax(local);
  }
  object.box.rotation = rotation;
  object.box.half_extents = 0.5f * (hi - lo);
  object.box.centre = rotation * (0.5f * (lo + hi));
  object.min_height_m = lo.z() + table_.coefficients[3];
  object.max_height_m = hi.z() + table_.coefficients[3];
  return object;
}

template <typename PointT>
void
TabletopObjectExtraction<PointT>::segment(std::vector<TabletopObject>& objects)
{
  objects.clear();
  above_.clear();
  const std::string who = getClassName();
  if (!input_)
    throw InputError(who + ": no input cloud");
  if (!has_table_)
    throw InputError(who + ": no table set (setTable)");
  extractAboveTable();
  if (above_.empty())
    return;
  std::vector<pcl::Indices> clusters =
      input_->isOrganized() ? clusterOrganized() : clusterUnorganized();
  std::stable_sort(clusters.begin(), clusters.end(),
                   [](const pcl::Indices& a, const pcl::Indices& b) { return a.size() > b.size(); });
  for (auto& cluster : clusters)
    if (cluster.size() >= parameters_.min_cluster_points &&
        cluster.size() <= parameters_.max_cluster_points)
      objects.push_back(describe(std::move(cluster)));
}

}  // namespace pcl_grasp
