#pragma once
// Moved to <pcl_grasp/core/thread_buffer.h> (docs/architecture.md); this path keeps existing
// includes working.
#include <pcl_grasp/core/thread_buffer.h>
