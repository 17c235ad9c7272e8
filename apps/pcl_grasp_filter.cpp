// Loads an object file, runs the filter stages and prints what each one left.
#include "app_main.h"
#include "command_line.h"
#include "read_limits_options.h"
#include "save_cloud.h"

#include <pcl_grasp/core/errors.h>
#include <pcl_grasp/filters/filter_stages.h>
#include <pcl_grasp/io/object_loader.h>

#include <pcl/common/common.h>
#include <pcl/point_types.h>

#include <boost/program_options.hpp>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <iostream>
#include <sstream>
#include <vector>

namespace po = boost::program_options;
using PointT = pcl::PointXYZ;
using Cloud = pcl::PointCloud<PointT>;

namespace
{
std::vector<float>
parseNumbers(const std::string& text, std::size_t expected, const std::string& option)
{
  std::vector<float> values;
  std::stringstream ss(text);
  std::string item;
  while (std::getline(ss, item, ',')) {
    try {
      std::size_t used = 0;
      values.push_back(std::stof(item, &used));
      if (used != item.size())
        throw std::invalid_argument(item);
    }
    catch (const std::exception&) {
      throw pcl_grasp::ParameterError("--" + option + ": '" + item + "' is not a number");
    }
  }
  if (values.size() != expected)
    throw pcl_grasp::ParameterError("--" + option + ": expected " + std::to_string(expected) +
                                    " comma-separated numbers, got " +
                                    std::to_string(values.size()));
  return values;
}

double
elapsedMs(std::chrono::steady_clock::time_point since)
{
  return std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - since).count();
}

void
printRow(const std::string& stage, std::size_t points, double ms)
{
  std::printf("  %-18s %9zu points %9.2f ms\n", stage.c_str(), points, ms);
}
}  // namespace

