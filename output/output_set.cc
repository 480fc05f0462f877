#include "vic/output/output_set.h"

#include <fcntl.h>
#include <limits.h>
#include <sys/file.h>
#include <sys/stat.h>
#include <unistd.h>

#include <algorithm>
#include <atomic>
#include <cerrno>
#include <cstring>
#include <filesystem>
#include <stdexcept>

#include "vic/io/input_error.h"
#include "vic/output/interrupt.h"
#include "vic/output/write_file.h"

namespace vic::output {
namespace {

namespace fs = std::filesystem;

constexpr const char* kStagingTag = ".vic-staging.";

std::string FolderOf(const std::string& path) {
  const fs::path parent = fs::path(path).parent_path();
  return parent.empty() ? std::string(".") : parent.lexically_normal().string();
}

std::string NormalFolder(const std::string& folder) {
  std::string f = fs::path(folder).lexically_normal().string();
  while (f.size() > 1 && f.back() == '/') f.pop_back();
  return f.empty() ? std::string(".") : f;
}

std::string Errno(int e) { return std::strerror(e); }

// Why `path` cannot be an output file: "" if it is absent or a regular file.
std::string NotAnOutputFile(const std::string& path) {
  struct stat st;
  if (::lstat(path.c_str(), &st) != 0) return errno == ENOENT ? "" : Errno(errno);
  const char* what = nullptr;
  switch (st.st_mode & S_IFMT) {
    case S_IFREG:
      return "";
    case S_IFDIR:
      return "is a folder; an output file cannot replace it";
    case S_IFLNK:
      what = "a symbolic link";
      break;
    case S_IFCHR:
    case S_IFBLK:
      what = "a device";
      break;
    case S_IFIFO:
      what = "a FIFO";
      break;
    case S_IFSOCK:
      what = "a socket";
      break;
    default:
      what = "of an unknown kind";
      break;
  }
  return std::string("is ") + what +
         ", not a regular file; an output must be a regular file or absent, and this one is "
         "left as it is";
}

// Does `folder` hold only entries named in `names`? (A staging folder in it
// is a live run's: the ended ones are gone by then.)
bool OnlyFilesNamed(const std::string& folder, const std::vector<std::string>& names) {
  std::error_code ec;
  for (fs::directory_iterator it(folder, ec), end; it != end; it.increment(ec)) {
    if (ec) return false;
    const std::string n = it->path().filename().string();
    if (std::find(names.begin(), names.end(), n) == names.end()) return false;
  }
  return !ec;
}

// Is the working directory `folder` or inside it? (Exchanging it would
// leave this process, or the shell that started it, in a deleted folder.)
bool HoldsWorkingDirectory(const fs::path& folder) {
  std::error_code ec;
  const fs::path cwd = fs::current_path(ec);
  const fs::path f = fs::weakly_canonical(folder, ec);
  if (ec) return true;
  auto c = cwd.begin();
  for (auto i = f.begin(); i != f.end(); ++i, ++c) {
    if (i->empty()) continue;
    if (c == cwd.end() || *c != *i) return false;
  }
  return true;
}

std::string NameOf(const std::string& path) { return fs::path(path).filename().string(); }

// Opens and locks the folder `path` (blocking while a cleaner holds it);
// -1 if it is gone, or was removed before the lock was had.
int LockFolder(const std::string& path) {
  const int fd = ::open(path.c_str(), O_RDONLY | O_DIRECTORY | O_NOFOLLOW | O_CLOEXEC);
  if (fd < 0) return -1;
  struct stat held, named;
  if (::flock(fd, LOCK_EX) != 0 || ::fstat(fd, &held) != 0 || held.st_nlink == 0 ||
      ::lstat(path.c_str(), &named) != 0 || named.st_ino != held.st_ino ||
      named.st_dev != held.st_dev) {
    ::close(fd);
    return -1;
  }
  return fd;
}

}  // namespace

std::string OutputPrefix(const std::string& prefix, const std::string& default_name) {
  const std::string last = NameOf(prefix);
  if (!prefix.empty() && (prefix.back() == '/' || last == "." || last == "..")) {
    return (fs::path(prefix) / default_name).string();
  }
  return prefix;
}

std::string OutputFolder(const std::string& path) { return FolderOf(path); }

std::vector<std::string> OutputSet::RemoveStale(const std::string& folder_in) {
  std::vector<std::string> removed;
  const std::string folder = NormalFolder(folder_in);
  std::vector<fs::path> places = {fs::path(folder)};
  const fs::path parent = fs::absolute(folder).lexically_normal().parent_path();
  if (!parent.empty()) places.push_back(parent);
  for (const fs::path& place : places) {
    std::error_code ec;
    std::vector<fs::path> entries;
    for (fs::directory_iterator it(place, ec), end; !ec && it != end; it.increment(ec)) {
      const std::string name = it->path().filename().string();
      if (name[0] == '.' && name.find(kStagingTag) != std::string::npos) {
        entries.push_back(it->path());
      }
    }
    for (const fs::path& e : entries) {
      const int fd = ::open(e.c_str(), O_RDONLY | O_DIRECTORY | O_NOFOLLOW | O_CLOEXEC);
      if (fd < 0) continue;
      // Locked: a live run's. Unlocked: its run ended; removed while held,
      // so that a run making a folder of that name meanwhile notices.
      if (::flock(fd, LOCK_EX | LOCK_NB) == 0) {
        fs::remove_all(e, ec);
        if (!ec) removed.push_back(e.string());
      }
      ::close(fd);
    }
  }
  return removed;
}

void OutputSet::CheckDestination(const std::vector<std::string>& names) const {
  std::error_code ec;
  const fs::path folder(folder_);
  const fs::file_status link = fs::symlink_status(folder, ec);
  struct stat target;
  if (fs::is_symlink(link) && ::stat(folder_.c_str(), &target) != 0) {
    throw io::InputError(folder_, option_,
                         std::string("is a symbolic link that leads nowhere (") +
                             (errno == ELOOP ? "a loop" : Errno(errno)) +
                             "); the outputs cannot go into it");
  }
  if (fs::exists(link)) {
    if (!fs::is_directory(folder, ec)) {
      throw io::InputError(folder_, option_,
                           "is a file, not a folder; the outputs cannot go into it");
    }
    if (::access(folder_.c_str(), W_OK | X_OK) != 0) {
      throw io::InputError(folder_, option_, "cannot write into this folder: " + Errno(errno));
    }
  }
  for (std::size_t i = 0; i < files_.size(); ++i) {
    if (names[i].size() > NAME_MAX) {
      throw io::InputError(files_[i].path, option_,
                           "the file name is " + std::to_string(names[i].size()) +
                               " bytes long; at most " + std::to_string(NAME_MAX) + " are allowed");
    }
    const std::string why = NotAnOutputFile(files_[i].path);
    if (!why.empty()) throw io::InputError(files_[i].path, option_, why);
    if (!overwrite_ && fs::exists(fs::symlink_status(files_[i].path, ec))) {
      throw io::FileExistsError(files_[i].path, option_);
    }
  }
}

OutputSet::OutputSet(std::vector<OutputFile> files, bool overwrite, std::string option)
    : files_(std::move(files)), overwrite_(overwrite), option_(std::move(option)) {
  if (files_.empty()) throw std::logic_error("OutputSet: no files");
  folder_ = FolderOf(files_.front().path);
  std::vector<std::string> names;
  for (const OutputFile& f : files_) {
    if (FolderOf(f.path) != folder_) {
      throw std::logic_error("OutputSet: " + f.path + " is not in " + folder_);
    }
    const std::string name = NameOf(f.path);
    if (name.empty() || name == "." || name == "..") {
      throw io::InputError(f.path, option_, "expected a file name, not a folder");
    }
    names.push_back(name);
  }
  RemoveStale(folder_);
  CheckDestination(names);

  std::error_code ec;
  static std::atomic<unsigned> counter{0};
  const std::string tag = std::string(kStagingTag) + std::to_string(::getpid()) + ".";
  fs::path abs = fs::absolute(folder_).lexically_normal();
  if (abs.filename().empty()) abs = abs.parent_path();  // "dir/" normalises to "dir/"
  folder_existed_ = fs::exists(fs::symlink_status(folder_, ec));
  // A folder of its own is staged beside it: one that is new, or holds
  // nothing but files of this set (a rerun) and no one works inside it.
  whole_folder_ =
      !folder_existed_ || (fs::is_directory(fs::symlink_status(folder_, ec)) &&
                           OnlyFilesNamed(folder_, names) && !HoldsWorkingDirectory(abs));
  if (whole_folder_) {
    const fs::path parent = abs.parent_path();
    // The missing folders above the destination, outermost first.
    std::vector<std::string> missing;
    for (fs::path p = parent; !p.empty() && !fs::exists(p, ec); p = p.parent_path()) {
      missing.insert(missing.begin(), p.string());
      if (p == p.parent_path()) break;
    }
    // The folder's name, shortened to keep the staging name within NAME_MAX.
    const std::string head = "." + abs.filename().string().substr(0, 160) + tag;
    if (MakeStaging((parent / (head + std::to_string(counter++))).string(), missing)) return;
    const std::string why = Errno(errno);
    if (!folder_existed_) {
      throw io::InputError(folder_, option_, "cannot create the output folder: " + why);
    }
    whole_folder_ = false;  // a folder in a read-only parent: stage inside it
  }
  if (!MakeStaging((fs::path(folder_) / (tag + std::to_string(counter++))).string(), {})) {
    throw io::InputError(folder_, option_, "cannot create files in this folder: " + Errno(errno));
  }
}

bool OutputSet::MakeStaging(const std::string& path, const std::vector<std::string>& missing) {
  // Registered before anything is made: a signal from here on removes
  // whatever of it exists (interrupt.h).
  interrupt_slot_ = RegisterStaging(path, missing);
  int error = 0;
  for (const std::string& p : missing) {
    if (::mkdir(p.c_str(), 0777) != 0 && errno != EEXIST) {
      error = errno;
      break;
    }
    created_.push_back(p);
  }
  if (error == 0 && ::mkdir(path.c_str(), 0777) != 0) error = errno;
  if (error == 0) {
    lock_fd_ = LockFolder(path);
    if (lock_fd_ < 0) error = EAGAIN;  // a cleaner removed it before it was locked
  }
  StagingCreated(interrupt_slot_);  // a signal meanwhile ends the run here
  if (error == 0) {
    staging_ = path;
    return true;
  }
  RemoveCreated();
  UnregisterStaging(interrupt_slot_);
  interrupt_slot_ = -1;
  errno = error;
  return false;
}

void OutputSet::RemoveCreated() {
  std::error_code ec;
  // Innermost first; a folder that is no longer empty stays.
  for (auto it = created_.rbegin(); it != created_.rend(); ++it) fs::remove(*it, ec);
  created_.clear();
}

void OutputSet::Unlock() {
  if (lock_fd_ >= 0) ::close(lock_fd_);
  lock_fd_ = -1;
}

OutputSet::~OutputSet() {
  std::error_code ec;
  if (!committed_ && !staging_.empty()) fs::remove_all(staging_, ec);
  if (!committed_) RemoveCreated();
  Unlock();
  // After the removal: a signal meanwhile removes the rest.
  UnregisterStaging(interrupt_slot_);
}

std::string OutputSet::Staged(const std::string& path) const {
  if (FolderOf(path) != folder_) {
    throw std::logic_error("OutputSet: " + path + " is not in " + folder_);
  }
  return (fs::path(staging_) / fs::path(path).filename()).string();
}

void OutputSet::Write(const std::string& path, const std::string& contents) const {
  WriteFile(Staged(path), contents, true);
}

void OutputSet::Write(const std::string& path,
                      const std::function<void(std::ostream&)>& write) const {
  WriteFile(Staged(path), write, true);
}

void OutputSet::RemoveOnCommit(const std::string& path) {
  if (FolderOf(path) != folder_) {
    throw std::logic_error("OutputSet: " + path + " is not in " + folder_);
  }
  remove_on_commit_.push_back(NameOf(path));
}

std::vector<std::string> OutputSet::Commit() {
  if (committed_) throw std::logic_error("OutputSet: committed twice");
  // Whatever a writer left in the staging folder besides the declared files
  // (a plot script) is not part of the set.
  std::error_code ec;
  std::vector<std::string> staged;
  for (const fs::directory_entry& e : fs::directory_iterator(staging_, ec)) {
    const std::string name = e.path().filename().string();
    const bool declared = std::any_of(files_.begin(), files_.end(),
                                      [&](const OutputFile& f) { return NameOf(f.path) == name; });
    if (declared) staged.push_back(name);
    if (!declared) fs::remove_all(e.path(), ec);
  }
  // A signal from here on waits until the files are in place (or the
  // commit failed, and the staging folder is removed as in a failed run).
  BeginCommit(interrupt_slot_);
  std::vector<std::string> placed;
  try {
    placed = whole_folder_ ? CommitWholeFolder(staged) : CommitFileByFile(staged);
  } catch (...) {
    EndCommit(interrupt_slot_, false);
    throw;
  }
  committed_ = true;
  EndCommit(interrupt_slot_, true);
  interrupt_slot_ = -1;
  Unlock();
  return placed;
}

std::vector<std::string> OutputSet::CommitWholeFolder(const std::vector<std::string>& staged) {
  std::vector<std::string> placed;
  for (const OutputFile& f : files_) {
    if (std::find(staged.begin(), staged.end(), NameOf(f.path)) != staged.end()) {
      placed.push_back(f.path);
    }
  }
  if (!folder_existed_) {
    if (::renameat2(AT_FDCWD, staging_.c_str(), AT_FDCWD, folder_.c_str(), RENAME_NOREPLACE) == 0) {
      return placed;
    }
    if (errno == EEXIST) {
      throw io::InputError(folder_, option_,
                           "another run created this folder while this one worked; nothing was "
                           "written, and its files are left as they are");
    }
    throw io::InputError(folder_, option_, "cannot create the output folder: " + Errno(errno));
  }
  std::vector<std::string> names;
  if (overwrite_) {
    for (const OutputFile& f : files_) names.push_back(NameOf(f.path));
  }
  if (!OnlyFilesNamed(folder_, names)) {
    throw io::InputError(folder_, option_,
                         "files appeared in this folder while this run worked (another run?); "
                         "nothing was written, and they are left as they are");
  }
  if (::renameat2(AT_FDCWD, staging_.c_str(), AT_FDCWD, folder_.c_str(), RENAME_EXCHANGE) != 0) {
    throw io::InputError(folder_, option_, "cannot replace the output folder: " + Errno(errno));
  }
  // One step from the old set to the new; the old one is now at the staging
  // path (unlocked: the next run removes it if this process dies here).
  std::error_code ec;
  fs::remove_all(staging_, ec);
  return placed;
}

std::vector<std::string> OutputSet::CommitFileByFile(const std::vector<std::string>& staged) {
  const fs::path staging(staging_), folder(folder_);
  // The order of the moves: declared order, the seals last.
  std::vector<const OutputFile*> order;
  for (const OutputFile& f : files_) {
    if (!f.seal) order.push_back(&f);
  }
  for (const OutputFile& f : files_) {
    if (f.seal) order.push_back(&f);
  }
  std::error_code ec;
  if (overwrite_) {
    // Old seals first, and what the new set no longer has (files declared
    // but not written this time, and those named by RemoveOnCommit).
    std::vector<std::string> remove = remove_on_commit_;
    for (const OutputFile* f : order) {
      const bool is_staged =
          std::find(staged.begin(), staged.end(), NameOf(f->path)) != staged.end();
      if (f->seal || !is_staged) remove.push_back(NameOf(f->path));
    }
    for (const std::string& r : remove) fs::remove(folder / r, ec);
  }
  std::vector<std::string> placed;
  for (const OutputFile* f : order) {
    const std::string name = NameOf(f->path);
    if (std::find(staged.begin(), staged.end(), name) == staged.end()) continue;
    const fs::path from = staging / name, to = folder / name;
    // Without overwrite, link() refuses an existing target: a file that
    // another run placed meanwhile survives, and this run's are withdrawn.
    const int rc =
        overwrite_ ? ::rename(from.c_str(), to.c_str()) : ::link(from.c_str(), to.c_str());
    if (rc != 0) {
      const int e = errno;
      if (!overwrite_) {
        for (const std::string& p : placed) fs::remove(p, ec);
      }
      if (e == EEXIST) {
        throw io::FileExistsError(to.string(), option_,
                                  "file exists (another run wrote it meanwhile)");
      }
      throw io::InputError(to.string(), option_, "cannot place the file: " + Errno(e));
    }
    placed.push_back(to.string());
  }
  fs::remove_all(staging_, ec);
  // The declared paths, in declaration order.
  std::vector<std::string> out;
  for (const OutputFile& f : files_) {
    if (std::find(staged.begin(), staged.end(), NameOf(f.path)) != staged.end()) {
      out.push_back(f.path);
    }
  }
  return out;
}

}  // namespace vic::output
