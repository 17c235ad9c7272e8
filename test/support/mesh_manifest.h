#pragma once

#include "test_support.h"

#include <pcl_grasp/core/triangle_mesh.h>
#include <pcl_grasp/io/ply_writer.h>

#include <sstream>
#include <string>

namespace pcl_grasp_test
{
/** A dataset manifest.tsv of generated meshes, in the columns of the project's dataset manifest
 * (docs/datasets.md), for the apps' tests. */
class MeshManifest
{
public:
  explicit MeshManifest(const TempDir& dir) : dir_(dir)
  {
    text_ << "path\tlabel\tambiguous\tquality\tup\tR\tscale_to_m\tmetric\theight_m\twidth_m\t"
             "dup_group\tsource\tsource_repo\toriginal_path\tcommit\tlicense\tnote\n";
  }

  /** Writes mesh to objects/<name>.ply under the folder and lists it: upright (+Z), metres,
   * scorable, its own dup group, source "generated". */
  void
  add(const std::string& name, const std::string& label, const pcl_grasp::TriangleMesh& mesh)
  {
    const std::string relative = "objects/" + name + ".ply";
    pcl_grasp::io::writePlyMesh(dir_.file(relative), mesh);
    text_ << relative << '\t' << label << "\t0\tok\t+Z\t1,0,0,0,1,0,0,0,1\t1\t1\t0\t0\t" << name
          << "\tgenerated\t-\t-\t-\tnone\t\n";
  }

  /** Appends rows as given (each ending in a newline). */
  void
  addRows(const std::string& rows)
  {
    text_ << rows;
  }

  /** Writes the manifest as manifest.tsv in the folder. */
  void
  write() const
  {
    writeFile(dir_.file("manifest.tsv"), text_.str());
  }

private:
  const TempDir& dir_;
  std::ostringstream text_;
};

}  // namespace pcl_grasp_test
