#pragma once
// The test client's side of a running pcl_grasp_node: publishes on `points`, collects what the node
// publishes on `objects`, `grasps`, `markers` and its error lines on /rosout, and waits for them
// (a condition with a deadline: nothing here sleeps to assert timing).

#include <geometry_msgs/PoseArray.h>
#include <pcl_grasp_msgs/ObjectGraspArray.h>
#include <ros/ros.h>
#include <rosgraph_msgs/Log.h>
#include <sensor_msgs/PointCloud2.h>
#include <visualization_msgs/MarkerArray.h>

#include <algorithm>
#include <chrono>
#include <condition_variable>
#include <map>
#include <mutex>
#include <optional>
#include <string>
#include <vector>

namespace pcl_grasp_ros_test
{
class NodeConnection
{
public:
  /** node: the node's name, whose /rosout lines are collected. */
  explicit NodeConnection(const std::string& node) : node_(node), spinner_(2)
  {
    ros::NodeHandle handle;
    points_ = handle.advertise<sensor_msgs::PointCloud2>("points", 20);
    objects_ = handle.subscribe("objects", 50, &NodeConnection::onObjects, this);
    grasps_ = handle.subscribe("grasps", 50, &NodeConnection::onGrasps, this);
    markers_ = handle.subscribe("markers", 50, &NodeConnection::onMarkers, this);
    rosout_ = handle.subscribe("/rosout", 200, &NodeConnection::onLog, this);
    spinner_.start();
  }
  ~NodeConnection() { spinner_.stop(); }

  /** True once the node subscribes to points and publishes to the three outputs, here. */
  bool
  connect(double timeout_s)
  {
    return waitUntil(timeout_s, [this] {
      return points_.getNumSubscribers() > 0 && objects_.getNumPublishers() > 0 &&
             grasps_.getNumPublishers() > 0 && markers_.getNumPublishers() > 0;
    });
  }

  /** True once /rosout has a publisher other than this process (the node's log). */
  bool
  connectLog(double timeout_s)
  {
    return waitUntil(timeout_s, [this] { return rosout_.getNumPublishers() > 1; });
  }

  void
  publish(const sensor_msgs::PointCloud2& message)
  {
    points_.publish(message);
  }

  pcl_grasp_msgs::ObjectGraspArray::ConstPtr
  waitObjects(const ros::Time& stamp, double timeout_s)
  {
    return waitFor(objects_by_stamp_, stamp, timeout_s);
  }
  geometry_msgs::PoseArray::ConstPtr
  waitGrasps(const ros::Time& stamp, double timeout_s)
  {
    return waitFor(grasps_by_stamp_, stamp, timeout_s);
  }
  visualization_msgs::MarkerArray::ConstPtr
  waitMarkers(const ros::Time& stamp, double timeout_s)
  {
    std::unique_lock<std::mutex> lock(mutex_);
    const auto find = [&] {
      for (const auto& m : markers_received_)
        if (!m->markers.empty() && m->markers[0].header.stamp == stamp)
          return m;
      return visualization_msgs::MarkerArray::ConstPtr();
    };
    visualization_msgs::MarkerArray::ConstPtr found;
    changed_.wait_for(lock, seconds(timeout_s), [&] { return (found = find()) != nullptr; });
    return found;
  }

  /** When the objects message of that stamp arrived here (steady clock); nullopt if it has not. */
  std::optional<std::chrono::steady_clock::time_point>
  objectsArrival(const ros::Time& stamp)
  {
    std::lock_guard<std::mutex> lock(mutex_);
    const auto found = objects_arrival_.find(stamp);
    if (found == objects_arrival_.end())
      return std::nullopt;
    return found->second;
  }

  /** The stamps of every objects message so far, in arrival order. */
  std::vector<ros::Time>
  objectStamps()
  {
    std::lock_guard<std::mutex> lock(mutex_);
    return object_stamps_;
  }

