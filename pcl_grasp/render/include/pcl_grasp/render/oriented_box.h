#pragma once
// Moved to <pcl_grasp/core/oriented_box.h> (docs/architecture.md); this path keeps existing
// includes working.
#include <pcl_grasp/core/oriented_box.h>
