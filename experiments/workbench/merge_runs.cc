#include "experiments/workbench/merge_runs.h"

#include <fmt/core.h>

#include <chrono>
#include <map>

#include "calib/io/input_error.h"
#include "experiments/workbench/run_table.h"

namespace roadcalib::experiments {
namespace {

constexpr const char* kRunsSuffix = "_runs.csv";

struct Part {
  std::filesystem::path folder;
  std::filesystem::path runs_csv;
  std::string prefix;  // the experiment's file prefix, e.g. "ablation_costs"
  std::vector<RunGroup> groups;
};

Part ReadPart(const std::filesystem::path& folder) {
  if (!std::filesystem::is_directory(folder)) throw InputError(folder, "is not a folder");
  Part part{folder, {}, {}, {}};
  std::vector<std::filesystem::path> found;
  for (const auto& entry : std::filesystem::directory_iterator(folder)) {
    const std::string name = entry.path().filename().string();
    const std::size_t suffix = std::string(kRunsSuffix).size();
    if (name.size() > suffix && name.compare(name.size() - suffix, suffix, kRunsSuffix) == 0) {
      found.push_back(entry.path());
    }
  }
  if (found.size() != 1) {
    throw InputError(folder, fmt::format("holds {} files named PREFIX{}; an experiment's output "
                                         "folder holds one",
                                         found.size(), kRunsSuffix));
  }
  part.runs_csv = found[0];
  const std::string name = part.runs_csv.filename().string();
  part.prefix = name.substr(0, name.size() - std::string(kRunsSuffix).size());
  part.groups = ReadRunsCsv(part.runs_csv);
  return part;
}

// The parts' runs must have started from the same offset per seed (UniformOffsets' seeded
// draws), or, group by group, from those offsets scaled by one factor (the basin's sizes:
// OffsetsOfSize's seeded directions), else their errors do not compare run by run; and a group
// may be in one part only.
void CheckComparable(const std::vector<Part>& parts) {
  struct Start {
    Vector6d offset;  // of the first group that ran this seed
    std::filesystem::path file;
  };
  std::map<std::uint64_t, Start> starts;
  std::map<std::string, std::filesystem::path> labels;
  for (const Part& part : parts) {
    for (const RunGroup& group : part.groups) {
      const auto [label, fresh] = labels.emplace(group.label, part.runs_csv);
      if (!fresh) {
        throw InputError(part.runs_csv, "group '" + group.label + "' is also in " +
                                            label->second.string() + "; merge it once");
      }
      // The group's factor, from its first run of a seed seen before.
      double scale = 0.0;
      for (const RunRecord& run : group.runs) {
        const auto start = starts.find(run.seed);
        if (start != starts.end() && start->second.offset.norm() > 0.0) {
          scale = run.offset.norm() / start->second.offset.norm();
          break;
        }
      }
      for (const RunRecord& run : group.runs) {
        const auto [start, first] = starts.emplace(run.seed, Start{run.offset, part.runs_csv});
        // The CSV's 9 significant digits of the same offset read back to within 1e-9 of each
        // other; a scaled one to within that times the factor.
        if (!first && (scale * start->second.offset - run.offset).cwiseAbs().maxCoeff() > 1e-8) {
          throw InputError(part.runs_csv,
                           fmt::format("group '{}': the run of seed {} started from another "
                                       "offset than {}'s (nor from it scaled as the group's "
                                       "other runs are); the parts did not start from the same "
                                       "offsets and do not compare run by run",
                                       group.label, run.seed, start->second.file.string()));
        }
      }
    }
  }
}

}  // namespace

ExperimentOutput MergeRuns(const std::vector<std::filesystem::path>& folders,
                           const std::filesystem::path& out,
                           const std::filesystem::path& page_folder) {
  const auto begin = std::chrono::steady_clock::now();
  if (folders.size() < 2) {
    throw std::invalid_argument("merging needs at least two experiment output folders");
  }
  std::vector<Part> parts;
  for (const std::filesystem::path& folder : folders) parts.push_back(ReadPart(folder));
  CheckComparable(parts);

  std::string prefix = parts[0].prefix;
  std::vector<RunGroup> groups;
  for (const Part& part : parts) {
    if (part.prefix != prefix) prefix = "merged";
    groups.insert(groups.end(), part.groups.begin(), part.groups.end());
  }

  ExperimentOutput output;
  const SuccessCriterion success;
  output.csv = WriteRunCsvs(groups, success, out, prefix);
  const std::string title =
      prefix == "merged" ? fmt::format("Runs merged from {} parts", parts.size())
                         : fmt::format("{}: runs merged from {} parts", prefix, parts.size());
  output.png = WriteErrorBoxPlots(groups, GroupAxisName(prefix), title, out, prefix);
  // Groups that differ by their offsets' size (the basin's) also get the basin's curve.
  const auto sizes = GroupOffsetSizes(groups);
  ExperimentPage page(
      title, fmt::format("The groups of these experiment output folders, in this order, from the "
                         "same seeded {}; each part's page says its drive, reference and size.",
                         sizes ? "directions, each group at its size" : "offsets"));
  std::vector<std::pair<std::string, std::string>> links;
  const std::filesystem::path absolute_out =
      std::filesystem::absolute(page_folder.empty() ? out : page_folder);
  for (const Part& part : parts) {
    std::string labels;
    for (const RunGroup& group : part.groups) labels += (labels.empty() ? "" : ", ") + group.label;
    std::filesystem::path page_file = part.folder / (part.prefix + ".html");
    if (!std::filesystem::exists(page_file)) page_file = part.runs_csv;  // only its data left
    links.emplace_back(
        fmt::format("{} ({})", part.folder.string(), labels),
        std::filesystem::absolute(page_file).lexically_relative(absolute_out).string());
  }
  page.Links(links);
  const std::vector<std::filesystem::path> box_pngs = output.png;
  if (sizes) {
    output.png.push_back(WriteSuccessRatePlot(groups, *sizes, success, out, prefix));
    AddSuccessRateSection(output.png.back(), &page);
  }
  AddRunSections(groups, success, box_pngs, GroupAxisName(prefix), output.csv, &page);
  output.html = out / (prefix + ".html");
  page.Write(output.html);
  for (const auto& row : SummaryRows(groups, success)) {
    output.summary.push_back(
        fmt::format("{}: median error {} m, {} deg, success {}", row[0], row[3], row[7], row[2]));
  }
  output.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - begin).count();
  return output;
}

}  // namespace roadcalib::experiments
