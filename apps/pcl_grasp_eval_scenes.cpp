// pcl_grasp_eval_scenes: whole frames with per-point labels through the scene pipeline (or a
// pcl_grasp_classify --scene --indices output read back), judged against the labels: the table's
// normal, each labelled object's best cluster, the classes of the found objects, their grasps
// against the labelled scene, the frame time. Markdown on stdout (docs/scenes.md's tables).
#include "app_main.h"
#include "command_line.h"
#include "input_files.h"
#include "read_limits_options.h"

#include <pcl_grasp/core/errors.h>
#include <pcl_grasp/evaluation/scene_evaluation.h>
#include <pcl_grasp/io/scene_loader.h>
#include <pcl_grasp/io/tsv_table.h>
#include <pcl_grasp/pipeline/pipeline_config.h>
#include <pcl_grasp/pipeline/scene_pipeline.h>

#include <boost/property_tree/json_parser.hpp>
#include <boost/property_tree/ptree.hpp>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <map>
#include <sstream>
#include <string>
#include <vector>

namespace
{
namespace fs = std::filesystem;
namespace po = boost::program_options;
namespace pt = boost::property_tree;
using pcl_grasp::InputError;
using pcl_grasp::ParameterError;

constexpr const char* kApp = "pcl_grasp_eval_scenes";

/** The frame file a manifest row's scene path names: "<folder>_<name>" (the dataset's
 * segmentation/mOSD/learn/learn33.pcd is learn_learn33.pcd) or its bare name. */
std::vector<std::string>
frameNames(const std::string& scene)
{
  const fs::path path(scene);
  std::vector<std::string> names{path.filename().string()};
  if (path.has_parent_path())
    names.push_back(path.parent_path().filename().string() + "_" + path.filename().string());
  return names;
}

/** frame file name -> object id -> truth. */
std::map<std::string, std::map<int, pcl_grasp::SceneObjectTruth>>
readTruth(const std::string& manifest)
{
  std::map<std::string, std::map<int, pcl_grasp::SceneObjectTruth>> truth;
  if (manifest.empty())
    return truth;
  const pcl_grasp::io::TsvTable table(manifest, "segment manifest");
  table.requireColumns({"scene", "object_id", "label"});
  for (std::size_t row = 0; row < table.rows(); ++row) {
    pcl_grasp::SceneObjectTruth object;
    object.label = table.field(row, "label");
    object.ambiguous = table.flag(row, "ambiguous");
    object.occluded = table.flag(row, "occluded");
    const int id = static_cast<int>(table.count(row, "object_id"));
    for (const auto& name : frameNames(table.field(row, "scene")))
      truth[name][id] = object;
  }
  return truth;
}

Eigen::Vector3f
vectorOf(const pt::ptree& node, const std::string& what)
{
  std::vector<float> values;
  for (const auto& item : node)
    values.push_back(item.second.get_value<float>());
  if (values.size() != 3)
    throw InputError(what + ": expected 3 numbers");
  return {values[0], values[1], values[2]};
}

/** The classify --scene --indices lines, by the file name they name. */
std::map<std::string, pcl_grasp::ObservedFrame>
readClassifyJson(const std::string& path)
{
  std::ifstream in(path);
  if (!in)
    throw InputError(path + ": cannot open");
  std::map<std::string, pcl_grasp::ObservedFrame> frames;
  std::string line;
  std::size_t number = 0;
  while (std::getline(in, line)) {
    ++number;
    if (line.find_first_not_of(" \t\r") == std::string::npos)
      continue;
    const std::string where = path + ":" + std::to_string(number);
    pt::ptree tree;
    try {
      std::istringstream text(line);
      pt::read_json(text, tree);
    }
    catch (const pt::json_parser_error& e) {
      throw InputError(where + ": malformed JSON (" + e.message() + ")");
    }
    const std::string file = tree.get<std::string>("file", "");
    if (tree.count("error"))
      throw InputError(where + ": " + file + " failed: " + tree.get<std::string>("error"));
    pcl_grasp::ObservedFrame frame;
    const auto table = tree.get_child_optional("table.coefficients");
    if (table) {
      std::vector<float> c;
      for (const auto& item : *table)
        c.push_back(item.second.get_value<float>());
      if (c.size() != 4)
        throw InputError(where + ": table.coefficients: expected 4 numbers");
      frame.table_found = true;
      frame.table = Eigen::Vector4f(c[0], c[1], c[2], c[3]);
    }
    const pt::ptree no_entries;
    const auto objects = tree.get_child_optional("objects");
    for (const auto& item : objects ? *objects : no_entries) {
      const pt::ptree& o = item.second;
      pcl_grasp::ObservedObject object;
      const auto indices = o.get_child_optional("indices");
      if (!indices)
        throw InputError(where + ": an object has no \"indices\" (run classify with --indices)");
      for (const auto& index : *indices)
        object.indices.push_back(index.second.get_value<int>());
      const std::string label = o.get<std::string>("class", "null");
      object.classified = label != "null";
      object.label = object.classified ? label : std::string();
      const auto grasp = o.get_child_optional("grasp");
      if (grasp && !grasp->empty() && grasp->data() != "null") {
        object.has_grasp = true;
        object.grasp.position = vectorOf(grasp->get_child("position"), where + ": grasp.position");
        object.grasp.frame =
            pcl_grasp::Grasp::makeFrame(vectorOf(grasp->get_child("approach"), where),
                                        vectorOf(grasp->get_child("closing"), where));
        object.grasp.width = grasp->get<float>("width");
        object.grasp.feasible = grasp->get<bool>("feasible");
        object.grasp.strategy = grasp->get<std::string>("strategy", "");
      }
      frame.objects.push_back(std::move(object));
    }
    const auto timings = tree.get_child_optional("timings_ms");
    for (const auto& item : timings ? *timings : no_entries)
      frame.timings_ms.emplace_back(item.first, item.second.get_value<double>());
    frames[fs::path(file).filename().string()] = std::move(frame);
  }
  return frames;
}

int
run(int argc, char** argv)
{
  std::vector<std::string> inputs;
  std::string manifest, config_path, model, classify_json, json_path, markdown_path;
  int repeat = 1;
  pcl_grasp::io::ReadLimits limits;
  po::options_description visible(
      "Usage: pcl_grasp_eval_scenes [options] FRAME|FOLDER...\n"
      "Runs each labelled frame (a PCD with an integer label field: 0 none, 1-9 the table,\n"
      "10 k + j object k) through the scene pipeline of --config, or takes its result from\n"
      "--classify-json, and judges it against the labels: the table normal against the plane\n"
      "fitted to the labelled table points, each object's best cluster (IoU; found, merged,\n"
      "split or missed; touching objects apart), the class of each found object against\n"
      "--manifest, its grasp against the labelled scene (the table plane, the other objects,\n"
      "the clutter). Prints the Markdown of docs/scenes.md.\n"
      "Options");
  // clang-format off
  visible.add_options()
    ("help,h", "show this help")
    ("manifest", po::value(&manifest),
     "segment manifest (real_segments/manifest.tsv: scene, object_id, label, ambiguous, "
     "occluded) giving each labelled object's class")
    ("config", po::value(&config_path),
     "pipeline configuration (default: the shipped models/default/pipeline.yaml)")
    ("model", po::value(&model), "model bundle folder (overrides the configuration's model:)")
    ("classify-json", po::value(&classify_json),
     "judge these results (pcl_grasp_classify --scene --indices output, one line per frame)"
     " instead of running the pipeline")
    ("repeat", po::value(&repeat)->default_value(repeat),
     "runs per frame; the frame time is the median")
    ("json", po::value(&json_path), "also write one JSON line per frame here")
    ("markdown,o", po::value(&markdown_path), "write the Markdown here instead of stdout");
  // clang-format on
  pcl_grasp_apps::addReadLimitOptions(visible, limits);
  po::variables_map vm;
  if (!pcl_grasp_apps::parseCommandLine(argc, argv, visible, "input", po::value(&inputs), -1, vm))
    return 0;
  if (inputs.empty())
    throw ParameterError("no frame files given (see --help)");
  if (repeat < 1 || repeat > 1000)
    throw ParameterError("--repeat must be in [1, 1000]");
  if (!classify_json.empty() && (repeat != 1 || !config_path.empty() || !model.empty()))
    throw ParameterError("--classify-json takes the results as they are: no --repeat, --config "
                         "or --model");

  const auto truth = readTruth(manifest);
  pcl_grasp::PipelineConfig config = pcl_grasp::loadPipelineConfig(
      config_path.empty() ? pcl_grasp::defaultConfigPath() : config_path);
  if (!model.empty())
    pcl_grasp::setModelFolder(config, model);
  std::unique_ptr<pcl_grasp::ScenePipeline<pcl::PointXYZRGBA>> pipeline;
  std::map<std::string, pcl_grasp::ObservedFrame> given;
  if (classify_json.empty())
    pipeline = std::make_unique<pcl_grasp::ScenePipeline<pcl::PointXYZRGBA>>(config);
  else
    given = readClassifyJson(classify_json);
  pcl_grasp::SceneEvaluationParameters parameters;
  parameters.gripper = pipeline ? pipeline->getObjectPipeline()->getGraspPlanner()->getPlan().gripper
                                : config.grasp_plan.gripper;
  if (config.scene)
    parameters.collision = config.scene->collision;

  std::ofstream json_out;
  if (!json_path.empty()) {
    json_out.open(json_path);
    if (!json_out)
      throw InputError(json_path + ": cannot write");
  }
  std::vector<pcl_grasp::FrameEvaluation> frames;
  for (const auto& file : pcl_grasp_apps::expandInputs(inputs)) {
    const auto cloud = pcl_grasp::io::loadScene(file, limits);
    const auto labels = pcl_grasp::io::loadSceneLabels(file, limits);
    const std::string name = fs::path(file).filename().string();
    pcl_grasp::ObservedFrame observed;
    if (pipeline) {
      std::vector<double> totals;
      pcl_grasp::SceneResult result;
      for (int r = 0; r < repeat; ++r) {
        result = pipeline->run(cloud);
        totals.push_back(result.timing("total"));
      }
      observed = pcl_grasp::observe(result);
      std::sort(totals.begin(), totals.end());
      const double median = totals.size() % 2 ? totals[totals.size() / 2]
                                              : 0.5 * (totals[totals.size() / 2 - 1] +
                                                       totals[totals.size() / 2]);
      for (auto& entry : observed.timings_ms)
        if (entry.first == "total")
          entry.second = median;
    }
    else {
      const auto found = given.find(name);
      if (found == given.end())
        throw InputError(classify_json + ": no line for " + name);
      observed = found->second;
    }
    const auto frame_truth = truth.find(name);
    pcl_grasp::FrameEvaluation frame = pcl_grasp::evaluateSceneFrame(
        *cloud, labels, observed,
        frame_truth == truth.end() ? std::map<int, pcl_grasp::SceneObjectTruth>{}
                                   : frame_truth->second,
        parameters);
    frame.file = file;
    if (json_out.is_open())
      json_out << pcl_grasp::frameEvaluationJson(frame) << '\n';
    std::cerr << kApp << ": " << name << ": " << frame.objects.size() << " labelled objects, "
              << frame.clusters << " clusters" << std::endl;
    frames.push_back(std::move(frame));
  }
  const std::string markdown = pcl_grasp::sceneEvaluationMarkdown(frames);
  if (markdown_path.empty())
    std::cout << markdown;
  else {
    std::ofstream out(markdown_path);
    out << markdown;
    if (!out)
      throw InputError(markdown_path + ": cannot write");
  }
  if (json_out.is_open() && !json_out)
    throw InputError(json_path + ": write failed");
  return 0;
}
}  // namespace

int
main(int argc, char** argv)
{
  return pcl_grasp_apps::runApp(kApp, [&]() { return run(argc, argv); });
}
