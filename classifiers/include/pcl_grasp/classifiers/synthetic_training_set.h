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
  std::string label;  ///< bottle, plate, mug or other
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

/** per_kind generated objects of each of four shapes that are none of the three classes, labelled
 * "other", as negatives that teach the classifier where "unknown" lies: balls (radius 2-8 cm),
 * ellipsoids (semi-axes 1.5-10 cm, standing on their lowest point: fruit, eggs, toys), boxes
 * (sides 2-25 cm) and long bars lying flat (3-8 times longer than wide: tools, remotes).
 * Deterministic for a seed. Throws ParameterError if per_kind exceeds 10000. */
std::vector<LabelledMesh>
makeSyntheticOtherObjects(std::size_t per_kind, unsigned seed = 1);

}  // namespace pcl_grasp
