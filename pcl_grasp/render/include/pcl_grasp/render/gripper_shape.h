#pragma once
// Moved to <pcl_grasp/grasping/gripper_shape.h> (docs/architecture.md): the scene collision
// check sweeps the same boxes. This path keeps existing includes working.
#include <pcl_grasp/grasping/gripper_shape.h>
