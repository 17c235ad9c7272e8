// Measures the grasps: runs the pipeline on full and partial views of every metric object of a
// dataset manifest and checks each grasp against the object's true mesh (GraspQuality), beside
// the true-class grasps and a naive centroid baseline.
#include "app_main.h"
#include "progress_bar.h"
#include "temporary_folder.h"

#include <pcl_grasp/core/errors.h>
#include <pcl_grasp/evaluation/grasp_evaluation.h>
#include <pcl_grasp/pipeline/pipeline_config.h>

#include <boost/program_options.hpp>

#include <filesystem>
#include <fstream>
#include <iostream>
#include <optional>

namespace fs = std::filesystem;
namespace po = boost::program_options;
using namespace pcl_grasp;

namespace
{
void
writeText(const std::string& path, const std::string& text)
{
  std::ofstream out(path);
  out << text;
  if (!out)
    throw InputError(path + ": cannot write");
}
}  // namespace

int
main(int argc, char** argv)
{
  return pcl_grasp_apps::runApp("pcl_grasp_eval_grasps", [&]() {
    std::string manifest_path, config_path, classes_text, json_path, markdown_path, views_folder;
    GraspEvaluationParameters parameters;
    bool quiet = false, no_records = false;
    po::options_description options(
        "Usage: pcl_grasp_eval_grasps [--manifest PATH] [options]\n"
        "Runs the pipeline on one full and several partial views of every metric object of a "
        "dataset manifest and checks each grasp against the true mesh; prints the success tables "
        "as Markdown (and JSON with --json)");
    options.add_options()("help,h", "show this help")(
        "manifest", po::value(&manifest_path)->default_value("../shared/datasets/manifest.tsv"),
        "dataset manifest.tsv (paths relative to its folder)")(
        "config", po::value(&config_path)->default_value(defaultConfigPath()),
        "pipeline configuration (filters, signature, model, grasp strategies, gripper)")(
        "classes", po::value(&classes_text)->default_value("cv"),
        "class each grasp is planned for: cv (4-fold cross-validation over dup groups, trained "
        "like the bundle), model (the configuration's bundle) or truth (the manifest's label)")(
        "partial-views",
        po::value(&parameters.views.partial_views)->default_value(parameters.views.partial_views),
        "partial views per object")(
        "points",
        po::value(&parameters.views.full_points)->default_value(parameters.views.full_points),
        "points of a full view")(
        "view-seed", po::value(&parameters.views.seed)->default_value(parameters.views.seed),
        "seed of the views")(
        "folds", po::value(&parameters.folds)->default_value(parameters.folds),
        "k of --classes cv")(
        "limit", po::value(&parameters.limit_per_label)->default_value(0),
        "at most this many objects per label (0: all), for quick runs")(
        "through-files", po::value(&views_folder)->implicit_value(""),
        "write every view as a PCD file (its camera pose in VIEWPOINT) and read it back through "
        "the loader and the code of pcl_grasp_classify, as a user's file goes; into DIR if given "
        "(kept), else a temporary folder (removed)")(
        "classified-results", po::value(&parameters.classified_results),
        "with --through-files DIR and --classes model: check, as the classified grasps, the "
        "grasps that pcl_grasp_classify printed for the files of DIR (its JSON lines in this "
        "file) instead of the in-process run's")(
        "no-sensor-origin", po::bool_switch(&parameters.ignore_sensor_origin),
        "plan as if the camera position of the views were unknown")(
        "json", po::value(&json_path), "write the results as JSON to this file")(
        "no-records", po::bool_switch(&no_records), "leave the per-grasp records out of the JSON")(
        "markdown,o", po::value(&markdown_path), "write the Markdown report here, not to stdout")(
        "quiet,q", po::bool_switch(&quiet), "no progress bar");
    po::variables_map vm;
    po::store(po::parse_command_line(argc, argv, options), vm);
    if (vm.count("help")) {
      std::cout << options << std::endl;
      return 0;
    }
    po::notify(vm);
    parameters.classes = parseGraspClassSource(classes_text);
    if (!std::ifstream(manifest_path))
      throw InputError(manifest_path + ": cannot open the manifest");
    const PipelineConfig config = loadPipelineConfig(config_path);
    std::optional<pcl_grasp_apps::TemporaryFolder> temporary;
    if (vm.count("through-files")) {
      if (views_folder.empty()) {
        temporary.emplace("pcl_grasp_eval_grasps");
        views_folder = temporary->path();
      }
      else if (!fs::is_directory(views_folder))
        throw InputError(views_folder + ": --through-files: not a folder");
      parameters.through_files_folder = views_folder;
    }
    parameters.validate();

    pcl_grasp_apps::ProgressBar bar(!quiet);
    const GraspEvaluation evaluation = evaluateGrasps(
        manifest_path, config, parameters,
        [&](const std::string& stage, std::size_t done, std::size_t total) {
          bar.update(stage, done, total);
        });
    for (const auto& failure : evaluation.failures)
      std::cerr << "pcl_grasp_eval_grasps: warning: " << failure << '\n';

    const std::string markdown = graspEvaluationMarkdown(evaluation);
    if (markdown_path.empty())
      std::cout << markdown;
    else
      writeText(markdown_path, markdown);
    if (!json_path.empty())
      writeText(json_path, graspEvaluationJson(evaluation, !no_records));
    return 0;
  });
}
