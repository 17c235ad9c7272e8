#pragma once

#include <pcl_grasp/core/triangle_mesh.h>
#include <pcl_grasp/io/dataset_manifest.h>

#include <pcl/point_cloud.h>
#include <pcl/point_types.h>

#include <Eigen/Geometry>

#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

namespace pcl_grasp
{
/** How an object mesh becomes the clouds a classifier trains and is tested on.
 * full: one surface sample of the whole mesh (the paper's full models).
 * partial: single views from a virtual Kinect (what a robot sees). */
enum class ViewProtocol
{
  full,
  partial
};

/** "full" or "partial". */
const char*
toString(ViewProtocol protocol);
/** Inverse of toString; throws ParameterError naming the valid values otherwise. */
ViewProtocol
parseViewProtocol(const std::string& name);

/** Which simulator makes a partial view.
 * scanner: VirtualScanner (pixel ray casting of the mesh, axial noise).
 * hpr: HiddenPointRemovalScanner (hidden-point removal of a dense surface sample, axial noise,
 * lateral jitter, disparity quantisation). */
enum class ViewRenderer
{
  scanner,
  hpr
};

/** "scanner" or "hpr". */
const char*
toString(ViewRenderer renderer);
/** Inverse of toString; throws ParameterError naming the valid values otherwise. */
ViewRenderer
parseViewRenderer(const std::string& name);
/** A comma-separated list of renderer names ("scanner,hpr"); ParameterError for an empty list or
 * an unknown name. */
std::vector<ViewRenderer>
parseViewRenderers(const std::string& names);
/** "scanner,hpr" for {scanner, hpr}. */
std::string
toString(const std::vector<ViewRenderer>& renderers);

struct ViewProtocolParameters
{
  std::size_t full_points = 5000;    ///< points of a full view; in [1, MeshSampler::kMaxPoints]
  std::size_t partial_views = 4;     ///< partial views per object; in [1, 1000]
  double min_camera_distance_m = 0.6;  ///< camera to object centre, metres; > 0
  double max_camera_distance_m = 1.2;  ///< metres; >= min_camera_distance_m
  double min_elevation_deg = 15.0;   ///< camera above the table plane, degrees; in [-90, 90]
  double max_elevation_deg = 60.0;   ///< degrees; in [min_elevation_deg, 90]
  bool depth_noise = true;           ///< Kinect axial noise (VirtualScanner::noiseSigma)
  /** Renderers of the partial views: view v (0-based) is made by renderers[v % size], so a list of
   * two alternates and the choice never depends on the random engine; not empty. */
  std::vector<ViewRenderer> renderers = {ViewRenderer::scanner};
  /** Each partial view's axial noise sigma is noiseSigma(z) times a scale drawn uniformly from
   * [min_noise_scale, max_noise_scale] (both finite, 0 <= min <= max); drawn only when min < max,
   * so that the default range [1, 1] leaves the views as they were without it. */
  double min_noise_scale = 1.0;
  double max_noise_scale = 1.0;
  /** scanner: grazing dropout and edge shadows (VirtualScanner::Parameters max_incidence_deg,
   * edge_shadow_px and edge_jump_m; 90 and 0 are off). */
  double max_incidence_deg = 90.0;
  int edge_shadow_px = 0;
  double edge_jump_m = 0.02;
  /** partial: points lower than this above the table are dropped, as a tabletop segmenter drops
   * them with the table (the real views keep points from 5 mm up); metres, >= 0. */
  double min_height_m = 0.0;
  /** Share of the partial views that get the sensor artefacts above (dropout, edge shadows, the
   * height cut), drawn per view; the others are made by an ideal camera. In [0, 1]; drawn only
   * strictly between 0 and 1. */
  double artefact_fraction = 1.0;
  /** hpr: points of the dense surface sample; in [4, MeshSampler::kMaxPoints]. */
  std::size_t hpr_sample_points = 20000;
  double hpr_radius_factor = 100.0;     ///< hpr: flipping radius / farthest point; > 1
  double hpr_lateral_sigma_px = 0.5;    ///< hpr: lateral jitter with depth noise, pixels; >= 0
  double hpr_disparity_step_px = 0.125; ///< hpr: disparity quantisation with noise, pixels; >= 0
  /** A partial view with fewer points is drawn again from a new viewpoint, up to max_redraws
   * times, then skipped (and counted in ViewReport). */
  std::size_t min_partial_points = 200;
  std::size_t max_redraws = 5;       ///< in [0, 100]
  unsigned seed = 1;                 ///< protocol-wide seed, combined with each object's seed
};

/** Pose of one view that makeViews produced. */
struct ViewPose
{
  /** Maps the input mesh (as given, before it is stood on z = 0) into the view's cloud frame. */
  Eigen::Affine3f mesh_to_view = Eigen::Affine3f::Identity();
  double yaw_rad = 0.0;        ///< object turned about +Z before viewing
  double azimuth_rad = 0.0;    ///< partial: camera azimuth about the object, from +X (world)
  double elevation_rad = 0.0;  ///< partial: camera elevation above the table
  double distance_m = 0.0;     ///< partial: camera to the centre of the object's bounds
  std::size_t attempts = 1;    ///< draws this view took (1 = no redraw)
  ViewRenderer renderer = ViewRenderer::scanner;  ///< partial: the simulator that made it
  double noise_scale = 1.0;    ///< partial: multiple of the axial noise sigma (with depth_noise)
  bool artefacts = true;       ///< partial: made with the sensor artefacts (artefact_fraction)
};

/** What makeViews did. */
struct ViewReport
{
  std::vector<ViewPose> poses;     ///< one per returned view, in order
  std::size_t skipped_views = 0;   ///< partial views given up after max_redraws redraws
  std::size_t redraws = 0;         ///< draws rejected for too few points (skipped ones included)
};

/** Throws ParameterError naming the field if a value is outside its documented range. */
void
validateViewProtocolParameters(const ViewProtocolParameters& parameters);

/** The clouds a classifier sees of one object, in a table frame like the real segments'
 * (real_segments.h): +Z up, the table at z = 0, the origin at the cloud's centroid projected onto
 * the table.
 *
 * The mesh (upright, +Z up, metres: see loadUprightMesh) is first stood on z = 0 with the centre of
 * its bounds on the Z axis, then turned by a random yaw about Z.
 * - full: one cloud of full_points points sampled by area (MeshSampler).
 * - partial: partial_views clouds from the renderers (VirtualScanner, HiddenPointRemovalScanner,
 *   in turn), each with its own yaw, a camera at a random azimuth, elevation in
 *   [min_elevation_deg, max_elevation_deg] and distance in
 *   [min_camera_distance_m, max_camera_distance_m], looking at the centre of the object's bounds,
 *   with depth noise if asked (its scale drawn per view) and, in artefact_fraction of them, the
 *   scanner's grazing dropout and edge shadows and the min_height_m cut (ViewPose::artefacts says
 *   which). Both renderers take the same draws, so
 *   a view's pose depends on its position in the sequence, not on its renderer. The renderers give
 *   world (table) coordinates; each view is then
 *   turned about Z so that +X points horizontally from the camera towards the cloud's centroid,
 *   as in the real segments (the camera at y = 0, x < 0). sensor_origin_ and sensor_orientation_
 *   hold the camera in that frame.
 *
 * Angles, distances and sampler/noise seeds come from one std::mt19937_64 seeded by
 * (parameters.seed, object_seed): the same mesh, parameters and seeds always give the same clouds.
 * A partial view that has fewer than min_partial_points points is redrawn; after max_redraws
 * redraws it is skipped, so fewer than partial_views clouds may come back (report->skipped_views).
 *
 * Throws ParameterError for bad parameters, InputError for an empty or degenerate mesh. */
std::vector<pcl::PointCloud<pcl::PointXYZ>>
makeViews(const TriangleMesh& upright_mesh_in_metres, ViewProtocol protocol,
          const ViewProtocolParameters& parameters, std::uint64_t object_seed,
          ViewReport* report = nullptr);

/** A stable seed for an object from its manifest path (FNV-1a of relative_path), so that an object
 * gets the same views whatever else is in the manifest. */
std::uint64_t
objectSeed(const ManifestEntry& entry);

/** Loads a manifest row's mesh (io::loadMesh) with its rotation R and scale_to_m applied: +Z up,
 * metres. Throws InputError "<path>: ..." if the file cannot be read or has no faces. */
TriangleMesh
loadUprightMesh(const ManifestEntry& entry);

}  // namespace pcl_grasp