  /** The first ERROR line of the node containing text, waiting at most timeout_s. */
  std::optional<std::string>
  waitErrorLog(const std::string& text, double timeout_s)
  {
    std::unique_lock<std::mutex> lock(mutex_);
    std::optional<std::string> found;
    changed_.wait_for(lock, seconds(timeout_s), [&] {
      for (const auto& line : error_lines_)
        if (line.find(text) != std::string::npos) {
          found = line;
          return true;
        }
      return false;
    });
    return found;
  }

  std::size_t
  errorLogCount(const std::string& text)
  {
    std::lock_guard<std::mutex> lock(mutex_);
    std::size_t n = 0;
    for (const auto& line : error_lines_)
      n += line.find(text) != std::string::npos;
    return n;
  }

private:
  static std::chrono::duration<double>
  seconds(double s)
  {
    return std::chrono::duration<double>(s);
  }

  template <typename Predicate>
  bool
  waitUntil(double timeout_s, Predicate done)
  {
    const auto deadline =
        std::chrono::steady_clock::now() +
        std::chrono::duration_cast<std::chrono::steady_clock::duration>(seconds(timeout_s));
    std::unique_lock<std::mutex> lock(mutex_);
    while (!done()) {
      // Connections are made by roscpp's own threads with no callback to wake on: look again.
      const auto next = std::chrono::steady_clock::now() + std::chrono::milliseconds(20);
      if (changed_.wait_until(lock, std::min(deadline, next)) ==
              std::cv_status::timeout &&
          std::chrono::steady_clock::now() >= deadline)
        return done();
    }
    return true;
  }

  template <typename MessagePtr>
  MessagePtr
  waitFor(const std::map<ros::Time, MessagePtr>& received, const ros::Time& stamp, double timeout_s)
  {
    std::unique_lock<std::mutex> lock(mutex_);
    changed_.wait_for(lock, seconds(timeout_s), [&] { return received.count(stamp) > 0; });
    const auto found = received.find(stamp);
    return found == received.end() ? MessagePtr() : found->second;
  }

  void
  onObjects(const pcl_grasp_msgs::ObjectGraspArray::ConstPtr& message)
  {
    const auto now = std::chrono::steady_clock::now();
    std::lock_guard<std::mutex> lock(mutex_);
    objects_arrival_[message->header.stamp] = now;
    objects_by_stamp_[message->header.stamp] = message;
    object_stamps_.push_back(message->header.stamp);
    changed_.notify_all();
  }
  void
  onGrasps(const geometry_msgs::PoseArray::ConstPtr& message)
  {
    std::lock_guard<std::mutex> lock(mutex_);
    grasps_by_stamp_[message->header.stamp] = message;
    changed_.notify_all();
  }
  void
  onMarkers(const visualization_msgs::MarkerArray::ConstPtr& message)
  {
    std::lock_guard<std::mutex> lock(mutex_);
    markers_received_.push_back(message);
    changed_.notify_all();
  }
  void
  onLog(const rosgraph_msgs::Log::ConstPtr& message)
  {
    if (message->name != node_ || message->level < rosgraph_msgs::Log::ERROR)
      return;
    std::lock_guard<std::mutex> lock(mutex_);
    error_lines_.push_back(message->msg);
    changed_.notify_all();
  }

  std::string node_;
  ros::AsyncSpinner spinner_;
  ros::Publisher points_;
  ros::Subscriber objects_, grasps_, markers_, rosout_;
  std::mutex mutex_;
  std::condition_variable changed_;
  std::map<ros::Time, pcl_grasp_msgs::ObjectGraspArray::ConstPtr> objects_by_stamp_;
  std::vector<ros::Time> object_stamps_;
  std::map<ros::Time, std::chrono::steady_clock::time_point> objects_arrival_;
  std::map<ros::Time, geometry_msgs::PoseArray::ConstPtr> grasps_by_stamp_;
  std::vector<visualization_msgs::MarkerArray::ConstPtr> markers_received_;
  std::vector<std::string> error_lines_;
};

}  // namespace pcl_grasp_ros_test
