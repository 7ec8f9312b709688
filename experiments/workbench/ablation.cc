// Ablations for cost design (issue 8, item 4): the same calibrations from the same seeded
// offsets (within 0.3 m and 3 deg, as Fig. 9) with one thing changed at a time, errors against
// the same reference. Each study writes the runs, a per-variant summary and error box plots.
#include <fmt/core.h>

#include <chrono>
#include <memory>
#include <utility>

#include "experiments/workbench/experiments.h"
#include "experiments/workbench/run_table.h"

namespace roadcalib::experiments {
namespace {

struct Variant {
  std::string name;
  CalibrationOptions options;
  int global_evaluations = 0;  // > 0: a DIRECT-L first stage (CalibrateFromOffset)
  int first_images = 0;        // > 0: only the first k images of the base problem
  bool own_problem = false;    // the selection differs from the base: prepared on its own
};

struct Study {
  std::string name;  // file prefix and page name
  std::string title;
  std::string introduction;
  CalibrationOptions base;  // the problem's (the selection, the reference's calibration)
  std::vector<Variant> variants;
};

int RunsFor(ExperimentSize size) { return size == ExperimentSize::kQuick ? 1 : 20; }

std::vector<std::string> VariantNames(const Study& study) {
  std::vector<std::string> names;
  for (const Variant& variant : study.variants) names.push_back(variant.name);
  return names;
}

ExperimentOutput RunStudy(const ExperimentInput& input, const Study& study) {
  const CalibrationOptions& base = study.base;
  const auto start = std::chrono::steady_clock::now();
  const std::vector<std::size_t> chosen =
      ChosenVariants(study.name, VariantNames(study), input.variants);
  const CalibrationProblem problem(*input.drive, base, input.progress);
  RequireUsable(problem, *input.drive, study.name);
  const Reference reference = FindReference(*input.drive, problem, base, input.progress);
  const int runs = RunsFor(input.size);
  const std::vector<Vector6d> offsets = UniformOffsets(runs, 0.3, 3.0 * kDegToRad, 1);

  std::vector<RunGroup> groups;
  for (std::size_t v : chosen) {
    const Variant& variant = study.variants[v];
    std::unique_ptr<CalibrationProblem> own;
    if (variant.own_problem) {
      own = std::make_unique<CalibrationProblem>(*input.drive, variant.options, input.progress);
      RequireUsable(*own, *input.drive, variant.name);
    } else if (variant.first_images > 0 &&
               static_cast<std::size_t>(variant.first_images) < problem.images().size()) {
      own = FirstImages(*input.drive, problem, static_cast<std::size_t>(variant.first_images),
                        variant.options, input.progress);
    }
    const CalibrationProblem& used = own ? *own : problem;
    RunGroup group{variant.name, {}};
    const std::string stage =
        fmt::format("{}, variant {} of {} ({})", study.name, v + 1, study.variants.size(),
                    variant.name);
    for (int i = 0; i < runs; ++i) {
      RunRecord run = CalibrateFromOffset(used, reference, offsets[i], variant.options,
                                          variant.global_evaluations);
      run.seed = static_cast<std::uint64_t>(i + 1);
      ReportRun(input.progress, stage, i + 1, runs, run);
      group.runs.push_back(run);
    }
    groups.push_back(std::move(group));
  }

  ExperimentOutput output;
  const SuccessCriterion success;
  output.csv = WriteRunCsvs(groups, success, input.out, study.name);
  output.png =
      WriteErrorBoxPlots(groups, GroupAxisName(study.name), study.title, input.out, study.name);

  std::string introduction =
      study.introduction +
      fmt::format(
          " Drive {}: {} calibrations per variant from the same random offsets within "
          "0.3 m and 3 deg per axis; errors against {}. Size: {}.",
          input.drive->name, runs, reference.source, ToString(input.size));
  introduction += ChosenVariantsNote(chosen, study.variants.size());
  ExperimentPage page(study.title, introduction);
  NoteTunedOptions(input, &page);
  AddRunSections(groups, success, output.png, GroupAxisName(study.name), output.csv, &page);
  output.html = input.out / (study.name + ".html");
  page.Write(output.html);
  for (const auto& row : SummaryRows(groups, success)) {
    output.summary.push_back(fmt::format("{}: median error {} m, {} deg, success {}, {} s a run",
                                         row[0], row[3], row[7], row[2], row[11]));
  }
  output.seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return output;
}

Variant WithCosts(const std::string& name, const CalibrationOptions& base, bool edge, bool nid,
                  bool plane, bool geometry) {
  Variant variant{name, base};
  variant.options.costs.use_edge = edge;
  variant.options.costs.use_nid = nid;
  variant.options.costs.use_plane = plane;
  variant.options.costs.use_geometry = geometry;
  return variant;
}

Variant WithWeight(const std::string& name, const CalibrationOptions& base, double CostOptions::*k,
                   double factor) {
  Variant variant{name, base};
  variant.options.costs.*k *= factor;
  return variant;
}

Study CostStudy(const ExperimentInput& input) {
  const CalibrationOptions base = BaseOptions(input);
  Study study{"ablation_costs",
              "Ablation: costs, their forms and weights",
              "Each cost of f_sum (eq. 11, with the geometry term beyond the paper) alone and "
              "in pairs, the paper's three without geometry, the paper's raw edge sum and "
              "signed plane sum with its weights k = (2, 500, 0.1) (CostOptions::Paper), and "
              "each default weight divided and multiplied by 5.",
              base,
              {}};
  study.variants = {
      WithCosts("all (default)", base, true, true, true, true),
      WithCosts("edge", base, true, false, false, false),
      WithCosts("NID", base, false, true, false, false),
      WithCosts("plane", base, false, false, true, false),
      WithCosts("geometry", base, false, false, false, true),
      WithCosts("edge+NID", base, true, true, false, false),
      WithCosts("edge+plane", base, true, false, true, false),
      WithCosts("NID+plane", base, false, true, true, false),
      WithCosts("edge+NID+plane (the paper)", base, true, true, true, false),
  };
  Variant paper{"paper forms", base};
  paper.options.costs = CostOptions::Paper();
  study.variants.push_back(paper);
  for (const auto& [label, k] : {std::pair{"k_edge", &CostOptions::k_edge},
                                 std::pair{"k_nid", &CostOptions::k_nid},
                                 std::pair{"k_plane", &CostOptions::k_plane},
                                 std::pair{"k_geometry", &CostOptions::k_geometry}}) {
    study.variants.push_back(WithWeight(std::string(label) + " /5", base, k, 0.2));
    study.variants.push_back(WithWeight(std::string(label) + " x5", base, k, 5.0));
  }
  return study;
}

Study OptimiserStudy(const ExperimentInput& input) {
  const CalibrationOptions base = BaseOptions(input);
  Study study{"ablation_optimiser",
              "Ablation: the optimiser",
              "The paper's downhill simplex (Nelder-Mead, eq. 12) against NLopt's Sbplx and "
              "BOBYQA in every stage of the calibrator, and a global first stage (DIRECT-L over "
              "the search bounds at the coarsest level) before the default local search.",
              base,
              {}};
  for (const auto& [label, algorithm] :
       {std::pair{"Nelder-Mead", "LN_NELDERMEAD"}, std::pair{"Sbplx", "LN_SBPLX"},
        std::pair{"BOBYQA", "LN_BOBYQA"}}) {
    Variant variant{label, base};
    variant.options.minimizer.algorithm = algorithm;
    study.variants.push_back(variant);
  }
  Variant global{"DIRECT-L + Nelder-Mead", base};
  global.global_evaluations = input.size == ExperimentSize::kQuick ? 30 : 400;
  study.variants.push_back(global);
  return study;
}

Study RendererStudy(const ExperimentInput& input) {
  const CalibrationOptions base = BaseOptions(input);
  Study study{"ablation_renderer",
              "Ablation: the renderer",
              "The road map rendered for every evaluation by the z-buffered splat (the default), "
              "with each pixel's intensity blended from the discs of its surface or taken from "
              "the disc whose centre is nearest, or by Embree ray casting of its surface discs "
              "(the reference, slower).",
              base,
              {}};
  const auto splat_name = [](bool blend) {
    return blend ? std::string("blended splat") : std::string("nearest-centre splat");
  };
  study.variants.push_back(Variant{splat_name(base.splat.blend) + " (as configured)", base});
  Variant other_splat{splat_name(!base.splat.blend), base};
  other_splat.options.splat.blend = !base.splat.blend;
  study.variants.push_back(other_splat);
  Variant ray_cast{"ray cast", base};
  ray_cast.options.ray_cast = true;
  study.variants.push_back(ray_cast);
  return study;
}

Study ImagesStudy(const ExperimentInput& input) {
  CalibrationOptions base = BaseOptions(input);
  const int most = input.size == ExperimentSize::kQuick ? 2 : 5;
  base.selection.choice.count = most;
  Study study{"ablation_images",
              "Ablation: number, spacing and choice of images",
              "The first k informative images (utility order), the paper's choice of the K "
              "highest utilities without spacing (often neighbouring frames of one stretch of "
              "road), and K images chosen at random (the paper's last row of Fig. 8).",
              base,
              {}};
  for (int k = 1; k <= most; ++k) {
    Variant variant{fmt::format("{} spaced", k), base};
    variant.first_images = k;
    study.variants.push_back(variant);
  }
  Variant unspaced{fmt::format("{} unspaced", most), base};
  unspaced.options.selection.choice.min_spacing_s = 0.0;
  unspaced.options.selection.choice.min_spacing_m = 0.0;
  unspaced.own_problem = true;
  study.variants.push_back(unspaced);
  Variant random{fmt::format("{} random", most), base};
  random.options.selection.choice.random = true;
  random.own_problem = true;
  study.variants.push_back(random);
  return study;
}

}  // namespace

ExperimentOutput RunCostAblation(const ExperimentInput& input) {
  return RunStudy(input, CostStudy(input));
}
std::vector<std::string> CostAblationVariants(const ExperimentInput& input) {
  return VariantNames(CostStudy(input));
}

ExperimentOutput RunOptimiserAblation(const ExperimentInput& input) {
  return RunStudy(input, OptimiserStudy(input));
}
std::vector<std::string> OptimiserAblationVariants(const ExperimentInput& input) {
  return VariantNames(OptimiserStudy(input));
}

ExperimentOutput RunRendererAblation(const ExperimentInput& input) {
  return RunStudy(input, RendererStudy(input));
}
std::vector<std::string> RendererAblationVariants(const ExperimentInput& input) {
  return VariantNames(RendererStudy(input));
}

ExperimentOutput RunImagesAblation(const ExperimentInput& input) {
  return RunStudy(input, ImagesStudy(input));
}
std::vector<std::string> ImagesAblationVariants(const ExperimentInput& input) {
  return VariantNames(ImagesStudy(input));
}

}  // namespace roadcalib::experiments
