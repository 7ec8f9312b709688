#include "calib/io/output_folder.h"

#include <fcntl.h>
#include <sys/file.h>
#include <sys/stat.h>
#include <unistd.h>

#include <algorithm>
#include <atomic>
#include <cerrno>
#include <chrono>
#include <cstring>
#include <fstream>
#include <random>
#include <sstream>

#include "calib/io/input_error.h"

namespace roadcalib {
namespace {

namespace fs = std::filesystem;

constexpr const char* kMarkerVersionLine = "roadcalib-output 1";
constexpr const char* kStagingMarkerName = ".roadcalib-staging";
constexpr const char* kProbePrefix = ".roadcalib-probe-";
// Another run's staging folder is removed only when it is this old (its run died: a live run
// holds the lock, and a run never takes a day between staging and commit).
constexpr std::chrono::hours kStaleStagingAge{24};

// <pid>-<8 hex digits>, different for every call in a process and across processes.
std::string UniqueSuffix() {
  static std::atomic<std::uint64_t> counter{0};
  static const std::uint64_t seed = [] {
    std::random_device device;
    return (static_cast<std::uint64_t>(device()) << 32) ^ device();
  }();
  std::uint64_t x = seed + 0x9E3779B97F4A7C15ULL * (counter.fetch_add(1) + 1);
  x = (x ^ (x >> 30)) * 0xBF58476D1CE4E5B9ULL;
  x = (x ^ (x >> 27)) * 0x94D049BB133111EBULL;
  x ^= x >> 31;
  char hex[9];
  std::snprintf(hex, sizeof(hex), "%08x", static_cast<unsigned>(x & 0xFFFFFFFFu));
  return std::to_string(::getpid()) + "-" + hex;
}

std::string ErrnoText() { return std::strerror(errno); }

// Whether `inner` is `outer` or lies inside it (both canonical).
bool IsWithin(const fs::path& inner, const fs::path& outer) {
  auto i = inner.begin();
  for (auto o = outer.begin(); o != outer.end(); ++o, ++i) {
    if (o->empty() && std::next(o) == outer.end()) break;  // a trailing separator
    if (i == inner.end() || *i != *o) return false;
  }
  return true;
}

fs::path Canonical(const fs::path& path) {
  std::error_code ignored;
  fs::path canonical = fs::weakly_canonical(fs::absolute(path), ignored);
  if (canonical.empty()) canonical = fs::absolute(path).lexically_normal();
  return canonical;
}

bool IsRegularFile(const fs::path& path) {
  std::error_code ignored;
  return fs::is_regular_file(fs::symlink_status(path, ignored));
}

bool IsDirectory(const fs::path& path) {
  std::error_code ignored;
  return fs::is_directory(path, ignored);
}

bool Exists(const fs::path& path) {
  std::error_code ignored;
  return fs::exists(fs::symlink_status(path, ignored));
}

// A relative path the marker may list: no root, no "..", not the marker or lock themselves.
bool IsListable(const std::string& relative) {
  const fs::path path(relative);
  if (relative.empty() || path.is_absolute() || path.has_root_name()) return false;
  for (const fs::path& part : path) {
    if (part == ".." || part == ".") return false;
  }
  return relative != kOutputMarkerName && relative != kOutputLockName;
}

struct ParsedMarker {
  bool valid = false;
  std::set<std::string> commands;
  std::map<std::string, std::set<std::string>> files;
};

ParsedMarker ReadMarker(const fs::path& file) {
  ParsedMarker marker;
  if (!IsRegularFile(file)) return marker;
  std::ifstream in(file);
  std::string line;
  while (std::getline(in, line)) {
    if (line.empty() || line[0] == '#') continue;
    if (!marker.valid) {
      if (line != kMarkerVersionLine) return ParsedMarker{};
      marker.valid = true;
      continue;
    }
    std::istringstream words(line);
    std::string kind;
    words >> kind;
    if (kind == "command") {
      std::string name;
      if (words >> name) marker.commands.insert(name);
    } else if (kind == "file") {
      std::string group, path;
      words >> group;
      std::getline(words >> std::ws, path);
      if (!group.empty() && IsListable(path)) marker.files[group].insert(path);
    }
  }
  return marker;
}

void WriteTextAtomically(const fs::path& file, const std::string& text) {
  const fs::path partial = TemporaryName(file);
  {
    std::ofstream out(partial, std::ios::trunc);
    out << text;
    out.close();
    if (!out) {
      std::error_code ignored;
      fs::remove(partial, ignored);
      throw InputError(file, "could not be written");
    }
  }
  std::error_code error;
  fs::rename(partial, file, error);
  if (error) {
    fs::remove(partial, error);
    throw InputError(file, "could not be written (" + error.message() + ")");
  }
}

}  // namespace

std::string DriveFolderSign(const fs::path& folder) {
  if (IsRegularFile(folder / "drive.yaml")) return "drive.yaml, a roadcalib drive";
  for (const char* kitti_raw : {"velodyne_points", "oxts", "image_00", "image_01", "image_02", "image_03"}) {
    if (IsDirectory(folder / kitti_raw)) return std::string(kitti_raw) + "/, a KITTI raw drive";
  }
  if (IsRegularFile(folder / "calib.txt") && IsRegularFile(folder / "times.txt")) {
    return "calib.txt and times.txt, a KITTI odometry sequence";
  }
  if (IsDirectory(folder / "velodyne") && IsDirectory(folder / "image_0")) {
    return "velodyne/ and image_0/, a KITTI odometry sequence";
  }
  if (IsDirectory(folder / "sequences")) return "sequences/, a KITTI odometry dataset";
  return "";
}

fs::path TemporaryName(const fs::path& file) {
  fs::path partial = file;
  partial += ".partial-" + UniqueSuffix();
  return partial;
}

OutputFolder::OutputFolder(fs::path dir, OutputFolderOptions options)
    : dir_(std::move(dir)), options_(std::move(options)) {
  if (dir_.empty()) throw std::invalid_argument("no output folder given");
  dir_ = dir_.lexically_normal();
  if (!dir_.has_filename() && dir_.has_parent_path() && dir_ != dir_.root_path()) {
    dir_ = dir_.parent_path();  // "out/" -> "out"
  }
  if (options_.command.empty() || options_.command.find_first_of(" \t\n") != std::string::npos) {
    throw std::invalid_argument("OutputFolder: the command must be one word");
  }
  CheckBeforeWriting();
  Create();
  try {
    Probe();
    Lock();
    // Checked again under the lock: another run may have written there meanwhile.
    CheckBeforeWriting();
    const ParsedMarker marker = ReadMarker(dir_ / kOutputMarkerName);
    if (marker.valid) {
      marker_.commands = marker.commands;
      marker_.files = marker.files;
    } else {
      marker_.commands = {options_.command};
      WriteMarker();
      marker_created_ = true;
    }
    RemoveStaleStaging();
  } catch (...) {
    Release();  // the lock, and the folder it created
    throw;
  }
}

OutputFolder::~OutputFolder() { Release(); }

void OutputFolder::Release() {
  std::error_code ignored;
  if (!staging_.empty()) {
    fs::remove_all(staging_, ignored);  // this run's own staging folder
    staging_.clear();
  }
  if (!committed_ && marker_created_) {
    fs::remove(dir_ / kOutputMarkerName, ignored);
    marker_created_ = false;
  }
  if (lock_fd_ >= 0) {
    ::unlink((dir_ / kOutputLockName).c_str());  // while still holding it: see Lock()
    ::close(lock_fd_);
    lock_fd_ = -1;
  }
  if (!committed_ && !created_top_.empty()) {
    // Only the folders it created, and only when they are empty.
    for (fs::path p = fs::absolute(dir_);; p = p.parent_path()) {
      if (!fs::remove(p, ignored)) break;
      if (p == created_top_ || p == p.parent_path()) break;
    }
    created_top_.clear();
  }
}

void OutputFolder::CheckBeforeWriting() const {
  const fs::path canonical = Canonical(dir_);
  for (const fs::path& input : options_.inputs) {
    if (input.empty() || !Exists(input)) continue;
    const fs::path canonical_input = Canonical(input);
    if (canonical == canonical_input) {
      throw InputError(dir_, "is the input drive " + input.string() +
                                 ": roadcalib never writes into its input; choose another folder");
    }
    if (IsWithin(canonical_input, canonical)) {
      throw InputError(dir_, "contains the input " + input.string() +
                                 ": roadcalib never writes into a folder that holds its input; choose another folder");
    }
    if (IsWithin(canonical, canonical_input)) {
      throw InputError(dir_, "lies inside the input " + input.string() +
                                 ": roadcalib never writes into its input; choose another folder");
    }
  }
  std::error_code error;
  const fs::file_status status = fs::status(dir_, error);
  if (!fs::exists(status)) return;
  if (!fs::is_directory(status)) throw InputError(dir_, "exists and is not a folder");
  const std::string sign = DriveFolderSign(dir_);
  if (!sign.empty() && !options_.overwrite) {
    throw InputError(dir_, "holds a drive (" + sign +
                               "): roadcalib does not write into a drive folder; choose another "
                               "folder, or add --overwrite to write into it anyway");
  }
  if (options_.overwrite || ReadMarker(dir_ / kOutputMarkerName).valid) return;
  std::string example;  // one of the files, to name in the message (another than a bad marker)
  for (const auto& entry : fs::directory_iterator(dir_, error)) {
    const std::string name = entry.path().filename().string();
    if (name == kOutputLockName || name.rfind(kProbePrefix, 0) == 0) continue;
    if (example.empty() || example == kOutputMarkerName) example = name;
  }
  if (!example.empty()) {
    throw InputError(dir_, "holds files roadcalib did not write (" + example + ", and no valid " +
                               kOutputMarkerName +
                               " marker): choose a new or empty folder, or add --overwrite to "
                               "write beside them (nothing there is removed)");
  }
}

void OutputFolder::Create() {
  if (IsDirectory(dir_)) return;
  fs::path top;
  for (fs::path p = fs::absolute(dir_); !p.empty() && !Exists(p); p = p.parent_path()) {
    top = p;
    if (p == p.parent_path()) break;
  }
  std::error_code error;
  fs::create_directories(dir_, error);
  if (error || !IsDirectory(dir_)) {
    throw InputError(dir_, "cannot be created (" +
                               (error ? error.message() : std::string("not a folder")) + ")");
  }
  created_top_ = top;
}

void OutputFolder::Probe() const {
  const fs::path probe = dir_ / (kProbePrefix + UniqueSuffix());
  const int fd = ::open(probe.c_str(), O_WRONLY | O_CREAT | O_EXCL | O_CLOEXEC, 0644);
  if (fd < 0) throw InputError(dir_, "cannot be written (" + ErrnoText() + ")");
  const char text[] = "roadcalib checks that it can write here\n";
  const bool written = ::write(fd, text, sizeof(text) - 1) == static_cast<ssize_t>(sizeof(text) - 1);
  const std::string why = written ? "" : ErrnoText();
  const bool closed = ::close(fd) == 0;
  ::unlink(probe.c_str());
  if (!written || !closed) {
    throw InputError(dir_, "cannot be written (" + (why.empty() ? ErrnoText() : why) + ")");
  }
}

// flock on DIR/.roadcalib-lock. The holder unlinks the file before it lets go, so a run that
// opened the old file and got its lock afterwards sees that the path names another file (or
// none) and tries again on the new one: two runs never hold the lock of one folder.
void OutputFolder::Lock() {
  const fs::path file = dir_ / kOutputLockName;
  for (int attempt = 0; attempt < 8; ++attempt) {
    const int fd = ::open(file.c_str(), O_RDWR | O_CREAT | O_CLOEXEC, 0644);
    if (fd < 0) throw InputError(dir_, "cannot be locked (" + ErrnoText() + ")");
    if (::flock(fd, LOCK_EX | LOCK_NB) != 0) {
      const int why = errno;
      std::string holder;
      char buffer[256] = {};
      const ssize_t n = ::pread(fd, buffer, sizeof(buffer) - 1, 0);
      if (n > 0) holder.assign(buffer, static_cast<std::size_t>(n));
      while (!holder.empty() && (holder.back() == '\n' || holder.back() == ' ')) holder.pop_back();
      ::close(fd);
      if (why == EWOULDBLOCK) {
        throw InputError(dir_, "is in use by another roadcalib run" +
                                   (holder.empty() ? std::string() : " (" + holder + ")") +
                                   ": two runs must not write one folder; wait for it to end or "
                                   "choose another folder");
      }
      throw InputError(dir_, "cannot be locked (" + std::string(std::strerror(why)) + ")");
    }
    struct stat opened {}, named {};
    if (::fstat(fd, &opened) == 0 && ::stat(file.c_str(), &named) == 0 &&
        opened.st_ino == named.st_ino && opened.st_dev == named.st_dev) {
      const std::string holder =
          "pid " + std::to_string(::getpid()) + ", roadcalib " + options_.command + "\n";
      if (::ftruncate(fd, 0) == 0) {
        [[maybe_unused]] const ssize_t n = ::pwrite(fd, holder.data(), holder.size(), 0);
      }
      lock_fd_ = fd;
      return;
    }
    ::close(fd);  // the holder before us removed it: try the new one
  }
  throw InputError(dir_, "cannot be locked (it keeps changing hands)");
}

void OutputFolder::WriteMarker() const {
  std::string text =
      "# roadcalib output folder (docs/output-rule.md). roadcalib writes into a folder only when\n"
      "# it holds this file, and replaces or removes there only the files listed below, which it\n"
      "# wrote. Removing this file makes roadcalib treat the folder as yours.\n";
  text += std::string(kMarkerVersionLine) + "\n";
  for (const std::string& command : marker_.commands) text += "command " + command + "\n";
  for (const auto& [group, files] : marker_.files) {
    for (const std::string& file : files) text += "file " + group + " " + file + "\n";
  }
  WriteTextAtomically(dir_ / kOutputMarkerName, text);
}

fs::path OutputFolder::Stage() {
  if (!staging_.empty()) return staging_;
  const fs::path staging = dir_ / (kStagingPrefix + UniqueSuffix());
  std::error_code error;
  if (!fs::create_directory(staging, error) || error) {
    throw InputError(staging, "cannot be created (" + error.message() + ")");
  }
  staging_ = staging;
  std::ofstream(staging_ / kStagingMarkerName)
      << "pid " << ::getpid() << ", roadcalib " << options_.command << "\n";
  return staging_;
}

std::vector<fs::path> OutputFolder::Commit(const std::string& group,
                                           const std::vector<std::string>& last) {
  return Commit(group, last, {});
}

std::vector<fs::path> OutputFolder::Commit(const std::string& group, const std::vector<std::string>& last,
                                           const std::map<std::string, std::string>& groups_by_top) {
  std::set<std::string> groups = {group};
  for (const auto& [top, other] : groups_by_top) groups.insert(other);
  for (const std::string& name : groups) {
    if (name.empty() || name.find_first_of(" \t\n") != std::string::npos) {
      throw std::invalid_argument("OutputFolder::Commit: a group must be one word");
    }
  }
  const fs::path staging = Stage();
  std::vector<std::string> staged;
  std::error_code error;
  for (auto it = fs::recursive_directory_iterator(staging, error);
       !error && it != fs::recursive_directory_iterator(); it.increment(error)) {
    if (!it->is_regular_file()) continue;
    const std::string relative = it->path().lexically_relative(staging).generic_string();
    if (relative == kStagingMarkerName) continue;
    if (!IsListable(relative)) {
      throw std::invalid_argument("OutputFolder: cannot commit a file named " + relative);
    }
    staged.push_back(relative);
  }
  if (error) throw InputError(staging, "cannot be read (" + error.message() + ")");
  std::sort(staged.begin(), staged.end());
  std::vector<std::string> order;
  for (const std::string& file : staged) {
    if (std::find(last.begin(), last.end(), file) == last.end()) order.push_back(file);
  }
  for (const std::string& file : last) {
    if (std::binary_search(staged.begin(), staged.end(), file)) {
      if (IsRegularFile(dir_ / file)) fs::remove(dir_ / file, error);  // no stale page meanwhile
      order.push_back(file);
    }
  }
  std::vector<fs::path> moved;
  std::map<std::string, std::set<std::string>> written;  // group -> its files staged now
  for (const std::string& name : groups) written[name];
  for (const std::string& file : staged) {
    const auto top = groups_by_top.find(fs::path(file).begin()->string());
    written[top == groups_by_top.end() ? group : top->second].insert(file);
  }
  for (const std::string& file : order) {
    const fs::path target = dir_ / file;
    fs::create_directories(target.parent_path(), error);
    if (!error) fs::rename(staging / file, target, error);
    if (error) throw InputError(target, "could not be put in place (" + error.message() + ")");
    moved.push_back(target);
  }
  // The files each group's earlier run wrote and this one did not: stale, and listed as ours.
  std::set<std::string> stale;
  for (const auto& [name, files] : written) {
    for (const std::string& file : marker_.files[name]) {
      if (!files.count(file)) stale.insert(file);
    }
  }
  RemoveListed(stale);
  for (const auto& [name, files] : written) {
    for (auto& [other, listed] : marker_.files) {
      if (other == name) continue;
      for (const std::string& file : files) listed.erase(file);  // one owner per file
    }
    marker_.files[name] = files;
  }
  for (auto it = marker_.files.begin(); it != marker_.files.end();) {
    it = it->second.empty() ? marker_.files.erase(it) : std::next(it);
  }
  marker_.commands.insert(options_.command);
  WriteMarker();
  fs::remove_all(staging_, error);
  staging_.clear();
  committed_ = true;
  return moved;
}

void OutputFolder::Forget(const std::string& group) {
  const auto it = marker_.files.find(group);
  if (it == marker_.files.end()) return;
  RemoveListed(it->second);
  marker_.files.erase(it);
  WriteMarker();
}

std::set<std::string> OutputFolder::Files(const std::string& group) const {
  const auto it = marker_.files.find(group);
  return it == marker_.files.end() ? std::set<std::string>{} : it->second;
}

void OutputFolder::RemoveListed(const std::set<std::string>& files) const {
  std::error_code ignored;
  for (const std::string& file : files) {
    if (!IsListable(file)) continue;
    const fs::path path = dir_ / file;
    if (!IsRegularFile(path)) continue;  // gone, or something else now: not ours to touch
    fs::remove(path, ignored);
    // Folders the removal left empty, up to (not including) dir_.
    for (fs::path p = path.parent_path(); p.native().size() > dir_.native().size();
         p = p.parent_path()) {
      if (!fs::is_empty(p, ignored) || !fs::remove(p, ignored)) break;
    }
  }
}

void OutputFolder::RemoveStaleStaging() const {
  std::error_code error;
  const auto now = fs::file_time_type::clock::now();
  for (const auto& entry : fs::directory_iterator(dir_, error)) {
    const std::string name = entry.path().filename().string();
    if (name.rfind(kStagingPrefix, 0) != 0 || !entry.is_directory()) continue;
    const fs::path sign = entry.path() / kStagingMarkerName;
    if (!IsRegularFile(sign)) continue;  // not one roadcalib made
    std::error_code time_error;
    const auto written = fs::last_write_time(sign, time_error);
    if (time_error || now - written < kStaleStagingAge) continue;
    std::error_code ignored;
    fs::remove_all(entry.path(), ignored);
  }
}

}  // namespace roadcalib
