// pcl_grasp_viewer: headless PNG figures (OpenCV only, no display): one object with its roles and
// grasp in four views, a sheet of many objects, or a confusion matrix of pcl_grasp_eval's output.
#include "app_main.h"
#include "command_line.h"
#include "input_files.h"
#include "read_limits_options.h"
#include "scene_view.h"
#include "sensor_origin_options.h"

#include <pcl_grasp/core/errors.h>
#include <pcl_grasp/grasping/grasp_quality.h>
#include <pcl_grasp/io/dataset_manifest.h>
#include <pcl_grasp/io/load_options.h>
#include <pcl_grasp/io/mesh_loader.h>
#include <pcl_grasp/pipeline/file_classification.h>
#include <pcl_grasp/pipeline/pipeline.h>
#include <pcl_grasp/pipeline/pipeline_config.h>
#include <pcl_grasp/pipeline/classify_record.h>
#include <pcl_grasp/render/confusion_matrix_figure.h>
#include <pcl_grasp/render/evaluation_record.h>
#include <pcl_grasp/render/grasp_verdict_annotations.h>
#include <pcl_grasp/render/object_figure.h>
#include <pcl_grasp/render/object_sheet.h>

#include <pcl/point_types.h>

#include <boost/program_options.hpp>

#include <algorithm>
#include <cctype>
#include <filesystem>
#include <iostream>
#include <optional>
#include <string>
#include <vector>

namespace
{
namespace fs = std::filesystem;
namespace po = boost::program_options;
using pcl_grasp::InputError;
using pcl_grasp::ParameterError;
using pcl_grasp_apps::expandInputs;

constexpr const char* kApp = "pcl_grasp_viewer";
constexpr std::size_t kMaxPoints = 10000000;  // the pipeline's default max_input_points

/** One object to load: where, in which units and with which up axis, and its true label. */
struct Job
{
  std::string name;
  std::string path;
  double scale_to_m = 1.0;
  Eigen::Vector3f up = Eigen::Vector3f::UnitZ();
  std::string truth;
};

/** What every object mode shares: the loader's options and the pipeline. */
struct Runner
{
  pcl_grasp::io::LoadOptions load;
  pcl_grasp::PipelineConfig config;
  std::optional<pcl_grasp::Pipeline<pcl::PointXYZ>> pipeline;
  pcl_grasp::SensorOriginPolicy sensor_origin;

