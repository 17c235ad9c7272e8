#pragma once

#include <pcl_grasp/classifiers/feature_table.h>
#include <pcl_grasp/classifiers/object_views.h>
#include <pcl_grasp/pipeline/filter_stage_registry.h>
#include <pcl_grasp/pipeline/pipeline_config.h>

#include <boost/program_options.hpp>

namespace pcl_grasp_apps
{
/** The options that say how training and evaluation views are made and filtered (shared by
 * pcl_grasp_train and pcl_grasp_eval, so that a model and its evaluation use the same words).
 * The defaults shown are the values the structs hold when this is called. --filters builds the
 * stages when the options are notified (a bad file is a ConfigError then). */
inline void
addViewOptions(boost::program_options::options_description& options,
               pcl_grasp::ViewProtocolParameters& views, pcl_grasp::ViewPreprocessing& filters)
{
  namespace po = boost::program_options;
  options.add_options()(
      "points", po::value(&views.full_points)->default_value(views.full_points),
      "points of a full view")(
      "partial-views", po::value(&views.partial_views)->default_value(views.partial_views),
      "partial views per object")(
      "view-seed", po::value(&views.seed)->default_value(views.seed), "seed of the views")(
      "renderers",
      po::value<std::string>()
          ->default_value(pcl_grasp::toString(views.renderers))
          ->notifier([&views](const std::string& names) {
            views.renderers = pcl_grasp::parseViewRenderers(names);
          }),
      "renderers of the partial views, taken in turn: scanner (VirtualScanner), hpr "
      "(hidden-point removal of a dense sample)")(
      "noise-scale-min", po::value(&views.min_noise_scale)->default_value(views.min_noise_scale),
      "smallest multiple of the Kinect axial noise sigma, drawn per partial view")(
      "noise-scale-max", po::value(&views.max_noise_scale)->default_value(views.max_noise_scale),
      "largest multiple of the Kinect axial noise sigma")(
      "elevation-min", po::value(&views.min_elevation_deg)->default_value(views.min_elevation_deg),
      "lowest camera elevation of a partial view above the table (degrees)")(
      "elevation-max", po::value(&views.max_elevation_deg)->default_value(views.max_elevation_deg),
      "highest camera elevation (degrees)")(
      "max-incidence", po::value(&views.max_incidence_deg)->default_value(views.max_incidence_deg),
      "scanner views: no point where the ray meets the surface more than this many degrees from "
      "its normal (grazing dropout; 90: off)")(
      "edge-shadow", po::value(&views.edge_shadow_px)->default_value(views.edge_shadow_px),
      "scanner views: no point within this many pixels of a surface more than --edge-jump "
      "nearer (the far side of depth edges; 0: off)")(
      "edge-jump", po::value(&views.edge_jump_m)->default_value(views.edge_jump_m),
      "depth step that makes an edge (m)")(
      "min-height", po::value(&views.min_height_m)->default_value(views.min_height_m),
      "partial views: drop points lower than this above the table (m), as a tabletop "
      "segmenter does")(
      "artefact-fraction",
      po::value(&views.artefact_fraction)->default_value(views.artefact_fraction),
      "share of the partial views made with --max-incidence, --edge-shadow and --min-height "
      "(drawn per view; the others by an ideal camera)")(
      "voxel-leaf", po::value(&filters.voxel_leaf_m)->default_value(filters.voxel_leaf_m),
      "VoxelGrid leaf (m) applied to every view before the signature; 0: off (use the "
      "pipeline's filter settings)")(
      "outlier-k", po::value(&filters.outlier_mean_k)->default_value(filters.outlier_mean_k),
      "StatisticalOutlierRemoval neighbours applied to every view; 0: off")(
      "outlier-std", po::value(&filters.outlier_stddev)->default_value(filters.outlier_stddev),
      "StatisticalOutlierRemoval standard-deviation multiplier")(
      "filters",
      po::value<std::string>()->value_name("PATH")->notifier([&filters](const std::string& path) {
        const pcl_grasp::PipelineConfig config = pcl_grasp::loadPipelineConfig(path);
        filters.stages = pcl_grasp::makeFilterStages<pcl::PointXYZ>(config.filters, config.source);
        filters.stages_source = path;
      }),
      "apply the filters: list of this pipeline configuration (e.g. models/default/pipeline.yaml, "
      "exactly what the pipeline runs) to every view before the signature, instead of "
      "--voxel-leaf and --outlier-k");
}

}  // namespace pcl_grasp_apps
