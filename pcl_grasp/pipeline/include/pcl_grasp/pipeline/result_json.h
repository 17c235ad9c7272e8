#pragma once

#include <pcl_grasp/pipeline/pipeline_result.h>
#include <pcl_grasp/pipeline/sensor_origin.h>

#include <string>

namespace pcl_grasp
{
/** What a JSON line says beyond the result itself. */
struct ResultJsonContext
{
  std::string file;      ///< "file"; left out when empty
  std::string expected;  ///< "expected" (a manifest's label); left out when empty
  SensorOriginSource sensor_origin_source = SensorOriginSource::none;
};

/** One result as the JSON object pcl_grasp_classify prints per file (one line, no newline):
 *
 *   {"file":..,"expected":..,"class":"bottle|plate|mug|unknown","rejected":..,"margins":{..},
 *    "probabilities":{..},"grasp":{"position":[x,y,z],"approach":[..],"closing":[..],"width":w,
 *    "score":s,"strategy":..,"feasible":..}|null,"sensor_origin":[x,y,z]|null,
 *    "sensor_origin_source":"file|option|none","up":[x,y,z],"timings_ms":{stage:t,..},
 *    "warnings":[..],"points":{"input":n,"filtered":m}}
 *
 * probabilities only when the bundle has them; sensor_origin is what the grasp strategies were
 * given (null when unknown or not used; a source other than "none" with a null origin means it was
 * ignored, and warnings say why). Positions in the input's frame, metres. Locale-independent. */
std::string
resultJson(const PipelineResult& result, const ResultJsonContext& context = {});

}  // namespace pcl_grasp