int
main(int argc, char** argv)
{
  return pcl_grasp_apps::runApp("pcl_grasp_filter", [&]() {
    std::string input, output, units = "m", up = "+Z", rotation, crop, neighbour_outliers;
    std::size_t points = 5000;
    std::uint32_t seed = 0;
    float voxel = 0.f;
    bool remove_outliers = false, align = false, principal_axes = false;
    int mean_k = 20;
    double stddev = 2.0;
    pcl_grasp::io::ReadLimits limits;

    po::options_description options(
        "Usage: pcl_grasp_filter FILE [options]\n"
        "Loads a PCD, PLY, OBJ, STL or OFF file (meshes are sampled by area), runs the filter\n"
        "stages in the order crop, voxel grid, outlier removals, alignment, and prints what each\n"
        "stage left");
    options.add_options()("help,h", "show this help")(
        "output,o", po::value(&output), "write the filtered cloud to this PCD (binary)")(
        "units", po::value(&units)->default_value(units), "file units: m, mm, cm or a factor to m")(
        "up", po::value(&up)->default_value(up), "the file axis that points up: +X -X +Y -Y +Z -Z")(
        "rotation", po::value(&rotation), "file -> +Z-up rotation r00,...,r22 (instead of --up)")(
        "points", po::value(&points)->default_value(points), "points sampled from a mesh")(
        "seed", po::value(&seed)->default_value(seed), "seed of the mesh sampler")(
        "crop", po::value(&crop), "keep points in the box xmin,ymin,zmin,xmax,ymax,zmax (m)")(
        "voxel", po::value(&voxel), "voxel grid leaf size (m)")(
        "remove-outliers", po::bool_switch(&remove_outliers), "statistical outlier removal")(
        "mean-k", po::value(&mean_k)->default_value(mean_k), "outlier removal: neighbours")(
        "stddev", po::value(&stddev)->default_value(stddev), "outlier removal: stddev multiplier")(
        "neighbour-outliers", po::value(&neighbour_outliers)->value_name("CELL,MIN"),
        "voxel-neighbour outlier removal: keep a point when the 3x3x3 cells (CELL m) around "
        "its own hold at least MIN points")(
        "align", po::bool_switch(&align),
        "upright alignment: base on z = 0, centre on the Z axis, principal horizontal axis to X")(
        "principal-axes", po::bool_switch(&principal_axes),
        "PCA alignment (major axis to X, minor to Z) for clouds whose up is unknown");
    pcl_grasp_apps::addReadLimitOptions(options, limits);
    po::variables_map vm;
    if (!pcl_grasp_apps::parseCommandLine(argc, argv, options, "input", po::value(&input), 1, vm))
      return 0;
    if (input.empty())
      throw pcl_grasp::ParameterError("no input file given (see --help)");

    pcl_grasp::io::LoadOptions load;
    load.mesh_points = points;
    load.seed = seed;
    load.limits = limits;
    load.scale_to_m = pcl_grasp::io::parseUnitScale(units);
    load.rotation = rotation.empty() ? pcl_grasp::io::upAxisRotation(up)
                                     : pcl_grasp::io::parseRotation(rotation);

    std::vector<pcl_grasp::FilterStage<PointT>::Ptr> stages;
    if (!crop.empty()) {
      const auto b = parseNumbers(crop, 6, "crop");
      pcl_grasp::CropBoxParameters p;
      p.min_m = Eigen::Vector3f(b[0], b[1], b[2]);
      p.max_m = Eigen::Vector3f(b[3], b[4], b[5]);
      stages.push_back(pcl_grasp::makeCropBoxStage<PointT>(p));
    }
    if (vm.count("voxel"))
      stages.push_back(pcl_grasp::makeVoxelGridStage<PointT>({voxel, 1}));
    if (remove_outliers)
      stages.push_back(pcl_grasp::makeOutlierRemovalStage<PointT>({mean_k, stddev}));
    if (!neighbour_outliers.empty()) {
      const auto v = parseNumbers(neighbour_outliers, 2, "neighbour-outliers");
      if (!(v[1] >= 1.f) || v[1] != std::floor(v[1]))
        throw pcl_grasp::ParameterError("--neighbour-outliers: MIN must be a whole number >= 1");
      stages.push_back(pcl_grasp::makeVoxelNeighbourOutlierRemovalStage<PointT>(
          {v[0], static_cast<unsigned int>(v[1])}));
    }
    if (align) {
      pcl_grasp::UprightAlignmentParameters p;
      p.normalize_yaw = true;
      stages.push_back(pcl_grasp::makeUprightAlignmentStage<PointT>(p));
    }
    if (principal_axes)
      stages.push_back(pcl_grasp::makePrincipalAxesAlignmentStage<PointT>());

    auto start = std::chrono::steady_clock::now();
    pcl_grasp::io::LoadReport report;
    Cloud::Ptr cloud = pcl_grasp::io::loadObject<PointT>(input, load, &report);
    std::cout << input << ": " << report.vertices << " vertices, " << report.faces << " triangles"
              << (report.dropped_non_finite
                      ? ", " + std::to_string(report.dropped_non_finite) + " non-finite dropped"
                      : std::string())
              << "\n";
    printRow(report.was_mesh ? "load + sample" : "load", cloud->size(), elapsedMs(start));

    for (const auto& stage : stages) {
      start = std::chrono::steady_clock::now();
      auto next = std::make_shared<Cloud>();
      stage->apply(cloud, *next);
      printRow(stage->name(), next->size(), elapsedMs(start));
      cloud = next;
    }
    if (cloud->empty())
      throw pcl_grasp::InputError(input + ": no points left after filtering");

    PointT lo, hi;
    pcl::getMinMax3D(*cloud, lo, hi);
    std::printf("  extent (m): x %.4f .. %.4f, y %.4f .. %.4f, z %.4f .. %.4f\n", lo.x, hi.x, lo.y,
                hi.y, lo.z, hi.z);
    std::printf("  size (m):   %.4f x %.4f x %.4f\n", hi.x - lo.x, hi.y - lo.y, hi.z - lo.z);
    if (!output.empty()) {
      pcl_grasp_apps::saveCloud(output, *cloud);
      std::cout << "  wrote " << output << std::endl;
    }
    return 0;
  });
}
