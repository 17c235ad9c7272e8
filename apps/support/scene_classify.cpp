#include "scene_classify.h"

#include "input_files.h"
#include "progress_bar.h"

#include <pcl_grasp/core/errors.h>
#include <pcl_grasp/io/json_writer.h>
#include <pcl_grasp/io/scene_loader.h>
#include <pcl_grasp/pipeline/pipeline_config.h>
#include <pcl_grasp/pipeline/scene_config.h>
#include <pcl_grasp/pipeline/scene_pipeline.h>
#include <pcl_grasp/pipeline/scene_result_json.h>

#include <unistd.h>

#include <algorithm>
#include <cstdio>
#include <iostream>
#include <map>
#include <memory>

namespace pcl_grasp_apps
{
namespace
{

std::string
withoutPrefix(const std::string& message, const std::string& path)
{
  const std::string prefix = path + ": ";
  return message.rfind(prefix, 0) == 0 ? message.substr(prefix.size()) : message;
}

std::string
sceneTable(const std::string& file, const pcl_grasp::SceneResult& result)
{
  std::string out = file + ": ";
  char line[512];
  if (result.table.found) {
    const Eigen::Vector4f& c = result.table.coefficients;
    std::snprintf(line, sizeof(line), "table (%.3f, %.3f, %.3f, %.3f), %zu inliers; ", c[0], c[1],
                  c[2], c[3], result.table.inliers.size());
    out += line;
  }
  else
    out += "no table; ";
  std::snprintf(line, sizeof(line), "%zu objects; %.1f ms\n", result.objects.size(),
                result.timing("total"));
  out += line;
  std::snprintf(line, sizeof(line), "  %3s %7s %-8s %8s  %-14s %8s  %-26s", "id", "points",
                "class", "margin", "strategy", "width_mm", "grasp_position_m");
  out += line;
  for (const auto& object : result.objects) {
    const auto& r = object.result;
    double best = r.margins.empty() ? 0.0 : *std::max_element(r.margins.begin(), r.margins.end());
    char position[64] = "-", width[32] = "-";
    std::string strategy = "-";
    if (object.has_grasp) {
      const auto& p = object.grasp.position;
      std::snprintf(position, sizeof(position), "(%.3f, %.3f, %.3f)", p.x(), p.y(), p.z());
      std::snprintf(width, sizeof(width), "%.1f", 1000.0 * object.grasp.width);
      strategy = object.grasp.strategy + (object.grasp.feasible ? "" : "!");
    }
    std::snprintf(line, sizeof(line), "\n  %3d %7zu %-8s %8.3f  %-14s %8s  %-26s", object.id,
                  object.segment.indices.size(), object.classified ? r.label.c_str() : "error",
                  best, strategy.c_str(), width, position);
    out += line;
    if (!object.classified)
      out += "\n      error: " + object.error;
    for (const auto& warning : r.warnings)
      out += "\n      warning: " + warning;
  }
  for (const auto& warning : result.warnings)
    out += "\n  warning: " + warning;
  return out;
}
}  // namespace

int
classifyScenes(const SceneClassifyOptions& options, const std::string& app)
{
  using pcl_grasp::ParameterError;
  if (options.format != "json" && options.format != "table")
    throw ParameterError("--format must be json or table, got '" + options.format + "'");
  if (options.inputs.empty())
    throw ParameterError("no frame files given (see --help)");
  pcl_grasp::PipelineConfig config = pcl_grasp::loadPipelineConfig(
      options.config_path.empty() ? pcl_grasp::defaultConfigPath() : options.config_path);
  if (!options.model.empty())
    pcl_grasp::setModelFolder(config, options.model);
  if (options.up) {
    auto scene = std::make_shared<pcl_grasp::SceneConfig>(config.scene ? *config.scene
                                                                        : pcl_grasp::SceneConfig{});
    scene->table.expected_up = *options.up;
    config.scene = scene;
  }
  pcl_grasp::ScenePipeline<pcl::PointXYZRGBA> pipeline(config);

  const std::vector<std::string> files = expandInputs(options.inputs);
  if (files.empty())
    throw noObjectFilesError("", options.inputs);
  ProgressBar progress(!options.quiet && files.size() >= 10 && isatty(STDERR_FILENO) &&
                       !isatty(STDOUT_FILENO));
  std::size_t ok = 0, failed = 0, objects = 0;
  std::map<std::string, std::size_t> per_class;
  for (std::size_t i = 0; i < files.size(); ++i) {
    const std::string& file = files[i];
    try {
      auto cloud = pcl_grasp::io::loadScene(file, options.limits);
      if (options.sensor_origin)
        cloud->sensor_origin_.head<3>() = *options.sensor_origin;
      const pcl_grasp::SceneResult result = pipeline.run(cloud);
      pcl_grasp::SceneJsonContext context;
      context.file = file;
      context.with_indices = options.indices;
      std::cout << (options.format == "json" ? pcl_grasp::sceneResultJson(result, context)
                                             : sceneTable(file, result))
                << '\n';
      ++ok;
      objects += result.objects.size();
      for (const auto& object : result.objects)
        ++per_class[object.classified ? object.result.label : "error"];
    }
    catch (const std::exception& e) {
      const std::string message = withoutPrefix(e.what(), file);
      if (options.format == "json")
        std::cout << "{\"file\":" << pcl_grasp::io::jsonString(file)
                  << ",\"error\":" << pcl_grasp::io::jsonString(message) << "}\n";
      else
        std::cout << file << ": error: " << message << '\n';
      std::cout.flush();
      std::cerr << app << ": error: " << file << ": " << message << std::endl;
      ++failed;
    }
    std::cout.flush();
    progress.update("classify", i + 1, files.size());
  }
  std::cerr << app << ": " << files.size() << " frames, " << ok << " ok, " << failed
            << " failed; " << objects << " objects";
  std::string classes;
  for (const auto& entry : per_class)
    classes += (classes.empty() ? " (" : ", ") + entry.first + " " + std::to_string(entry.second);
  std::cerr << classes << (classes.empty() ? "" : ")") << std::endl;
  if (!std::cout)
    throw pcl_grasp::InputError("stdout: write failed");
  return failed > 0 ? 1 : 0;
}

}  // namespace pcl_grasp_apps
