// A user's program: links pcl_grasp::pcl_grasp from an install tree and chains stages of each module
// with PCL: generate a mesh, write it, load it back (sampled, in mm with Y up), align it upright;
// then classify a generated mug with the installed default model (Classify finds the installed
// models/default/pipeline.yaml next to the library, not in the source tree). <pcl_grasp/errors.h>
// is the old path of <pcl_grasp/core/errors.h> (docs/architecture.md): code written against it
// must keep building.
#include <pcl_grasp/errors.h>
#include <pcl_grasp/filters/upright_alignment.h>
#include <pcl_grasp/io/object_loader.h>
#include <pcl_grasp/io/ply_writer.h>
#include <pcl_grasp/pipeline/classify.h>
#include <pcl_grasp/pipeline/pipeline_config.h>
#include <pcl_grasp/synthetic/household_objects.h>
#include <pcl_grasp/synthetic/primitives.h>

#include <pcl/common/common.h>
#include <pcl/point_types.h>

#include <cmath>
#include <cstdio>
#include <iostream>

int
main()
{
  // A 40 x 60 x 100 mm box whose up axis is the file's +Y.
  pcl_grasp::TriangleMesh box = pcl_grasp::synthetic::makeBox(40.f, 60.f, 100.f);
  Eigen::Affine3f z_to_y = Eigen::Affine3f(Eigen::AngleAxisf(-M_PI / 2, Eigen::Vector3f::UnitX()));
  box.transform(z_to_y);
  const std::string path = "consumer_box.ply";
  pcl_grasp::io::writePlyMesh(path, box);

  pcl_grasp::io::LoadOptions options;
  options.scale_to_m = pcl_grasp::io::parseUnitScale("mm");
  options.rotation = pcl_grasp::io::upAxisRotation("+Y");
  options.mesh_points = 2000;
  auto cloud = pcl_grasp::io::loadObject<pcl::PointXYZ>(path, options);
  std::remove(path.c_str());
  bool missing_file_is_input_error = false;
  try {
    pcl_grasp::io::loadObject<pcl::PointXYZ>("consumer_no_such_file.ply", options);
  }
  catch (const pcl_grasp::InputError&) {
    missing_file_is_input_error = true;
  }

  pcl_grasp::UprightAlignment<pcl::PointXYZ> align;
  align.setInputCloud(cloud);
  pcl::PointCloud<pcl::PointXYZ> upright;
  align.filter(upright);

  pcl::PointXYZ lo, hi;
  pcl::getMinMax3D(upright, lo, hi);
  const bool ok = upright.size() == 2000 && std::abs(lo.z) < 1e-6f &&
                  std::abs(hi.z - 0.1f) < 1e-4f && missing_file_is_input_error;
  std::cout << (ok ? "consumer: ok" : "consumer: wrong result") << " (" << upright.size()
            << " points, height " << hi.z - lo.z << " m)" << std::endl;

  const std::string mug_path = "consumer_mug.ply";
  pcl_grasp::io::writePlyMesh(mug_path, pcl_grasp::synthetic::makeMug());
  const std::string config = pcl_grasp::defaultConfigPath();
  pcl_grasp::Classify classify(config);
  classify.setPointCloud(mug_path, pcl_grasp::io::LoadOptions{});
  const std::string label = classify.getObjectClass();
  std::remove(mug_path.c_str());
  const bool installed = config.find(INSTALL_PREFIX) == 0;
  std::cout << "consumer: mug classified as " << label << " with " << config << std::endl;
  return ok && installed && label == "mug" ? 0 : 1;
}
