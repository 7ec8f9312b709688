// The one way roadcalib writes an output folder (docs/output-rule.md): never destroy a user's
// files.
//
// - A folder roadcalib writes carries a marker file of its own, DIR/.roadcalib-output, naming
//   the commands that wrote there and every file they wrote. roadcalib replaces or removes only
//   files that marker lists (the files a command names), never a folder as a whole.
// - An --out that is (or contains, or lies inside) an input drive is refused; one that holds a
//   drive, or holds files and no marker, is refused unless --overwrite (and then only files
//   roadcalib writes by name are replaced: nothing is removed).
// - The folder is created, written to (a probe file) and locked before any work, so an
//   unwritable --out or a second run into the same folder fails at once.
// - Every output is staged under a per-run name, DIR/.roadcalib-partial-<pid>-<random>/, and
//   moved into place file by file only when complete (Commit).
//
// Refusals and failures are InputError (exit status 2), naming the folder and why.
#pragma once

#include <filesystem>
#include <map>
#include <set>
#include <string>
#include <vector>

namespace roadcalib {

inline constexpr const char* kOutputMarkerName = ".roadcalib-output";
inline constexpr const char* kOutputLockName = ".roadcalib-lock";
inline constexpr const char* kStagingPrefix = ".roadcalib-partial-";

struct OutputFolderOptions {
  std::string command;  // the command that writes, recorded in the marker ("qa", "calibrate")
  bool overwrite = false;  // --overwrite: write into a drive folder or a folder without marker
  // Input folders (drives, experiment parts) the output must not be, contain or lie inside;
  // enforced even with --overwrite. Paths that do not exist are skipped (their loading fails).
  std::vector<std::filesystem::path> inputs;
};

// What makes a folder a drive: "drive.yaml" (native), "velodyne_points/" (KITTI raw), ...;
// empty when it holds none of them.
std::string DriveFolderSign(const std::filesystem::path& folder);

// FILE.partial-<pid>-<random>: a per-process temporary name beside FILE.
std::filesystem::path TemporaryName(const std::filesystem::path& file);

// An output folder opened for one run: checked, created, probed, locked and marked by the
// constructor; the lock is held until destruction. When the run commits nothing (it failed),
// the destructor takes back what the constructor made: its staging folder, the marker when it
// wrote the first one, the folder when it created it.
class OutputFolder {
 public:
  OutputFolder(std::filesystem::path dir, OutputFolderOptions options);
  ~OutputFolder();
  OutputFolder(const OutputFolder&) = delete;
  OutputFolder& operator=(const OutputFolder&) = delete;

  const std::filesystem::path& dir() const { return dir_; }
  const std::string& command() const { return options_.command; }

  // This run's staging folder inside dir(), created on first use (and again after a Commit).
  // Write the outputs there, with the layout they will have in dir().
  std::filesystem::path Stage();

  // Moves every file staged since the last commit into dir() (replacing files of the same name),
  // those named in `last` after the others (their old versions removed first, so a page never
  // links half-replaced files), then removes the files that an earlier commit of `group` listed
  // and this one did not write, and records the files under `group` in the marker. Returns the
  // files' paths in dir().
  std::vector<std::filesystem::path> Commit(const std::string& group,
                                            const std::vector<std::string>& last = {});
  // The same for the files of several groups staged together, so that a run killed before its
  // commit leaves every earlier file of all of them as it was: a staged file whose first path
  // component is a key of `groups_by_top` belongs to that group, any other to `group`.
  std::vector<std::filesystem::path> Commit(const std::string& group, const std::vector<std::string>& last,
                                            const std::map<std::string, std::string>& groups_by_top);

  // Removes the files the marker lists under `group` (an earlier run's output this run supersedes
  // without replacing, e.g. a failure record after a success).
  void Forget(const std::string& group);

  // The files the marker lists under `group`, relative to dir().
  std::set<std::string> Files(const std::string& group) const;

 private:
  struct Marker {
    std::set<std::string> commands;
    std::map<std::string, std::set<std::string>> files;  // group -> relative paths
  };
  void Release();
  void CheckBeforeWriting() const;
  void Create();
  void Probe() const;
  void Lock();
  void WriteMarker() const;
  void RemoveListed(const std::set<std::string>& files) const;
  void RemoveStaleStaging() const;

  std::filesystem::path dir_;
  OutputFolderOptions options_;
  std::filesystem::path created_top_;  // the highest folder the constructor created, or empty
  bool marker_created_ = false;
  bool committed_ = false;
  int lock_fd_ = -1;
  std::filesystem::path staging_;
  Marker marker_;
};

}  // namespace roadcalib
