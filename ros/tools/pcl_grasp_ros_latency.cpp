// pcl_grasp_ros_latency: how long a running pcl_grasp_node takes from a cloud's publication to its
// result, and how much of that is the node rather than the library (docs/ros.md).
//
//   pcl_grasp_ros_latency [--frame FRAME.pcd | --synthetic] [--frames 100] [--warmup 3]
//                         [--node /pcl_grasp_node] [--png markers.png] [--json]
//
// Publishes the frame (as a depth camera's driver does: XYZRGB, organized if the file is) on
// `points`, one at a time, waiting for each result on `objects`, and reports per frame:
// - latency: from just before publish() (which serialises the message) to the objects message's
//   arrival here;
// - the node's callback time and its library call (the message's callback_ms, pipeline_ms);
// - overhead: latency minus the library call (transport both ways, the conversion, markers);
// then runs the same library call in this process on the same frame (the node's parameters, read
// from the master) as the reference. Medians and 99th percentiles.

#include "marker_snapshot.h"
#include "node_connection.h"
#include "ros_test_frames.h"

#include <pcl_grasp_ros/cloud_message_reader.h>
#include <pcl_grasp_ros/grasp_node_parameters.h>

#include <pcl_grasp/core/errors.h>
#include <pcl_grasp/io/scene_loader.h>
#include <pcl_grasp/pipeline/pipeline.h>
#include <pcl_grasp/pipeline/scene_pipeline.h>

#include <pcl/common/io.h>
#include <pcl_conversions/pcl_conversions.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <iostream>
#include <string>
#include <vector>

namespace
{
struct Options
{
  std::string frame;
  bool synthetic = false;
  int frames = 100;
  int warmup = 3;
  std::string node = "/pcl_grasp_node";
  std::string png;
  bool json = false;
  double timeout_s = 300.0;
};

[[noreturn]] void
usage(const std::string& problem)
{
  std::cerr << "pcl_grasp_ros_latency: error: " << problem << "\n"
            << "usage: pcl_grasp_ros_latency [--frame FRAME.pcd | --synthetic] [--frames N] "
               "[--warmup N] [--node NAME] [--png FILE] [--json]\n";
  std::exit(2);
}

Options
parse(int argc, char** argv)
{
  Options o;
  for (int i = 1; i < argc; ++i) {
    const std::string arg = argv[i];
    const auto value = [&]() -> std::string {
      if (i + 1 >= argc)
        usage(arg + " needs a value");
      return argv[++i];
    };
    if (arg == "--frame")
      o.frame = value();
    else if (arg == "--synthetic")
      o.synthetic = true;
    else if (arg == "--frames")
      o.frames = std::atoi(value().c_str());
    else if (arg == "--warmup")
      o.warmup = std::atoi(value().c_str());
    else if (arg == "--node")
      o.node = value();
    else if (arg == "--png")
      o.png = value();
    else if (arg == "--json")
      o.json = true;
    else if (arg == "--timeout")
      o.timeout_s = std::atof(value().c_str());
    else
      usage("unknown option '" + arg + "'");
  }
  if (o.frame.empty() == !o.synthetic)
    usage("give one of --frame FILE and --synthetic");
  if (o.frames < 1 || o.warmup < 0)
    usage("--frames must be >= 1 and --warmup >= 0");
  return o;
}

/** The value below which a fraction q of the samples lie (nearest rank). */
double
quantile(std::vector<double> values, double q)
{
  std::sort(values.begin(), values.end());
  const std::size_t rank =
      static_cast<std::size_t>(std::ceil(q * static_cast<double>(values.size())));
  return values[std::min(values.size() - 1, rank == 0 ? 0 : rank - 1)];
}

struct Series
{
  const char* name;
  std::vector<double> ms;
};

double
millisecondsBetween(std::chrono::steady_clock::time_point a, std::chrono::steady_clock::time_point b)
{
  return std::chrono::duration<double, std::milli>(b - a).count();
}
}  // namespace