  pcl_grasp::PipelineResult
  run(const Job& job)
  {
    pcl_grasp::io::LoadOptions options = load;
    options.scale_to_m = job.scale_to_m;
    pcl_grasp::UprightAlignmentParameters alignment = config.alignment;
    alignment.up = job.up;
    pipeline->setAlignment(alignment);
    return pcl_grasp::classifyFile(*pipeline, job.path, options, sensor_origin).result;
  }
};


/** Fails before the long work if the output's folder does not exist. */
void
checkOutput(const std::string& output)
{
  if (output.empty())
    throw ParameterError("no output image given (-o OUT.png)");
  const fs::path parent = fs::path(output).parent_path();
  std::error_code error;
  if (!parent.empty() && !fs::is_directory(parent, error))
    throw InputError(output + ": cannot write: the folder " + parent.string() + " does not exist");
  if (fs::is_directory(output, error))
    throw InputError(output + ": cannot write: it is a folder");
}

/** The manifest row of a file given on the command line: same absolute path, or the row's
 * relative path equal to (or a suffix of) the argument. */
const pcl_grasp::ManifestEntry*
findManifestEntry(const std::vector<pcl_grasp::ManifestEntry>& entries, const std::string& file)
{
  std::error_code error;
  const fs::path canonical = fs::weakly_canonical(fs::absolute(file), error);
  for (const auto& entry : entries) {
    std::error_code entry_error;
    if (!error && fs::weakly_canonical(entry.path, entry_error) == canonical && !entry_error)
      return &entry;
  }
  for (const auto& entry : entries) {
    const std::string& relative = entry.relative_path;
    if (file == relative || (file.size() > relative.size() &&
                             file.compare(file.size() - relative.size(), relative.size(),
                                          relative) == 0 &&
                             file[file.size() - relative.size() - 1] == '/'))
      return &entry;
  }
  return nullptr;
}

/** The record of --result: a JSON line given directly, or a file of pcl_grasp_classify's
 * output. */
pcl_grasp::ClassifyRecord
readResult(const std::string& argument, const std::string& file)
{
  const auto start = argument.find_first_not_of(" \t");
  if (start != std::string::npos && argument[start] == '{')
    return pcl_grasp::ClassifyRecord::parse(argument, "--result");
  return pcl_grasp::findClassifyRecord(argument, file);
}

/** The grasp (in the input frame) checked against the true mesh, as figure annotations. */
pcl_grasp::FigureAnnotations
checkGrasp(const Runner& runner, const pcl_grasp::PipelineResult& result,
           const std::string& mesh_path)
{
  pcl_grasp::io::LoadOptions options;
  options.scale_to_m = runner.load.scale_to_m;
  options.limits = runner.load.limits;
  const pcl_grasp::TriangleMesh mesh = pcl_grasp::io::loadMesh(mesh_path, options);
  if (!result.has_grasp) {
    pcl_grasp::FigureAnnotations annotations;
    annotations.caption_lines.push_back({"check: no grasp to check", pcl_grasp::palette::kFailure});
    return annotations;
  }
  pcl_grasp::GraspQuality quality;
  quality.setGripper(runner.config.grasp_plan.gripper);
  quality.setMesh(mesh);
  const pcl_grasp::GraspVerdict verdict = quality.evaluate(result.grasp);
  std::string failed;
  for (const auto& name : verdict.failedChecks())
    failed += (failed.empty() ? "" : ", ") + name;
  std::cerr << kApp << ": check against " << mesh_path << ": "
            << (verdict.success ? "success" : "failed: " + failed) << std::endl;
  return pcl_grasp::makeGraspVerdictAnnotations(verdict, result.input_to_aligned);
}

int
drawObject(Runner& runner, const std::string& file, const std::string& result_argument,
           const std::optional<std::string>& check_mesh, const std::string& output,
           const std::optional<int>& width, const std::optional<int>& height, bool show_timings)
{
  pcl_grasp::ObjectFigure::Parameters parameters;
  parameters.width = width.value_or(parameters.width);
  parameters.height = height.value_or(parameters.height);
  parameters.show_timings = show_timings;
  const pcl_grasp::ObjectFigure figure(parameters);

  pcl_grasp::PipelineResult result =
      runner.run({file, file, runner.load.scale_to_m, runner.config.alignment.up, ""});
  if (!result_argument.empty())
    readResult(result_argument, file).applyTo(result);
  pcl_grasp::ObjectFigureData data =
      pcl_grasp::ObjectFigureData::fromResult(result, file, runner.config.grasp_plan.gripper);
  if (!result_argument.empty())
    data.annotations.caption_lines.push_back(
        {"class, margins, grasp, warnings and times from --result; geometry from this run",
         pcl_grasp::palette::kDimText});
  if (check_mesh) {
    pcl_grasp::FigureAnnotations checked;
    try {
      checked = checkGrasp(runner, result, check_mesh->empty() ? file : *check_mesh);
    }
    catch (const InputError& e) {
      if (!check_mesh->empty())
        throw;
      throw InputError(std::string(e.what()) + " (--check without MESH needs FILE to be a mesh)");
    }
    data.annotations.markers.insert(data.annotations.markers.end(), checked.markers.begin(),
                                    checked.markers.end());
    data.annotations.legend = checked.legend;
    data.annotations.caption_lines.insert(data.annotations.caption_lines.end(),
                                          checked.caption_lines.begin(),
                                          checked.caption_lines.end());
  }

  figure.render(data).savePng(output);
  std::cerr << kApp << ": " << file << ": " << result.label << "; wrote " << output << std::endl;
  return 0;
}

int
drawSheet(Runner& runner, const std::vector<std::string>& inputs, const std::string& manifest,
          const std::string& output, int columns, const std::string& view,
          const std::optional<int>& width, const std::optional<int>& height,
          const po::variables_map& vm)
{
  std::vector<pcl_grasp::ManifestEntry> entries;
  if (!manifest.empty())
    entries = pcl_grasp::readManifest(manifest);
  std::vector<Job> jobs;
  if (inputs.empty()) {
    if (manifest.empty())
      throw ParameterError("--sheet needs object files or --manifest (see --help)");
    for (const auto& entry : entries)
      jobs.push_back({entry.relative_path, entry.path, entry.scale_to_m,
                      entry.rotation.row(2).transpose(), entry.label});
  }
  else
    for (const auto& file : expandInputs(inputs)) {
      const pcl_grasp::ManifestEntry* entry = findManifestEntry(entries, file);
      if (entry && (!vm["units"].defaulted() || !vm["up"].defaulted()))
        throw ParameterError(file + ": --units and --up come from the manifest for its files");
      if (entry)
        jobs.push_back({file, file, entry->scale_to_m, entry->rotation.row(2).transpose(),
                        entry->label});
      else
        jobs.push_back({file, file, runner.load.scale_to_m, runner.config.alignment.up, ""});
    }
  if (jobs.empty())
    throw pcl_grasp_apps::noObjectFilesError(manifest, inputs);

  pcl_grasp::ObjectSheet::Parameters parameters;
  parameters.columns = columns;
  parameters.tile_width = width.value_or(parameters.tile_width);
  parameters.tile_height = height.value_or(parameters.tile_height);
  parameters.view = pcl_grasp::parseFigureView(view);
  const pcl_grasp::ObjectSheet sheet(parameters);

  std::vector<pcl_grasp::SheetEntry> tiles;
  std::size_t failed = 0, wrong = 0;
  for (const Job& job : jobs) {
    pcl_grasp::SheetEntry tile;
    tile.truth = job.truth;
    try {
      tile.data = pcl_grasp::ObjectFigureData::fromResult(runner.run(job), job.name,
                                                          runner.config.grasp_plan.gripper);
      if (pcl_grasp::ObjectSheet::isMisclassified(tile.truth, tile.data.label,
                                                  parameters.classes))
        ++wrong;
    }
    catch (const std::exception& e) {
      tile.data = pcl_grasp::ObjectFigureData{};
      tile.data.name = job.name;
      tile.error = e.what();
      std::cerr << kApp << ": error: " << job.name << ": " << e.what() << std::endl;
      ++failed;
    }
    tiles.push_back(std::move(tile));
  }
  sheet.render(tiles).savePng(output);
  std::cerr << kApp << ": " << jobs.size() << " objects, " << failed << " failed";
  if (!entries.empty())
    std::cerr << ", " << wrong << " misclassified";
  std::cerr << "; wrote " << output << std::endl;
  return failed > 0 ? 1 : 0;
}

int
drawConfusion(const std::string& path, const std::string& select, const std::string& output,
              const std::optional<int>& width, const std::optional<int>& height)
{
  const auto selection = pcl_grasp::parseSelection(select);
  const auto records = pcl_grasp::readEvaluationRecords(path);
  std::vector<const pcl_grasp::EvaluationRecord*> matching;
  for (const auto& record : records)
    if (record.matches(selection))
      matching.push_back(&record);
  if (matching.empty()) {
    std::string available;
    for (std::size_t i = 0; i < records.size() && i < 6; ++i)
      available += (i ? "; " : "") + records[i].describe();
    if (records.size() > 6)
      available += "; ...";
    throw InputError(path + ": no experiment matches --select '" + select + "' (" +
                     std::to_string(records.size()) + " experiments: " + available + ")");
  }
  if (matching.size() > 1)
    std::cerr << kApp << ": note: " << matching.size()
              << " experiments match; drew the first (" << matching.front()->describe()
              << "); narrow it with --select key=value,..." << std::endl;
  pcl_grasp::ConfusionMatrixFigure::Parameters parameters;
  parameters.width = width.value_or(parameters.width);
  parameters.height = height.value_or(parameters.height);
  pcl_grasp::ConfusionMatrixFigure(parameters).render(matching.front()->confusion).savePng(output);
  std::cerr << kApp << ": " << matching.front()->describe() << "; wrote " << output << std::endl;
  return 0;
}

/** --scene: one frame drawn by SceneFigure. */
int
drawScene(const std::vector<std::string>& inputs, const std::string& output,
          const std::string& config_path, const std::string& model, const std::string& up,
          bool other_mode, const std::optional<int>& width, const std::optional<int>& height,
          bool show_timings, pcl_grasp_apps::SensorOriginOptions& sensor_origin,
          const pcl_grasp::io::ReadLimits& limits, const po::variables_map& vm)
{
  if (other_mode)
    throw ParameterError("--scene draws one frame; it cannot be combined with --sheet, "
                         "--confusion, --result or --check");
  if (inputs.size() != 1)
    throw ParameterError(inputs.empty() ? "no frame file given (see --help)"
                                        : "one frame at a time with --scene");
  if (vm["no-sensor-origin"].as<bool>())
    throw ParameterError("--no-sensor-origin does not apply to --scene");
  const pcl_grasp::SensorOriginPolicy policy = sensor_origin.policy();
  pcl_grasp_apps::SceneViewOptions options;
  options.file = inputs.front();
  options.output = output;
  options.config_path = config_path;
  options.model = model;
  if (!vm["up"].defaulted())
    options.up = pcl_grasp::io::parseUpDirection(up);
  options.sensor_origin = policy.given;
  options.panel_width = width;
  options.panel_height = height;
  options.show_timings = show_timings;
  options.limits = limits;
  return pcl_grasp_apps::drawSceneFigure(options, kApp);
}

int
run(int argc, char** argv)
{
  std::vector<std::string> inputs;
  std::string output, config_path, model, up = "+Z", units = "m", result, manifest, confusion,
                                          select, view = "perspective", check;
  std::size_t points = 5000;
  int columns = 0;
  bool sheet = false, no_timings = false, scene = false;
  pcl_grasp::io::ReadLimits limits;

  po::options_description visible(
      "Usage:\n"
      "  pcl_grasp_viewer FILE -o OUT.png [--result JSON] [--check [MESH]]\n"
      "  pcl_grasp_viewer --sheet FILE|FOLDER... -o OUT.png [--manifest TSV] [--columns N]\n"
      "  pcl_grasp_viewer --confusion EVAL.json -o OUT.png [--select key=value,...]\n"
      "Draws PNG figures without a display (OpenCV only; see docs/viewer.md for the colours).\n"
      "FILE: runs the pipeline of --config on the object file (PCD, PLY, OBJ, STL, OFF; meshes\n"
      "are sampled) and draws it in the aligned frame (+Z up): front (along +Y), side (along -X),\n"
      "top and perspective views with the handle points, the fitted cylinder, the plate rule's\n"
      "bucket maxima and the grasp's gripper, and a caption with the class, margins, grasp and\n"
      "stage times, and, when the camera position is known (a PCD's VIEWPOINT, or\n"
      "--sensor-origin), an arrow from the camera's side. --check adds the grasp's test against\n"
      "the true mesh (GraspQuality).\n"
      "--sheet: one tile per object (name, predicted class; with --manifest the true class, and\n"
      "a red frame when a bottle/plate/mug was taken for something else).\n"
      "--confusion: the confusion matrix of one experiment of pcl_grasp_eval --json.\n"
      "Options");
  // clang-format off
  visible.add_options()
    ("help,h", "show this help")
    ("output,o", po::value(&output), "the PNG to write")
    ("config", po::value(&config_path),
     "pipeline configuration (default: the shipped models/default/pipeline.yaml)")
    ("model", po::value(&model), "model bundle folder (overrides the configuration's model:)")
    ("up", po::value(&up)->default_value(up),
     "the file's up direction: an axis (+X -X +Y -Y +Z -Z) or a vector x,y,z (normalised)")
    ("units", po::value(&units)->default_value(units), "file units: m, mm, cm or a factor to m")
    ("points", po::value(&points)->default_value(points), "points sampled from a mesh file")
    ("result", po::value(&result),
     "a line of pcl_grasp_classify's JSON output (the text, or a file of such lines: the one "
     "whose \"file\" is FILE) whose class, margins, rejection, grasp, warnings and times are "
     "shown instead of the viewer's own run; the geometry (aligned cloud, handle points, "
     "cylinder, rim buckets) still comes from FILE through the configuration's filters and "
     "alignment, so use the same --config, --up and --units as the classify run")
    ("check", po::value(&check)->implicit_value(""),
     "check the grasp against the object's true mesh (GraspQuality, the configuration's "
     "gripper): MESH, in FILE's frame and --units, or FILE itself when it is a mesh (then put "
     "--check after FILE, or write --check=MESH). Draws the two contacts (c0, c1), their "
     "normals, and the verdict in the caption")
    ("sheet", po::bool_switch(&sheet), "draw a sheet of all FILEs (or of the manifest's objects)")
    ("scene", po::bool_switch(&scene),
     "FILE is a whole depth-camera frame: the frame from the camera (its colours, else shaded "
     "by depth) with each object outlined in its colour, its class and its grasp, beside the "
     "table from above (docs/scenes.md); --up is the table's expected up in the frame")
    ("manifest", po::value(&manifest),
     "with --sheet: a dataset manifest (TSV) giving true labels, units and up axes; without "
     "FILEs every object of it is drawn")
    ("columns", po::value(&columns)->default_value(columns),
     "with --sheet: tiles per row (0: about square)")
    ("view", po::value(&view)->default_value(view),
     "with --sheet: the tile view: perspective, front, side or top")
    ("confusion", po::value(&confusion), "draw the confusion matrix from this pcl_grasp_eval "
     "--json file (or JSON lines of its results)")
    ("select", po::value(&select),
     "with --confusion: key=value,... choosing the experiment (keys: signature, kernel, split, "
     "views, objects, ...; the first match is drawn)")
    ("width", po::value<int>(), "image width (figure 1200, confusion 700; with --sheet the "
     "tile width, 300)")
    ("height", po::value<int>(), "image height (figure 900, confusion 600; with --sheet the "
     "tile height, 300)")
    ("no-timings", po::bool_switch(&no_timings),
     "leave the stage times out of the caption (for images that must not change between runs)");
  // clang-format on
  Runner runner;
  pcl_grasp_apps::SensorOriginOptions sensor_origin_options;
  sensor_origin_options.add(visible);
  pcl_grasp_apps::addReadLimitOptions(visible, limits);
  po::variables_map vm;
  if (!pcl_grasp_apps::parseCommandLine(argc, argv, visible, "input", po::value(&inputs), -1, vm))
    return 0;
  std::optional<int> width, height;
  if (vm.count("width"))
    width = vm["width"].as<int>();
  if (vm.count("height"))
    height = vm["height"].as<int>();

  const bool confusion_mode = vm.count("confusion") > 0;
  if (sheet && confusion_mode)
    throw ParameterError("--sheet and --confusion cannot be combined");
  if (!sheet && !manifest.empty())
    throw ParameterError("--manifest needs --sheet");
  if (!confusion_mode && vm.count("select"))
    throw ParameterError("--select needs --confusion");
  if ((sheet || confusion_mode) && (!result.empty() || vm.count("check")))
    throw ParameterError("--result and --check draw a single object; they cannot be combined "
                         "with --sheet or --confusion");
  std::optional<std::string> check_mesh;
  if (vm.count("check")) {
    check_mesh = check;
    // "--check FILE" without another FILE: Boost took FILE as the mesh; check FILE against itself.
    if (inputs.empty() && !check.empty())
      inputs.push_back(check);
  }
  checkOutput(output);

  if (scene)
    return drawScene(inputs, output, config_path, model, up,
                     sheet || confusion_mode || !result.empty() || vm.count("check") > 0, width,
                     height, !no_timings, sensor_origin_options, limits, vm);
  if (confusion_mode) {
    if (!inputs.empty())
      throw ParameterError("--confusion takes no FILE arguments");
    return drawConfusion(confusion, select, output, width, height);
  }
  if (!sheet && inputs.size() != 1)
    throw ParameterError(inputs.empty() ? "no object file given (see --help)"
                                        : "one object file at a time (or use --sheet)");
  if (points == 0 || points > kMaxPoints)
    throw ParameterError("--points must be in [1, " + std::to_string(kMaxPoints) + "]");

  runner.sensor_origin = sensor_origin_options.policy();
  runner.load.mesh_points = points;
  runner.load.limits = limits;
  runner.load.scale_to_m = pcl_grasp::io::parseUnitScale(units);
  pcl_grasp::io::validateLoadOptions(runner.load);
  runner.config = pcl_grasp::loadPipelineConfig(
      config_path.empty() ? pcl_grasp::defaultConfigPath() : config_path);
  if (!model.empty())
    runner.config.model_folder = fs::absolute(model).lexically_normal().string();
  // As pcl_grasp_classify: the up axis goes to the alignment, so that the file's frame is kept.
  if (!vm["up"].defaulted())
    runner.config.alignment.up = pcl_grasp::io::parseUpDirection(up);
  runner.pipeline.emplace(runner.config);

  if (sheet)
    return drawSheet(runner, inputs, manifest, output, columns, view, width, height, vm);
  return drawObject(runner, inputs.front(), result, check_mesh, output, width, height,
                    !no_timings);
}
}  // namespace

int
main(int argc, char** argv)
{
  return pcl_grasp_apps::runApp(kApp, [&]() { return run(argc, argv); });
}
