#pragma once

#include <pcl_grasp/core/triangle_mesh.h>

#include <cstddef>
#include <string>
#include <vector>

namespace pcl_grasp
{
/** A generated object for training: upright (+Z up), metres, with its class. */
struct LabelledMesh
{
  std::string name;   ///< e.g. "synthetic/can_3"
  std::string label;  ///< bottle, plate or mug
  TriangleMesh mesh;
};

/** per_kind generated objects of each household kind (mug, cup, glass, bottle, can, bowl, plate),
 * their sizes drawn uniformly from ranges that cover everyday objects of the class (documented in
 * docs/results.md), so that training sees shapes the meshes of a dataset may lack: wide low tins
 * and tall cans are bottles, deep bowls and flat plates are plates, mugs of every proportion. A
 * quarter of the cans lie on their side (a can on a table is still a can). Deterministic for a
 * seed. Throws ParameterError if per_kind exceeds 10000. */
std::vector<LabelledMesh>
makeSyntheticTrainingObjects(std::size_t per_kind, unsigned seed = 1);

}  // namespace pcl_grasp
