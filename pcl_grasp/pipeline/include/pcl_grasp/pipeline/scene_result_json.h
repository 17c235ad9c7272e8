#pragma once

#include <pcl_grasp/pipeline/scene_result.h>

#include <string>

namespace pcl_grasp
{
/** What a scene's JSON line says beyond the result itself. */
struct SceneJsonContext
{
  std::string file;           ///< "file"; left out when empty
  bool with_indices = false;  ///< each object's "indices" (row-major indices into the frame)
};

/** One frame as the JSON object pcl_grasp_classify --scene prints per file (one line, no
 * newline):
 *
 *   {"file":..,"table":{"coefficients":[a,b,c,d],"inliers":n,"hull":[[x,y,z],..]}|null,
 *    "objects":[{"id":k,"points":n,"indices":[..],"centroid":[x,y,z],"height_m":h,
 *                "class":..,"rejected":..,"margins":{..},"grasp":{"position":..,"approach":..,
 *                "closing":..,"width":w,"score":s,"strategy":..,"feasible":..}|null,
 *                "warnings":[..],"error":..},..],
 *    "sensor_origin":[x,y,z],"organized":b,"timings_ms":{stage:t,..},"warnings":[..],
 *    "points":{"input":n,"finite":m}}
 *
 * Everything (centroid, grasp, coefficients) is in the frame's (camera) frame, metres; the table's
 * normal (a, b, c) points up. "indices" only with with_indices; "error" only for an object the
 * object pipeline could not run on (then class is null). Locale-independent. */
std::string
sceneResultJson(const SceneResult& result, const SceneJsonContext& context = {});

}  // namespace pcl_grasp
