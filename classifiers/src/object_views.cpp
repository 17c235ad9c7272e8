#include <pcl_grasp/classifiers/object_views.h>
#include <pcl_grasp/core/errors.h>
#include <pcl_grasp/filters/hidden_point_removal_scanner.h>
#include <pcl_grasp/filters/mesh_sampler.h>
#include <pcl_grasp/filters/virtual_scanner.h>
#include <pcl_grasp/io/mesh_loader.h>

#include <boost/algorithm/string.hpp>

#include <cmath>
#include <memory>
#include <random>

namespace pcl_grasp
{
namespace
{
constexpr double kPi = 3.14159265358979323846;

std::uint64_t
splitMix64(std::uint64_t x)
{
  x += 0x9e3779b97f4a7c15ull;
  x = (x ^ (x >> 30)) * 0xbf58476d1ce4e5b9ull;
  x = (x ^ (x >> 27)) * 0x94d049bb133111ebull;
  return x ^ (x >> 31);
}

/** Stands the mesh on z = 0 with the centre of its bounds on the Z axis. */
Eigen::Affine3f
placementOf(const TriangleMesh& mesh)
{
  Eigen::Vector3f min_pt, max_pt;
  mesh.getBounds(min_pt, max_pt);
  const Eigen::Vector3f shift(-0.5f * (min_pt.x() + max_pt.x()), -0.5f * (min_pt.y() + max_pt.y()),
                              -min_pt.z());
  return Eigen::Affine3f(Eigen::Translation3f(shift));
}

/** Moves the cloud's centroid, projected onto z = 0, to the origin; returns that translation. */
Eigen::Translation3f
centreOnTable(pcl::PointCloud<pcl::PointXYZ>& cloud)
{
  double sx = 0.0, sy = 0.0;
  for (const auto& p : cloud.points) {
    sx += p.x;
    sy += p.y;
  }
  const double n = cloud.empty() ? 1.0 : static_cast<double>(cloud.size());
  const float cx = static_cast<float>(sx / n), cy = static_cast<float>(sy / n);
  for (auto& p : cloud.points) {
    p.x -= cx;
    p.y -= cy;
  }
  return Eigen::Translation3f(-cx, -cy, 0.f);
}

std::shared_ptr<TriangleMesh>
transformedCopy(const TriangleMesh& mesh, const Eigen::Affine3f& transform)
{
  auto copy = std::make_shared<TriangleMesh>(mesh);
  copy->transform(transform);
  return copy;
}

void
fullView(const TriangleMesh& mesh, const Eigen::Affine3f& placement,
         const ViewProtocolParameters& parameters, std::mt19937_64& engine,
         std::vector<pcl::PointCloud<pcl::PointXYZ>>& views, ViewReport& report)
{
  std::uniform_real_distribution<double> yaw_dist(0.0, 2.0 * kPi);
  ViewPose pose;
  pose.yaw_rad = yaw_dist(engine);
  const std::uint32_t sampler_seed = static_cast<std::uint32_t>(engine());
  const Eigen::Affine3f object_pose =
      Eigen::AngleAxisf(static_cast<float>(pose.yaw_rad), Eigen::Vector3f::UnitZ()) * placement;

  MeshSampler sampler;
  sampler.setInputMesh(transformedCopy(mesh, object_pose));
  sampler.setParameters({parameters.full_points, sampler_seed});
  pcl::PointCloud<pcl::PointXYZ> cloud;
  sampler.sample(cloud);
  pose.mesh_to_view = centreOnTable(cloud) * object_pose;
  views.push_back(std::move(cloud));
  report.poses.push_back(pose);
}

void
partialViews(const TriangleMesh& mesh, const Eigen::Affine3f& placement,
             const ViewProtocolParameters& parameters, std::mt19937_64& engine,
             std::vector<pcl::PointCloud<pcl::PointXYZ>>& views, ViewReport& report)
{
  std::uniform_real_distribution<double> yaw_dist(0.0, 2.0 * kPi);
  std::uniform_real_distribution<double> azimuth_dist(0.0, 2.0 * kPi);
  std::uniform_real_distribution<double> elevation_dist(parameters.min_elevation_deg * kPi / 180.0,
                                                        parameters.max_elevation_deg * kPi / 180.0);
  std::uniform_real_distribution<double> distance_dist(parameters.min_camera_distance_m,
                                                       parameters.max_camera_distance_m);
  Eigen::Vector3f min_pt, max_pt;
  mesh.getBounds(min_pt, max_pt);
  const Eigen::Vector3f target(0.f, 0.f, 0.5f * (max_pt.z() - min_pt.z()));

  std::uniform_real_distribution<double> noise_scale_dist(parameters.min_noise_scale,
                                                          parameters.max_noise_scale);
  const bool draw_noise_scale = parameters.min_noise_scale < parameters.max_noise_scale;
  std::uniform_real_distribution<double> artefact_dist(0.0, 1.0);
  const bool draw_artefacts =
      parameters.artefact_fraction > 0.0 && parameters.artefact_fraction < 1.0;
  VirtualScanner scanner;
  HiddenPointRemovalScanner hpr_scanner;
  for (std::size_t v = 0; v < parameters.partial_views; ++v) {
    const ViewRenderer renderer = parameters.renderers[v % parameters.renderers.size()];
    bool accepted = false;
    for (std::size_t attempt = 0; attempt <= parameters.max_redraws && !accepted; ++attempt) {
      ViewPose pose;
      pose.yaw_rad = yaw_dist(engine);
      pose.azimuth_rad = azimuth_dist(engine);
      pose.elevation_rad = elevation_dist(engine);
      pose.distance_m = distance_dist(engine);
      pose.attempts = attempt + 1;
      pose.renderer = renderer;
      const std::uint32_t noise_seed = static_cast<std::uint32_t>(engine());
      pose.noise_scale = draw_noise_scale ? noise_scale_dist(engine) : parameters.min_noise_scale;
      pose.artefacts = draw_artefacts ? artefact_dist(engine) < parameters.artefact_fraction
                                      : parameters.artefact_fraction > 0.0;

      const Eigen::Affine3f object_pose =
          Eigen::AngleAxisf(static_cast<float>(pose.yaw_rad), Eigen::Vector3f::UnitZ()) *
          placement;
      VirtualScanner::Parameters p;
      VirtualScanner::lookAtSpherical(p, target, static_cast<float>(pose.azimuth_rad),
                                      static_cast<float>(pose.elevation_rad),
                                      static_cast<float>(pose.distance_m));
      pcl::PointCloud<pcl::PointXYZ> cloud;
      if (renderer == ViewRenderer::scanner) {
        p.add_noise = parameters.depth_noise;
        p.noise_scale = static_cast<float>(pose.noise_scale);
        p.seed = noise_seed;
        p.organized = false;
        if (pose.artefacts) {
          p.max_incidence_deg = static_cast<float>(parameters.max_incidence_deg);
          p.edge_shadow_px = parameters.edge_shadow_px;
          p.edge_jump_m = static_cast<float>(parameters.edge_jump_m);
        }
        scanner.setInputMesh(transformedCopy(mesh, object_pose));
        scanner.setParameters(p);
        scanner.scan(cloud);
      }
      else {
        HiddenPointRemovalScanner::Parameters h;
        h.eye = p.eye;
        h.target = p.target;
        h.up = p.up;
        h.min_depth_m = p.min_depth_m;
        h.max_depth_m = p.max_depth_m;
        h.sample_points = parameters.hpr_sample_points;
        h.radius_factor = parameters.hpr_radius_factor;
        h.add_noise = parameters.depth_noise;
        h.noise.axial_scale = static_cast<float>(pose.noise_scale);
        h.noise.lateral_sigma_px = static_cast<float>(parameters.hpr_lateral_sigma_px);
        h.noise.disparity_step_px = static_cast<float>(parameters.hpr_disparity_step_px);
        h.noise.focal_px = p.intrinsics.fx;
        h.seed = noise_seed;
        hpr_scanner.setInputMesh(transformedCopy(mesh, object_pose));
        hpr_scanner.setParameters(h);
        hpr_scanner.scan(cloud);
      }
      if (pose.artefacts && parameters.min_height_m > 0.0) {
        // placement stood the mesh on z = 0: the table.
        const float lowest = static_cast<float>(parameters.min_height_m);
        cloud.erase(std::remove_if(cloud.begin(), cloud.end(),
                                   [lowest](const pcl::PointXYZ& q) { return q.z < lowest; }),
                    cloud.end());
      }
      if (cloud.size() < parameters.min_partial_points) {
        ++report.redraws;
        continue;
      }

      // The scanner's output is in the world (table) frame already. Like the real segments, the
      // view frame has its origin at the cloud's centroid on the table and +X pointing
      // horizontally from the camera towards that centroid.
      const Eigen::Vector3f eye_world = cloud.sensor_origin_.head<3>();
      Eigen::Vector3f centroid = Eigen::Vector3f::Zero();
      for (const auto& point : cloud.points)
        centroid += point.getVector3fMap();
      centroid /= static_cast<float>(cloud.size());
      const float heading = std::atan2(centroid.y() - eye_world.y(), centroid.x() - eye_world.x());
      const Eigen::AngleAxisf turn(-heading, Eigen::Vector3f::UnitZ());
      const Eigen::Vector3f turned_centroid = turn * centroid;
      const Eigen::Affine3f world_to_view =
          Eigen::Translation3f(-turned_centroid.x(), -turned_centroid.y(), 0.f) * turn;
      for (auto& point : cloud.points)
        point.getVector3fMap() = world_to_view * point.getVector3fMap();
      const Eigen::Vector3f eye = world_to_view * eye_world;
      cloud.sensor_origin_ = Eigen::Vector4f(eye.x(), eye.y(), eye.z(), 0.f);
      cloud.sensor_orientation_ = Eigen::Quaternionf(turn.toRotationMatrix()) *
                                  cloud.sensor_orientation_;
      pose.mesh_to_view = world_to_view * object_pose;
      views.push_back(std::move(cloud));
      report.poses.push_back(pose);
      accepted = true;
    }
    if (!accepted)
      ++report.skipped_views;
  }
}
}  // namespace

const char*
toString(ViewProtocol protocol)
{
  return protocol == ViewProtocol::full ? "full" : "partial";
}

const char*
toString(ViewRenderer renderer)
{
  return renderer == ViewRenderer::scanner ? "scanner" : "hpr";
}

ViewRenderer
parseViewRenderer(const std::string& name)
{
  if (name == "scanner")
    return ViewRenderer::scanner;
  if (name == "hpr")
    return ViewRenderer::hpr;
  throw ParameterError("view renderer '" + name + "' is unknown (valid: scanner, hpr)");
}

std::vector<ViewRenderer>
parseViewRenderers(const std::string& names)
{
  std::vector<std::string> items;
  boost::split(items, names, boost::is_any_of(","));
  std::vector<ViewRenderer> renderers;
  for (const auto& item : items)
    if (!item.empty())
      renderers.push_back(parseViewRenderer(boost::trim_copy(item)));
  if (renderers.empty())
    throw ParameterError("view renderers '" + names + "': the list is empty (valid: scanner, hpr)");
  return renderers;
}

std::string
toString(const std::vector<ViewRenderer>& renderers)
{
  std::string text;
  for (const auto renderer : renderers)
    text += (text.empty() ? "" : ",") + std::string(toString(renderer));
  return text;
}

ViewProtocol
parseViewProtocol(const std::string& name)
{
  if (name == "full")
    return ViewProtocol::full;
  if (name == "partial")
    return ViewProtocol::partial;
  throw ParameterError("view protocol '" + name + "' is unknown (valid: full, partial)");
}

void
validateViewProtocolParameters(const ViewProtocolParameters& p)
{
  auto require = [](bool ok, const std::string& field, const std::string& rule) {
    if (!ok)
      throw ParameterError("ViewProtocolParameters: " + field + " " + rule);
  };
  require(p.full_points >= 1 && p.full_points <= MeshSampler::kMaxPoints, "full_points",
          "must be in [1, " + std::to_string(MeshSampler::kMaxPoints) + "] (got " +
              std::to_string(p.full_points) + ")");
  require(p.partial_views >= 1 && p.partial_views <= 1000, "partial_views",
          "must be in [1, 1000] (got " + std::to_string(p.partial_views) + ")");
  require(p.min_camera_distance_m > 0.0 && std::isfinite(p.min_camera_distance_m),
          "min_camera_distance_m", "must be a positive finite number");
  require(p.max_camera_distance_m >= p.min_camera_distance_m &&
              std::isfinite(p.max_camera_distance_m),
          "max_camera_distance_m", "must be finite and >= min_camera_distance_m");
  require(p.min_elevation_deg >= -90.0 && p.min_elevation_deg <= 90.0, "min_elevation_deg",
          "must be in [-90, 90]");
  require(p.max_elevation_deg >= p.min_elevation_deg && p.max_elevation_deg <= 90.0,
          "max_elevation_deg", "must be in [min_elevation_deg, 90]");
  require(!p.renderers.empty(), "renderers", "must name at least one renderer");
  require(std::isfinite(p.min_noise_scale) && p.min_noise_scale >= 0.0, "min_noise_scale",
          "must be a finite number >= 0");
  require(std::isfinite(p.max_noise_scale) && p.max_noise_scale >= p.min_noise_scale,
          "max_noise_scale", "must be finite and >= min_noise_scale");
  require(p.max_incidence_deg > 0.0 && p.max_incidence_deg <= 90.0, "max_incidence_deg",
          "must be in (0, 90]");
  require(p.edge_shadow_px >= 0 && p.edge_shadow_px <= 16, "edge_shadow_px", "must be in [0, 16]");
  require(std::isfinite(p.edge_jump_m) && p.edge_jump_m > 0.0, "edge_jump_m",
          "must be a positive finite number");
  require(std::isfinite(p.min_height_m) && p.min_height_m >= 0.0, "min_height_m",
          "must be a finite number >= 0");
  require(p.artefact_fraction >= 0.0 && p.artefact_fraction <= 1.0, "artefact_fraction",
          "must be in [0, 1]");
  require(p.hpr_sample_points >= 4 && p.hpr_sample_points <= MeshSampler::kMaxPoints,
          "hpr_sample_points",
          "must be in [4, " + std::to_string(MeshSampler::kMaxPoints) + "] (got " +
              std::to_string(p.hpr_sample_points) + ")");
  require(std::isfinite(p.hpr_radius_factor) && p.hpr_radius_factor > 1.0, "hpr_radius_factor",
          "must be a finite number > 1");
  require(std::isfinite(p.hpr_lateral_sigma_px) && p.hpr_lateral_sigma_px >= 0.0,
          "hpr_lateral_sigma_px", "must be a finite number >= 0");
  require(std::isfinite(p.hpr_disparity_step_px) && p.hpr_disparity_step_px >= 0.0,
          "hpr_disparity_step_px", "must be a finite number >= 0");
  require(p.max_redraws <= 100, "max_redraws",
          "must be in [0, 100] (got " + std::to_string(p.max_redraws) + ")");
}

std::vector<pcl::PointCloud<pcl::PointXYZ>>
makeViews(const TriangleMesh& upright_mesh_in_metres, ViewProtocol protocol,
          const ViewProtocolParameters& parameters, std::uint64_t object_seed, ViewReport* report)
{
  validateViewProtocolParameters(parameters);
  if (upright_mesh_in_metres.empty())
    throw InputError("makeViews: the mesh has no triangles");
  std::mt19937_64 engine(splitMix64(splitMix64(parameters.seed) ^ object_seed));
  const Eigen::Affine3f placement = placementOf(upright_mesh_in_metres);
  std::vector<pcl::PointCloud<pcl::PointXYZ>> views;
  ViewReport local;
  ViewReport& r = report ? *report : local;
  r = ViewReport();
  if (protocol == ViewProtocol::full)
    fullView(upright_mesh_in_metres, placement, parameters, engine, views, r);
  else
    partialViews(upright_mesh_in_metres, placement, parameters, engine, views, r);
  return views;
}

std::uint64_t
objectSeed(const ManifestEntry& entry)
{
  std::uint64_t hash = 0xcbf29ce484222325ull;
  for (const unsigned char c : entry.relative_path) {
    hash ^= c;
    hash *= 0x100000001b3ull;
  }
  return hash;
}

TriangleMesh
loadUprightMesh(const ManifestEntry& entry)
{
  io::LoadOptions options;
  options.rotation = entry.rotation;
  options.scale_to_m = entry.scale_to_m;
  return io::loadMesh(entry.path, options);
}

}  // namespace pcl_grasp
