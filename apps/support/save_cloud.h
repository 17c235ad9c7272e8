#pragma once

#include <pcl_grasp/core/errors.h>

#include <pcl/io/pcd_io.h>
#include <pcl/point_cloud.h>

#include <filesystem>
#include <string>

namespace pcl_grasp_apps
{
/** Writes a binary PCD, with an InputError naming the file and the reason if it cannot. */
template <typename PointT>
void
saveCloud(const std::string& path, const pcl::PointCloud<PointT>& cloud)
{
  const std::filesystem::path folder = std::filesystem::path(path).parent_path();
  if (!folder.empty() && !std::filesystem::is_directory(folder))
    throw pcl_grasp::InputError(path + ": cannot write: folder " + folder.string() +
                                " does not exist");
  if (cloud.empty())
    throw pcl_grasp::InputError(path + ": cannot write an empty cloud as binary PCD");
  int status = -1;
  try {
    status = pcl::io::savePCDFileBinary(path, cloud);
  }
  catch (const std::exception&) {
    status = -1;
  }
  if (status != 0)
    throw pcl_grasp::InputError(path + ": cannot write (permission denied or disk full?)");
}

}  // namespace pcl_grasp_apps
