#include "calib/app/options_file.h"

#include "calib/io/input_error.h"
#include "calib/io/yaml_field.h"

namespace roadcalib::app {

void ApplyOptionsFile(const std::string& file, CalibrationOptions* options) {
  const YamlField config = YamlField::Load(file);
  config.ExpectOnlyKeys({"costs", "optimizer", "map", "render", "images", "random_selection"});
  if (config.Has("costs")) {
    const YamlField costs = config["costs"];
    costs.ExpectOnlyKeys({"preset", "k_edge", "k_nid", "k_plane", "use_edge", "use_nid",
                          "use_plane", "edge_border_px", "edges"});
    if (costs.Has("preset")) {
      const std::string preset = costs["preset"].Text();
      if (preset == "paper") {
        options->costs = CostOptions::Paper();
      } else if (preset != "default") {
        costs["preset"].Fail("expected default or paper");
      }
    }
    if (costs.Has("k_edge")) options->costs.k_edge = costs["k_edge"].Number();
    if (costs.Has("k_nid")) options->costs.k_nid = costs["k_nid"].Number();
    if (costs.Has("k_plane")) options->costs.k_plane = costs["k_plane"].Number();
    if (costs.Has("use_edge")) options->costs.use_edge = costs["use_edge"].Flag();
    if (costs.Has("use_nid")) options->costs.use_nid = costs["use_nid"].Flag();
    if (costs.Has("use_plane")) options->costs.use_plane = costs["use_plane"].Flag();
    if (costs.Has("edge_border_px")) {
      const double border = costs["edge_border_px"].Number();
      if (border < 0 || border != static_cast<int>(border)) {
        costs["edge_border_px"].Fail("expected a whole number of pixels, 0 or more");
      }
      options->costs.edge.border_px = static_cast<int>(border);
    }
    if (costs.Has("edges")) {
      const std::string edges = costs["edges"].Text();
      if (edges == "gradient") {
        options->costs.edge.edges = EdgeAlignmentOptions::Edges::kGradientRamp;
      } else if (edges == "canny") {
        options->costs.edge.edges = EdgeAlignmentOptions::Edges::kCanny;
      } else {
        costs["edges"].Fail("expected gradient or canny");
      }
    }
  }
  if (config.Has("optimizer")) {
    const YamlField optimizer = config["optimizer"];
    optimizer.ExpectOnlyKeys({"algorithm", "max_evaluations_per_level", "restarts_from_cost_curves"});
    if (optimizer.Has("algorithm")) options->minimizer.algorithm = optimizer["algorithm"].Text();
    if (optimizer.Has("max_evaluations_per_level")) {
      const int n = static_cast<int>(optimizer["max_evaluations_per_level"].Number());
      for (PyramidLevel& level : options->schedule) level.max_evaluations = n;
    }
    if (optimizer.Has("restarts_from_cost_curves")) {
      options->sweep.max_reoptimisations =
          static_cast<int>(optimizer["restarts_from_cost_curves"].Number());
    }
  }
  if (config.Has("map")) {
    const YamlField map = config["map"];
    map.ExpectOnlyKeys({"keep_marking_relief", "min_path_ahead_m"});
    if (map.Has("keep_marking_relief")) {
      options->map.discs.keep_marking_relief = map["keep_marking_relief"].Flag();
    }
    if (map.Has("min_path_ahead_m")) options->min_path_ahead_m = map["min_path_ahead_m"].Number();
  }
  if (config.Has("render")) {
    const YamlField render = config["render"];
    render.ExpectOnlyKeys({"blend"});
    if (render.Has("blend")) options->splat.blend = render["blend"].Flag();
  }
  if (config.Has("images")) options->selection.choice.count = static_cast<int>(config["images"].Number());
  if (config.Has("random_selection")) options->selection.choice.random = config["random_selection"].Flag();
  if (!options->Check()) throw InputError(file, "the options it sets are not valid together");
}

}  // namespace roadcalib::app
