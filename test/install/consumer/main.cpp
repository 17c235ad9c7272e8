// A user's program: links pcl_grasp::pcl_grasp from an install tree and uses a stage of each module.
#include <pcl_grasp/triangle_mesh.h>

#include <iostream>

int
main()
{
  pcl_grasp::TriangleMesh mesh;
  mesh.vertices = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}};
  mesh.triangles = {{0, 1, 2}};
  if (mesh.surfaceArea() != 0.5)
    return 1;
  std::cout << "consumer: ok" << std::endl;
  return 0;
}
