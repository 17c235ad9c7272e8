#pragma once
// Moved to <pcl_grasp/io/dataset_manifest.h> (docs/architecture.md); this path keeps existing
// includes working.
#include <pcl_grasp/io/dataset_manifest.h>