int
main(int argc, char** argv)
{
  ros::init(argc, argv, "pcl_grasp_ros_latency", ros::init_options::AnonymousName);
  const Options options = parse(argc, argv);
  try {
    pcl::PointCloud<pcl::PointXYZRGB> frame;
    if (options.synthetic) {
      const auto scene = pcl_grasp_ros_test::tabletopScene(true);
      pcl::copyPointCloud(*scene.cloud, frame);
    }
    else {
      pcl::copyPointCloud(*pcl_grasp::io::loadScene(options.frame), frame);
    }
    sensor_msgs::PointCloud2 message;
    pcl::toROSMsg(frame, message);
    message.header.frame_id = "camera_rgb_optical_frame";

    pcl_grasp_ros_test::NodeConnection node(options.node);
    if (!node.connect(options.timeout_s))
      throw pcl_grasp::InputError("no pcl_grasp_node on points/objects (is it running?)");
    const auto parameters =
        pcl_grasp_ros::GraspNodeParameters::read(ros::NodeHandle(options.node));

    Series latency{"latency (publish to result)", {}};
    Series callback{"node callback", {}};
    Series library{"library call in the node", {}};
    Series overhead{"overhead (latency - library call)", {}};
    std::size_t objects_found = 0;
    visualization_msgs::MarkerArray::ConstPtr last_markers;
    for (int k = 0; k < options.warmup + options.frames; ++k) {
      message.header.stamp = ros::Time::now();
      const auto published = std::chrono::steady_clock::now();
      node.publish(message);
      const auto objects = node.waitObjects(message.header.stamp, options.timeout_s);
      if (!objects)
        throw pcl_grasp::InputError("no result for frame " + std::to_string(k) + " within " +
                                    std::to_string(options.timeout_s) + " s");
      if (k < options.warmup)
        continue;
      const double ms = millisecondsBetween(published, *node.objectsArrival(message.header.stamp));
      latency.ms.push_back(ms);
      callback.ms.push_back(objects->callback_ms);
      library.ms.push_back(objects->pipeline_ms);
      overhead.ms.push_back(ms - objects->pipeline_ms);
      objects_found = objects->objects.size();
      if (k + 1 == options.warmup + options.frames)
        last_markers = node.waitMarkers(message.header.stamp, options.timeout_s);
    }

    // The same call in this process, on the cloud the node reads from the message.
    pcl::PointCloud<pcl::PointXYZ>::Ptr cloud(new pcl::PointCloud<pcl::PointXYZ>);
    pcl_grasp_ros::CloudMessageReader().read(message, *cloud);
    Series in_process{"library call in this process", {}};
    const pcl_grasp::PipelineConfig config = parameters.pipelineConfig();
    const int runs = std::max(5, std::min(options.frames, 30));
    if (parameters.mode == pcl_grasp_ros::GraspNodeMode::scene) {
      pcl_grasp::ScenePipeline<pcl::PointXYZ> pipeline(config);
      for (int k = 0; k < runs + 1; ++k) {
        const double ms = pipeline.run(cloud).timing("total");
        if (k > 0)
          in_process.ms.push_back(ms);
      }
    }
    else {
      pcl_grasp::Pipeline<pcl::PointXYZ> pipeline(config);
      for (int k = 0; k < runs + 1; ++k) {
        const double ms = pipeline.run(cloud, Eigen::Vector3f::Zero()).timing("total");
        if (k > 0)
          in_process.ms.push_back(ms);
      }
    }

    const std::string source = options.synthetic ? "synthetic" : options.frame;
    const Series* all[] = {&latency, &callback, &library, &overhead, &in_process};
    if (options.json) {
      std::printf("{\"frame\":\"%s\",\"width\":%u,\"height\":%u,\"frames\":%d,\"objects\":%zu",
                  source.c_str(), message.width, message.height, options.frames, objects_found);
      const char* keys[] = {"latency", "callback", "pipeline", "overhead", "in_process"};
      for (int i = 0; i < 5; ++i)
        std::printf(",\"%s_ms\":{\"median\":%.3f,\"p99\":%.3f}", keys[i],
                    quantile(all[i]->ms, 0.5), quantile(all[i]->ms, 0.99));
      std::printf("}\n");
    }
    else {
      std::printf("%s: %ux%u, %zu objects, %d frames (after %d warm-up)\n", source.c_str(),
                  message.width, message.height, objects_found, options.frames, options.warmup);
      std::printf("%-36s %10s %10s\n", "ms", "median", "p99");
      for (const Series* s : all)
        std::printf("%-36s %10.2f %10.2f\n", s->name, quantile(s->ms, 0.5), quantile(s->ms, 0.99));
    }
    if (!options.png.empty()) {
      if (!last_markers)
        throw pcl_grasp::InputError("no markers for the last frame");
      pcl_grasp_ros::markerSnapshot(*last_markers, frame).savePng(options.png);
    }
  }
  catch (const pcl_grasp::Error& e) {
    std::cerr << "pcl_grasp_ros_latency: error: " << e.what() << "\n";
    return 1;
  }
  return 0;
}
