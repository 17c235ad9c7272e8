// pcl_grasp_classify: object files in, one JSON line (or a table row) per file out: the class,
// the margins, the grasp in the file's frame, and the time of each pipeline stage.
#include "app_main.h"
#include "command_line.h"
#include "input_files.h"
#include "json.h"
#include "progress_bar.h"
#include "read_limits_options.h"
#include "scene_classify.h"
#include "sensor_origin_options.h"

#include <pcl_grasp/core/errors.h>
#include <pcl_grasp/io/dataset_manifest.h>
#include <pcl_grasp/io/load_options.h>
#include <pcl_grasp/pipeline/file_classification.h>
#include <pcl_grasp/pipeline/pipeline.h>
#include <pcl_grasp/pipeline/pipeline_config.h>
#include <pcl_grasp/pipeline/result_json.h>

#include <pcl/point_types.h>

#include <boost/program_options.hpp>

#include <unistd.h>

#include <algorithm>
#include <cctype>
#include <cstdio>
#include <iostream>
#include <map>
#include <string>
#include <vector>

namespace
{
namespace po = boost::program_options;
using pcl_grasp::ParameterError;
using pcl_grasp_apps::expandInputs;
using pcl_grasp_apps::jsonString;

constexpr const char* kApp = "pcl_grasp_classify";
constexpr std::size_t kMaxPoints = 10000000;  // the pipeline's default max_input_points
constexpr std::size_t kProgressMinFiles = 10;

struct Job
{
  std::string name;  ///< as given (or the manifest's relative path)
  std::string path;
  double scale_to_m = 1.0;
  Eigen::Vector3f up = Eigen::Vector3f::UnitZ();  ///< in file coordinates
  std::string expected;                           ///< the manifest's label, if any
};


void
printTableHeader(std::ostream& out)
{
  char line[256];
  std::snprintf(line, sizeof(line), "%-32s %-8s %8s  %-14s %8s  %-26s %9s", "file", "class",
                "margin", "strategy", "width_mm", "position_m", "total_ms");
  out << line << '\n';
}

std::string
tableRow(const std::string& file, const pcl_grasp::PipelineResult& result)
{
  double best = result.margins.empty() ? 0.0 : result.margins[0];
  for (const double m : result.margins)
    best = std::max(best, m);
  char position[64] = "-";
  std::string strategy = "-";
  char width[32] = "-";
  if (result.has_grasp) {
    const auto& p = result.grasp.position;
    std::snprintf(position, sizeof(position), "(%.3f, %.3f, %.3f)", p.x(), p.y(), p.z());
    std::snprintf(width, sizeof(width), "%.1f", 1000.0 * result.grasp.width);
    strategy = result.grasp.strategy + (result.grasp.feasible ? "" : "!");
  }
  const double total = result.timing("total");
  std::string shown = file.size() > 32 ? "..." + file.substr(file.size() - 29) : file;
  char line[512];
  std::snprintf(line, sizeof(line), "%-32s %-8s %8.3f  %-14s %8s  %-26s %9.1f", shown.c_str(),
                result.label.c_str(), best, strategy.c_str(), width, position, total);
  std::string row = line;
  for (const auto& warning : result.warnings)
    row += "\n    warning: " + warning;
  return row;
}

/** The library's messages about a file usually start with its path already. */
std::string
withoutPrefix(const std::string& message, const std::string& path)
{
  const std::string prefix = path + ": ";
  return message.rfind(prefix, 0) == 0 ? message.substr(prefix.size()) : message;
}

/** --scene: the options that apply to frames, checked, then the scene path. */
int
classifyScenes(const std::vector<std::string>& inputs, const std::string& manifest,
               const std::string& config_path, const std::string& model, const std::string& up,
               const std::string& format, bool indices, bool quiet,
               pcl_grasp_apps::SensorOriginOptions& sensor_origin_options,
               const pcl_grasp::io::ReadLimits& limits, const po::variables_map& vm)
{
  if (!manifest.empty() || !vm["units"].defaulted() || !vm["points"].defaulted())
    throw ParameterError("--manifest, --units and --points do not apply to --scene (frames are "
                         "point clouds in metres)");
  if (vm["no-sensor-origin"].as<bool>())
    throw ParameterError("--no-sensor-origin does not apply to --scene (a frame's camera is at its "
                         "origin unless --sensor-origin or its VIEWPOINT says otherwise)");
  const pcl_grasp::SensorOriginPolicy policy = sensor_origin_options.policy();
  pcl_grasp_apps::SceneClassifyOptions options;
  options.inputs = inputs;
  options.config_path = config_path;
  options.model = model;
  options.format = format;
  options.indices = indices;
  options.quiet = quiet;
  options.limits = limits;
  if (!vm["up"].defaulted())
    options.up = pcl_grasp::io::parseUpDirection(up);
  options.sensor_origin = policy.given;
  return pcl_grasp_apps::classifyScenes(options, kApp);
}

int
run(int argc, char** argv)
{
  std::vector<std::string> inputs;
  std::string config_path, model, up = "+Z", units = "m", format = "json", manifest;
  pcl_grasp_apps::SensorOriginOptions sensor_origin_options;
  std::size_t points = 5000;
  bool quiet = false, scene = false, indices = false;
  pcl_grasp::io::ReadLimits limits;

  po::options_description visible(
      "Usage: pcl_grasp_classify [options] FILE|FOLDER|GLOB...\n"
      "Classifies each object file (PCD, PLY, OBJ, STL, OFF; meshes are sampled; folders are\n"
      "searched recursively) with the pipeline of --config and plans its grasp. Prints one JSON\n"
      "object per line:\n"
      "  {\"file\":..,\"class\":\"bottle|plate|mug|unknown\",\"rejected\":..,\"margins\":{..},\n"
      "   \"grasp\":{\"position\":[x,y,z],\"approach\":[..],\"closing\":[..],\"width\":w,\n"
      "   \"score\":s,\"strategy\":..,\"feasible\":..},\"sensor_origin\":[x,y,z],\n"
      "   \"sensor_origin_source\":\"file|option|none\",\"up\":[x,y,z],\"timings_ms\":{stage:t,..},\n"
      "   \"warnings\":[..],\"points\":{\"input\":n,\"filtered\":m}}\n"
      "(grasp is null when no strategy could plan one; sensor_origin is the camera position the\n"
      "grasp was planned with, null when unknown) or {\"file\":..,\"error\":..} for a file that\n"
      "failed; the others are still processed and the exit status is then 1. Positions are in\n"
      "the file's frame, in metres. The camera position comes from a PCD's VIEWPOINT unless\n"
      "--sensor-origin or --no-sensor-origin says otherwise. Totals go to stderr, and a progress\n"
      "bar when there are 10 files or more, stderr is a terminal and stdout is not.\n"
      "Options");
  // clang-format off
  visible.add_options()
    ("help,h", "show this help")
    ("config", po::value(&config_path),
     "pipeline configuration (default: the shipped models/default/pipeline.yaml)")
    ("model", po::value(&model), "model bundle folder (overrides the configuration's model:)")
    ("up", po::value(&up)->default_value(up),
     "the file's up direction: an axis (+X -X +Y -Y +Z -Z) or a vector x,y,z (normalised), e.g. "
     "the table normal in a camera's frame")

    ("units", po::value(&units)->default_value(units), "file units: m, mm, cm or a factor to m")
    ("points", po::value(&points)->default_value(points), "points sampled from a mesh file")
    ("manifest", po::value(&manifest),
     "take the files, up axes and units from a dataset manifest (TSV); adds \"expected\"")
    ("format", po::value(&format)->default_value(format), "json (one object per line) or table")
    ("quiet,q", po::bool_switch(&quiet), "no progress bar")
    ("scene", po::bool_switch(&scene),
     "the FILEs are whole depth-camera frames (an organized PCD in the camera's frame, or any "
     "point cloud with its VIEWPOINT the camera): find the table and every object on it; one "
     "JSON line per frame (see docs/scenes.md), --up is the table's expected up in the frame")
    ("indices", po::bool_switch(&indices),
     "with --scene: each object's point indices (row-major into the frame) in the JSON");
  // clang-format on
  sensor_origin_options.add(visible);
  pcl_grasp_apps::addReadLimitOptions(visible, limits);
  po::variables_map vm;
  if (!pcl_grasp_apps::parseCommandLine(argc, argv, visible, "input", po::value(&inputs), -1, vm))
    return 0;
  if (indices && !scene)
    throw ParameterError("--indices needs --scene");
  if (scene)
    return classifyScenes(inputs, manifest, config_path, model, up, format, indices, quiet,
                          sensor_origin_options, limits, vm);
  if (format != "json" && format != "table")
    throw ParameterError("--format must be json or table, got '" + format + "'");
  if (points == 0 || points > kMaxPoints)
    throw ParameterError("--points must be in [1, " + std::to_string(kMaxPoints) + "]");
  if (inputs.empty() && manifest.empty())
    throw ParameterError("no input files given (see --help)");
  if (!inputs.empty() && !manifest.empty())
    throw ParameterError("--manifest takes no FILE arguments");
  const pcl_grasp::SensorOriginPolicy sensor_policy = sensor_origin_options.policy();

  pcl_grasp::io::LoadOptions load;
  load.mesh_points = points;
  load.scale_to_m = pcl_grasp::io::parseUnitScale(units);
  load.limits = limits;
  pcl_grasp::io::validateLoadOptions(load);
  // The up axis goes to the alignment rather than the loader, so that the grasp comes out in the
  // file's own frame.
  const Eigen::Vector3f up_axis = pcl_grasp::io::parseUpDirection(up);

  pcl_grasp::PipelineConfig config =
      pcl_grasp::loadPipelineConfig(config_path.empty() ? pcl_grasp::defaultConfigPath()
                                                        : config_path);
  if (!model.empty())
    pcl_grasp::setModelFolder(config, model);
  if (!vm["up"].defaulted())
    config.alignment.up = up_axis;
  pcl_grasp::Pipeline<pcl::PointXYZ> pipeline(config);

  std::vector<Job> jobs;
  if (!manifest.empty()) {
    if (!vm["units"].defaulted() || !vm["up"].defaulted())
      throw ParameterError("--units and --up come from the manifest with --manifest");
    for (const auto& entry : pcl_grasp::readManifest(manifest))
      jobs.push_back({entry.relative_path, entry.path, entry.scale_to_m,
                      entry.rotation.row(2).transpose(), entry.label});
  }
  else
    for (const auto& file : expandInputs(inputs))
      jobs.push_back({file, file, load.scale_to_m, config.alignment.up, ""});
  if (jobs.empty())
    throw pcl_grasp_apps::noObjectFilesError(manifest, inputs);
  // The bar only when it cannot interleave with the results on the same terminal.
  pcl_grasp_apps::ProgressBar progress(!quiet && jobs.size() >= kProgressMinFiles &&
                                       isatty(STDERR_FILENO) && !isatty(STDOUT_FILENO));
  if (format == "table")
    printTableHeader(std::cout);

  std::size_t ok = 0, failed = 0;
  std::map<std::string, std::size_t> per_class;
  for (std::size_t i = 0; i < jobs.size(); ++i) {
    const Job& job = jobs[i];
    const std::string& file = job.name;
    try {
      load.scale_to_m = job.scale_to_m;
      pcl_grasp::UprightAlignmentParameters alignment = config.alignment;
      alignment.up = job.up;
      pipeline.setAlignment(alignment);
      const pcl_grasp::FileClassification classified =
          pcl_grasp::classifyFile(pipeline, job.path, load, sensor_policy);
      const pcl_grasp::PipelineResult& result = classified.result;
      const pcl_grasp::ResultJsonContext context{job.name, job.expected,
                                                 classified.sensor_origin_source};
      std::cout << (format == "json" ? pcl_grasp::resultJson(result, context)
                                     : tableRow(file, result))
                << '\n';
      ++ok;
      ++per_class[result.label];
    }
    catch (const std::exception& e) {
      const std::string message = withoutPrefix(e.what(), job.path);
      if (format == "json")
        std::cout << "{\"file\":" << jsonString(file) << ",\"error\":" << jsonString(message)
                  << "}\n";
      else
        std::cout << file << ": error: " << message << '\n';
      std::cout.flush();
      std::cerr << kApp << ": error: " << file << ": " << message << std::endl;
      ++failed;
    }
    std::cout.flush();
    progress.update("classify", i + 1, jobs.size());
  }

  std::cerr << kApp << ": " << jobs.size() << " files, " << ok << " ok, " << failed << " failed";
  std::string classes;
  for (const auto& entry : per_class)
    classes += (classes.empty() ? "; " : ", ") + entry.first + " " + std::to_string(entry.second);
  std::cerr << classes << std::endl;
  if (!std::cout)
    throw pcl_grasp::InputError("stdout: write failed");
  return failed > 0 ? 1 : 0;
}
}  // namespace

int
main(int argc, char** argv)
{
  return pcl_grasp_apps::runApp(kApp, [&]() { return run(argc, argv); });
}
