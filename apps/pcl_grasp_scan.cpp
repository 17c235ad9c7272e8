// pcl_grasp_scan: a mesh in, a full surface sample or N partial depth-camera views out, as PCD.
#include "app_main.h"
#include "command_line.h"
#include "read_limits_options.h"
#include "save_cloud.h"

#include <pcl_grasp/core/errors.h>
#include <pcl_grasp/filters/mesh_sampler.h>
#include <pcl_grasp/filters/virtual_scanner.h>
#include <pcl_grasp/io/load_options.h>
#include <pcl_grasp/io/mesh_loader.h>

#include <pcl/io/pcd_io.h>
#include <pcl/point_types.h>

#include <boost/program_options.hpp>

#include <cmath>
#include <cstdint>
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <memory>
#include <random>
#include <string>

namespace
{
namespace po = boost::program_options;
using pcl_grasp::ParameterError;
using pcl_grasp::VirtualScanner;

// Counts taken from the command line are bounded before anything is allocated from them.
constexpr std::size_t kMaxPoints = 100000000;
constexpr int kMaxViews = 100000;

struct ViewRange
{
  double elevation_min_deg = 15.0, elevation_max_deg = 60.0;
  double distance_min_m = 0.6, distance_max_m = 1.2;
};

void
validate(const ViewRange& range)
{
  auto finite = [](double v) { return std::isfinite(v); };
  if (!finite(range.elevation_min_deg) || range.elevation_min_deg < -90.0 ||
      range.elevation_min_deg > 90.0)
    throw ParameterError("--elevation-min must be in [-90, 90] degrees");
  if (!finite(range.elevation_max_deg) || range.elevation_max_deg < -90.0 ||
      range.elevation_max_deg > 90.0)
    throw ParameterError("--elevation-max must be in [-90, 90] degrees");
  if (range.elevation_min_deg > range.elevation_max_deg)
    throw ParameterError("--elevation-min must not exceed --elevation-max");
  if (!finite(range.distance_min_m) || !(range.distance_min_m > 0.0))
    throw ParameterError("--distance-min must be a positive number of metres");
  if (!finite(range.distance_max_m) || !(range.distance_max_m > 0.0))
    throw ParameterError("--distance-max must be a positive number of metres");
  if (range.distance_min_m > range.distance_max_m)
    throw ParameterError("--distance-min must not exceed --distance-max");
}

/** Bounding box centred on the Z axis with its base on z = 0: the frame every output shares. */
void
placeOnTable(pcl_grasp::TriangleMesh& mesh, float& height_m)
{
  Eigen::Vector3f lo, hi;
  mesh.getBounds(lo, hi);
  const Eigen::Vector3f shift(-0.5f * (lo.x() + hi.x()), -0.5f * (lo.y() + hi.y()), -lo.z());
  mesh.transform(Eigen::Affine3f(Eigen::Translation3f(shift)));
  height_m = hi.z() - lo.z();
}

/** Runs a stage on the mesh read from input, naming the file in the stage's input errors
 * (a degenerate mesh). */
template <typename Stage>
void
onMeshOf(const std::string& input, Stage&& stage)
{
  try {
    stage();
  }
  catch (const pcl_grasp::InputError& e) {
    throw pcl_grasp::InputError(input + ": " + e.what());
  }
}

template <typename PointT>
void
writeSample(const std::string& input, const pcl_grasp::TriangleMesh::ConstPtr& mesh,
            std::size_t points, std::uint32_t seed, const std::string& output)
{
  pcl_grasp::MeshSampler sampler;
  sampler.setInputMesh(mesh);
  sampler.setParameters({points, seed});
  pcl::PointCloud<PointT> cloud;
  onMeshOf(input, [&]() { sampler.sample(cloud); });
  pcl_grasp_apps::saveCloud(output, cloud);
  std::cout << output << ": " << cloud.size() << " points" << std::endl;
}

/** OUT.pcd -> OUT_007.pcd, next to it. */
std::string
viewPath(const std::string& output, int index)
{
  const std::filesystem::path out(output);
  char suffix[32];
  std::snprintf(suffix, sizeof(suffix), "_%03d", index);
  std::filesystem::path name = out.stem();
  name += suffix;
  name += out.has_extension() ? out.extension() : std::filesystem::path(".pcd");
  return (out.parent_path() / name).string();
}

template <typename PointT>
void
writeViews(const std::string& input, const pcl_grasp::TriangleMesh::ConstPtr& mesh,
           float height_m, int views, const ViewRange& range,
           VirtualScanner::Parameters parameters, std::uint32_t seed, const std::string& output)
{
  VirtualScanner scanner;
  scanner.setInputMesh(mesh);
  const Eigen::Vector3f target(0.f, 0.f, 0.5f * height_m);
  // Raw engine draws (not std::uniform_real_distribution, implementation-defined) keep the
  // viewpoints identical across standard libraries for a seed.
  std::mt19937 engine(seed);
  auto uniform01 = [&engine]() { return engine() * (1.0 / 4294967296.0); };
  auto lerp = [](double lo, double hi, double t) { return lo + (hi - lo) * t; };
  for (int k = 0; k < views; ++k) {
    const double azimuth_deg = 360.0 * uniform01();
    const double elevation_deg =
        lerp(range.elevation_min_deg, range.elevation_max_deg, uniform01());
    const double distance_m = lerp(range.distance_min_m, range.distance_max_m, uniform01());
    parameters.seed = engine();
    VirtualScanner::lookAtSpherical(
        parameters, target, static_cast<float>(azimuth_deg * M_PI / 180),
        static_cast<float>(elevation_deg * M_PI / 180), static_cast<float>(distance_m));
    scanner.setParameters(parameters);
    pcl::PointCloud<PointT> cloud;
    onMeshOf(input, [&]() { scanner.scan(cloud); });
    const std::string path = viewPath(output, k);
    char pose[160];
    std::snprintf(pose, sizeof(pose), "azimuth %.1f deg, elevation %.1f deg, distance %.3f m",
                  azimuth_deg, elevation_deg, distance_m);
    if (scanner.getVisiblePixelCount() == 0)
      throw pcl_grasp::InputError(path + ": view " + std::to_string(k) + " (" + pose +
                                  ") sees nothing; check --units and the distance and depth "
                                  "ranges");
    pcl_grasp_apps::saveCloud(path, cloud);
    std::cout << path << ": " << cloud.size() << " points (" << pose << ")" << std::endl;
  }
}

int
run(int argc, char** argv)
{
  std::string input, output, units = "m", up = "+Z", rotation;
  std::size_t points = 5000;
  std::uint32_t seed = 0;
  int views = 0;
  bool normals = false;
  pcl_grasp::io::ReadLimits limits;
  ViewRange range;
  VirtualScanner::Parameters camera;
  auto& in = camera.intrinsics;

  po::options_description visible(
      "Usage: pcl_grasp_scan MESH -o OUT.pcd [options]\n"
      "       pcl_grasp_scan MESH -o OUT.pcd --views N [view options]\n"
      "Loads a mesh (PLY, OBJ, STL, OFF), converts it to metres with +Z up, and places its\n"
      "bounding box centred on the Z axis with its base on z = 0. Writes either a full surface\n"
      "sample of --points points to OUT.pcd, or, with --views N, N partial views of a virtual\n"
      "depth camera (Kinect v1 model by default) to OUT_000.pcd, OUT_001.pcd, ... Each view looks\n"
      "at the centre of the box from a random azimuth in [0, 360) and a random elevation and\n"
      "distance in the given ranges, and records the camera pose as the PCD viewpoint.\n"
      "Binary PCD, world frame, metres.\n"
      "Options");
  visible.add_options()
    ("help,h", "show this help")
    ("output,o", po::value(&output), "output PCD file (views: the stem of the numbered files)")
    ("points", po::value(&points)->default_value(points), "points of the full surface sample")
    ("seed", po::value(&seed)->default_value(seed), "seed of the sample, or of views and noise")
    ("units", po::value(&units)->default_value(units), "mesh units: m, mm, cm or a factor to m")
    ("up", po::value(&up)->default_value(up), "the mesh axis that points up: +X -X +Y -Y +Z -Z")
    ("rotation", po::value(&rotation), "mesh -> +Z-up rotation r00,...,r22 (instead of --up)")
    ("normals", po::bool_switch(&normals), "write normals (views: toward the camera)")
    ("views", po::value(&views), "write N partial views instead of a full sample")
    ("elevation-min", po::value(&range.elevation_min_deg)->default_value(range.elevation_min_deg),
     "views: lowest camera elevation above the table plane through the target (degrees)")
    ("elevation-max", po::value(&range.elevation_max_deg)->default_value(range.elevation_max_deg),
     "views: highest camera elevation (degrees)")
    ("distance-min", po::value(&range.distance_min_m)->default_value(range.distance_min_m),
     "views: nearest camera distance to the target (m)")
    ("distance-max", po::value(&range.distance_max_m)->default_value(range.distance_max_m),
     "views: farthest camera distance to the target (m)")
    ("noise", po::bool_switch(&camera.add_noise), "views: Kinect axial depth noise")
    ("max-incidence", po::value(&camera.max_incidence_deg)->default_value(camera.max_incidence_deg),
     "views: no measurement where the ray meets the surface more than this many degrees from its "
     "normal (grazing dropout; 90: off)")
    ("edge-shadow", po::value(&camera.edge_shadow_px)->default_value(camera.edge_shadow_px),
     "views: no measurement within this many pixels of a surface more than --edge-jump nearer "
     "(the far side of depth edges; 0: off)")
    ("edge-jump", po::value(&camera.edge_jump_m)->default_value(camera.edge_jump_m),
     "views: depth step that makes an edge (m)")
    ("organized", po::bool_switch(&camera.organized), "views: width x height, NaN for misses")
    ("width", po::value(&in.width)->default_value(in.width), "views: image width (pixels)")
    ("height", po::value(&in.height)->default_value(in.height), "views: image height (pixels)")
    ("fx", po::value(&in.fx)->default_value(in.fx), "views: focal length x (pixels)")
    ("fy", po::value(&in.fy)->default_value(in.fy), "views: focal length y (pixels)")
    ("cx", po::value(&in.cx), "views: principal point x (pixels; default (width - 1) / 2)")
    ("cy", po::value(&in.cy), "views: principal point y (pixels; default (height - 1) / 2)")
    ("min-depth", po::value(&camera.min_depth_m)->default_value(camera.min_depth_m),
     "views: nearest measurable depth (m)")
    ("max-depth", po::value(&camera.max_depth_m)->default_value(camera.max_depth_m),
     "views: farthest measurable depth (m)");
  pcl_grasp_apps::addReadLimitOptions(visible, limits);
  po::variables_map vm;
  if (!pcl_grasp_apps::parseCommandLine(argc, argv, visible, "input", po::value(&input), 1, vm))
    return 0;

  if (input.empty())
    throw ParameterError("no input mesh given (see --help)");
  if (output.empty())
    throw ParameterError("no output file given: -o OUT.pcd (see --help)");
  const bool scan_views = vm.count("views") > 0;
  if (scan_views) {
    if (views < 1 || views > kMaxViews)
      throw ParameterError("--views must be in [1, " + std::to_string(kMaxViews) + "]");
    validate(range);
    if (!vm.count("cx"))
      in.cx = 0.5f * (in.width - 1);
    if (!vm.count("cy"))
      in.cy = 0.5f * (in.height - 1);
  }
  else if (points == 0 || points > kMaxPoints)
    throw ParameterError("--points must be in [1, " + std::to_string(kMaxPoints) + "]");

  pcl_grasp::io::LoadOptions load;
  load.limits = limits;
  load.scale_to_m = pcl_grasp::io::parseUnitScale(units);
  load.rotation = rotation.empty() ? pcl_grasp::io::upAxisRotation(up)
                                   : pcl_grasp::io::parseRotation(rotation);
  auto mesh = std::make_shared<pcl_grasp::TriangleMesh>(pcl_grasp::io::loadMesh(input, load));
  float height_m = 0.f;
  placeOnTable(*mesh, height_m);

  if (!scan_views) {
    if (normals)
      writeSample<pcl::PointNormal>(input, mesh, points, seed, output);
    else
      writeSample<pcl::PointXYZ>(input, mesh, points, seed, output);
  }
  else if (normals)
    writeViews<pcl::PointNormal>(input, mesh, height_m, views, range, camera, seed, output);
  else
    writeViews<pcl::PointXYZ>(input, mesh, height_m, views, range, camera, seed, output);
  return 0;
}
}  // namespace

int
main(int argc, char** argv)
{
  return pcl_grasp_apps::runApp("pcl_grasp_scan", [&]() { return run(argc, argv); });
}
