// pcl_grasp_generate: writes synthetic household objects as watertight PLY meshes.
#include "app_main.h"
#include "command_line.h"

#include <pcl_grasp/core/errors.h>
#include <pcl_grasp/io/ply_writer.h>
#include <pcl_grasp/synthetic/household_objects.h>

#include <boost/program_options.hpp>

#include <filesystem>
#include <iostream>
#include <string>

namespace
{
namespace po = boost::program_options;

void
writeObject(const std::string& kind, const std::string& path, int segments,
            pcl_grasp::io::PlyEncoding encoding)
{
  const pcl_grasp::TriangleMesh mesh = pcl_grasp::synthetic::makeObject(kind, segments);
  pcl_grasp::io::writePlyMesh(path, mesh, encoding);
  std::cout << "wrote " << path << ": " << kind << ", " << mesh.vertices.size() << " vertices, "
            << mesh.triangles.size() << " triangles" << std::endl;
}

int
run(int argc, char** argv)
{
  std::string kind, output, all_dir;
  int segments = 0;
  po::options_description visible(
      "Usage: pcl_grasp_generate KIND -o OUT.ply [--ascii] [--segments N]\n"
      "       pcl_grasp_generate --all DIR [--ascii] [--segments N]\n"
      "       pcl_grasp_generate --list\n"
      "Writes a synthetic household object as a closed mesh in metres, standing on z = 0 with its\n"
      "axis on Z (a mug's handle along +X). Binary little-endian PLY unless --ascii.\n"
      "Options");
  // clang-format off
  visible.add_options()
    ("help,h", "show this help")
    ("output,o", po::value(&output), "output PLY file")
    ("ascii", "write ASCII PLY")
    ("segments", po::value(&segments), "divisions around the Z axis (default: each kind's own)")
    ("list", "print the known kinds, one per line")
    ("all", po::value(&all_dir), "write every kind as DIR/<kind>.ply");
  // clang-format on
  po::variables_map vm;
  if (!pcl_grasp_apps::parseCommandLine(argc, argv, visible, "kind", po::value(&kind), 1, vm))
    return 0;

  if (vm.count("list")) {
    for (const auto& k : pcl_grasp::synthetic::objectKinds())
      std::cout << k << '\n';
    return 0;
  }
  if (vm.count("segments") && segments < 3)
    throw pcl_grasp::ParameterError("--segments must be at least 3, got " +
                                    std::to_string(segments));
  const auto encoding = vm.count("ascii") ? pcl_grasp::io::PlyEncoding::ascii
                                          : pcl_grasp::io::PlyEncoding::binary_little_endian;
  if (vm.count("all")) {
    if (vm.count("kind") || vm.count("output"))
      throw pcl_grasp::ParameterError("--all DIR takes neither a KIND nor -o");
    std::filesystem::create_directories(all_dir);
    for (const auto& k : pcl_grasp::synthetic::objectKinds())
      writeObject(k, (std::filesystem::path(all_dir) / (k + ".ply")).string(), segments, encoding);
    return 0;
  }
  if (!vm.count("kind"))
    throw pcl_grasp::ParameterError("give a KIND (see --list), or --all DIR");
  if (!vm.count("output"))
    throw pcl_grasp::ParameterError("-o OUT.ply is required");
  writeObject(kind, output, segments, encoding);
  return 0;
}
}  // namespace

int
main(int argc, char** argv)
{
  return pcl_grasp_apps::runApp("pcl_grasp_generate", [&]() { return run(argc, argv); });
}
