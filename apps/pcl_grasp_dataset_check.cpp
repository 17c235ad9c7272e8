// Loads every object of a dataset manifest with the row's rotation and scale, and reports how many
// load, how long it took, which fail and why, and whether the loaded size matches the manifest.
#include "app_main.h"
#include "read_limits_options.h"

#include <pcl_grasp/core/errors.h>
#include <pcl_grasp/io/dataset_manifest.h>
#include <pcl_grasp/io/geometry_reader.h>
#include <pcl_grasp/io/object_loader.h>

#include <pcl/point_types.h>

#include <boost/program_options.hpp>

#include <chrono>
#include <cmath>
#include <limits>
#include <iomanip>
#include <iostream>

namespace po = boost::program_options;

namespace
{
struct Extents
{
  double height_m;
  double width_m;
};

/** Height along Z and largest horizontal extent (the larger side of the axis-aligned box in X
 * and Y), as the manifest's columns are defined, from the vertices the faces use (a point file:
 * all of them) after rotation and scale. */
Extents
measure(const pcl_grasp::io::Geometry& geometry)
{
  std::vector<bool> used(geometry.points.size(), geometry.triangles.empty());
  for (const auto& t : geometry.triangles)
    for (int k = 0; k < 3; ++k)
      used[t[k]] = true;
  Eigen::Vector3f lo = Eigen::Vector3f::Constant(std::numeric_limits<float>::max());
  Eigen::Vector3f hi = Eigen::Vector3f::Constant(std::numeric_limits<float>::lowest());
  for (std::size_t i = 0; i < geometry.points.size(); ++i)
    if (used[i]) {
      lo = lo.cwiseMin(geometry.points[i]);
      hi = hi.cwiseMax(geometry.points[i]);
    }
  const Eigen::Vector3f size = hi - lo;
  return {size.z(), std::max(size.x(), size.y())};
}
}  // namespace

int
main(int argc, char** argv)
{
  return pcl_grasp_apps::runApp("pcl_grasp_dataset_check", [&]() {
    std::string manifest_path;
    std::size_t points = 5000;
    double tolerance = 0.05;
    bool verbose = false;
    pcl_grasp::io::ReadLimits limits;
    po::options_description options(
        "Usage: pcl_grasp_dataset_check [--manifest PATH] [options]\n"
        "Loads every row of a dataset manifest and reports load time, failures and size checks");
    options.add_options()("help,h", "show this help")(
        "manifest", po::value(&manifest_path)->default_value("../shared/datasets/manifest.tsv"),
        "manifest.tsv; paths in it are relative to its folder")(
        "points", po::value(&points)->default_value(points), "surface points sampled per mesh")(
        "tolerance", po::value(&tolerance)->default_value(tolerance),
        "relative tolerance of the size check against the manifest's height_m and width_m")(
        "verbose,v", po::bool_switch(&verbose), "one line per object");
    pcl_grasp_apps::addReadLimitOptions(options, limits);
    po::variables_map vm;
    po::store(po::parse_command_line(argc, argv, options), vm);
    if (vm.count("help")) {
      std::cout << options << std::endl;
      return 0;
    }
    po::notify(vm);

    const auto entries = pcl_grasp::readManifest(manifest_path);
    std::size_t loaded = 0, failed = 0, size_mismatch = 0;
    double total_ms = 0.0, slowest_ms = 0.0;
    std::string slowest;
    for (const auto& entry : entries) {
      pcl_grasp::io::LoadOptions load;
      load.mesh_points = points;
      load.limits = limits;
      load.rotation = entry.rotation;
      load.scale_to_m = entry.scale_to_m;
      const auto start = std::chrono::steady_clock::now();
      try {
        pcl_grasp::io::LoadReport report;
        const auto cloud = pcl_grasp::io::loadObject<pcl::PointXYZ>(entry.path, load, &report);
        const double ms =
            std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start)
                .count();
        total_ms += ms;
        if (ms > slowest_ms) {
          slowest_ms = ms;
          slowest = entry.relative_path;
        }
        ++loaded;
        pcl_grasp::io::Geometry geometry = pcl_grasp::io::readGeometry(entry.path, load.limits);
        pcl_grasp::io::transformGeometry(geometry, load);
        const Extents e = measure(geometry);
        auto differs = [tolerance](double measured, double expected) {
          return expected > 0.0 && std::abs(measured - expected) > tolerance * expected;
        };
        if (differs(e.height_m, entry.height_m) || differs(e.width_m, entry.width_m)) {
          ++size_mismatch;
          std::cout << "size mismatch: " << entry.relative_path << ": height " << e.height_m
                    << " m (manifest " << entry.height_m << "), width " << e.width_m
                    << " m (manifest " << entry.width_m << ")" << std::endl;
        }
        if (verbose)
          std::cout << std::fixed << std::setprecision(1) << std::setw(8) << ms << " ms  "
                    << std::setprecision(4) << "h " << e.height_m << " w " << e.width_m << "  "
                    << report.vertices << " v " << report.faces << " f  "
                    << entry.relative_path << std::endl;
      }
      catch (const pcl_grasp::Error& e) {
        ++failed;
        std::cout << "failed: " << e.what() << std::endl;
      }
    }
    std::cout << std::fixed << std::setprecision(1) << "loaded " << loaded << " of "
              << entries.size() << " objects in " << total_ms / 1000.0 << " s (mean "
              << (loaded ? total_ms / loaded : 0.0) << " ms, slowest " << slowest_ms << " ms: "
              << slowest << "); " << failed << " failed; " << size_mismatch
              << " differ from the manifest size by more than " << tolerance * 100.0 << "%"
              << std::endl;
    return failed == 0 ? 0 : 1;
  });
}
