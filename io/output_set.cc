#include "vic/io/output_set.h"

#include <fcntl.h>
#include <signal.h>
#include <sys/stat.h>
#include <unistd.h>

#include <algorithm>
#include <atomic>
#include <cerrno>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <stdexcept>

#include "vic/io/atomic_file.h"
#include "vic/io/input_error.h"
#include "vic/io/interrupt.h"

namespace vic::io {
namespace {

namespace fs = std::filesystem;

constexpr const char* kStagingTag = ".vic-staging.";
constexpr const char* kJournal = ".commit";

// Start time of process `pid` in clock ticks after boot (/proc/PID/stat
// field 22), or "" if there is no such process or no /proc.
std::string ProcessStartTime(long pid) {
  std::ifstream in("/proc/" + std::to_string(pid) + "/stat");
  std::string stat;
  if (!in || !std::getline(in, stat)) return "";
  // Field 2, the command name, is in parentheses and may hold spaces.
  const std::size_t close = stat.rfind(')');
  if (close == std::string::npos) return "";
  std::istringstream fields(stat.substr(close + 1));
  std::string field;
  for (int i = 3; i <= 22 && (fields >> field); ++i) {
    if (i == 22) return field;
  }
  return "";
}

const std::string& OwnStartTime() {
  static const std::string start = [] {
    const std::string s = ProcessStartTime(::getpid());
    return s.empty() ? std::string("0") : s;
  }();
  return start;
}

// Is the run that made a staging entry with this PID and start time alive?
// A start time of "" (the former temporaries) trusts the PID alone.
bool RunAlive(long pid, const std::string& start) {
  if (pid <= 0) return false;
  if (pid == ::getpid()) return start.empty() || start == OwnStartTime();
  const std::string now = ProcessStartTime(pid);
  if (!now.empty()) return start.empty() || start == "0" || now == start;
  // No /proc entry: either no such process or no /proc at all.
  if (fs::exists("/proc/self/stat")) return false;
  return ::kill(static_cast<pid_t>(pid), 0) == 0 || errno == EPERM;
}

// A PID, start time or counter: digits only, and few enough for a long.
bool AllDigits(const std::string& s) {
  return !s.empty() && s.size() <= 18 &&
         std::all_of(s.begin(), s.end(), [](char c) { return c >= '0' && c <= '9'; });
}

std::vector<std::string> Split(const std::string& s, char sep) {
  std::vector<std::string> out;
  std::string part;
  std::istringstream in(s);
  while (std::getline(in, part, sep)) out.push_back(part);
  return out;
}

// A staging folder's name: [.NAME].vic-staging.PID.START.N. Returns false if
// `name` is not one; else sets the PID and start time.
bool ParseStagingName(const std::string& name, long* pid, std::string* start) {
  const std::size_t at = name.rfind(kStagingTag);
  if (name.empty() || name[0] != '.' || at == std::string::npos) return false;
  const std::vector<std::string> parts = Split(name.substr(at + std::strlen(kStagingTag)), '.');
  if (parts.size() != 3 || !AllDigits(parts[0]) || !AllDigits(parts[1]) || !AllDigits(parts[2]))
    return false;
  *pid = std::stol(parts[0]);
  *start = parts[1];
  return true;
}

// A temporary of WriteFileAtomically / WritePlotPng beside `name`:
// NAME.tmp.PID.N, optionally followed by .png or .gp.
bool ParseTemporaryName(const std::string& file, const std::string& name, long* pid) {
  const std::string head = name + ".tmp.";
  if (file.compare(0, head.size(), head) != 0) return false;
  const std::vector<std::string> parts = Split(file.substr(head.size()), '.');
  if (parts.size() < 2 || parts.size() > 3 || !AllDigits(parts[0]) || !AllDigits(parts[1]))
    return false;
  if (parts.size() == 3 && parts[2] != "png" && parts[2] != "gp") return false;
  *pid = std::stol(parts[0]);
  return true;
}

std::string FolderOf(const std::string& path) {
  const fs::path parent = fs::path(path).parent_path();
  return parent.empty() ? std::string(".") : parent.lexically_normal().string();
}

std::string NormalFolder(const std::string& folder) {
  std::string f = fs::path(folder).lexically_normal().string();
  while (f.size() > 1 && f.back() == '/') f.pop_back();
  return f.empty() ? std::string(".") : f;
}

// The journal of a commit into an existing folder: the destination folder,
// then one line per step, "remove NAME", "move NAME", "seal NAME".
struct Journal {
  std::string destination;
  std::vector<std::string> remove, move, seal;
};

bool ReadJournal(const fs::path& file, Journal* j) {
  std::ifstream in(file);
  if (!in || !std::getline(in, j->destination)) return false;
  for (std::string line; std::getline(in, line);) {
    const std::size_t space = line.find(' ');
    if (space == std::string::npos) continue;
    const std::string verb = line.substr(0, space), name = line.substr(space + 1);
    if (verb == "remove") j->remove.push_back(name);
    if (verb == "move") j->move.push_back(name);
    if (verb == "seal") j->seal.push_back(name);
  }
  return true;
}

// Carries out the journal's steps that are left: every staged file was
// complete before the first step, so finishing is always right. Returns an
// error message, or "" on success.
std::string RunJournal(const fs::path& staging, const Journal& j, bool overwrite,
                       std::vector<std::string>* moved) {
  const fs::path dest(j.destination);
  std::error_code ec;
  // The seals still staged mean the removals may not all be done yet; once
  // a seal has moved, the removals (an old seal among them) are done and
  // must not be repeated.
  bool seal_moved = false;
  for (const std::string& s : j.seal) {
    if (!fs::exists(staging / s)) seal_moved = true;
  }
  if (!seal_moved) {
    for (const std::string& r : j.remove) fs::remove(dest / r, ec);
  }
  auto move = [&](const std::string& name) -> std::string {
    const fs::path from = staging / name, to = dest / name;
    if (!fs::exists(from)) return "";  // moved before
    if (overwrite) {
      if (::rename(from.c_str(), to.c_str()) != 0) return to.string() + ": " + std::strerror(errno);
    } else {
      // link() refuses an existing target, so a file that appeared meanwhile survives.
      if (::link(from.c_str(), to.c_str()) != 0) {
        return to.string() + ": " +
               (errno == EEXIST ? std::string("file exists; pass --force to overwrite it")
                                : std::string(std::strerror(errno)));
      }
      ::unlink(from.c_str());
    }
    if (moved) moved->push_back(to.string());
    return "";
  };
  for (const std::string& m : j.move) {
    const std::string e = move(m);
    if (!e.empty()) return e;
  }
  for (const std::string& s : j.seal) {
    const std::string e = move(s);
    if (!e.empty()) return e;
  }
  return "";
}

// Does `folder` hold only entries named in `names`? (A staging folder in it
// is a live run's: the dead ones are gone by then.)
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

std::vector<std::string> DeclaredNames(const std::vector<OutputFile>& files) {
  std::vector<std::string> names;
  for (const OutputFile& f : files) names.push_back(fs::path(f.path).filename().string());
  return names;
}

}  // namespace

std::string OutputPrefix(const std::string& prefix, const std::string& default_name) {
  if (!prefix.empty() && prefix.back() == '/') return prefix + default_name;
  return prefix;
}

std::vector<std::string> OutputSet::RemoveStale(const std::string& folder_in,
                                                const std::vector<std::string>& names) {
  std::vector<std::string> done;
  const std::string folder = NormalFolder(folder_in);
  std::vector<fs::path> places = {fs::path(folder)};
  const fs::path parent = fs::absolute(folder).lexically_normal().parent_path();
  if (!parent.empty()) places.push_back(parent);
  for (const fs::path& place : places) {
    std::error_code ec;
    if (!fs::is_directory(place, ec)) continue;
    std::vector<fs::path> entries;
    for (fs::directory_iterator it(place, ec), end; !ec && it != end; it.increment(ec)) {
      entries.push_back(it->path());
    }
    for (const fs::path& e : entries) {
      const std::string name = e.filename().string();
      long pid = 0;
      std::string start;
      if (ParseStagingName(name, &pid, &start)) {
        if (RunAlive(pid, start) || !fs::is_directory(e, ec)) continue;
        Journal j;
        if (ReadJournal(e / kJournal, &j)) {
          // An interrupted commit: finish it (its run was allowed to replace).
          RunJournal(e, j, true, &done);
        }
        fs::remove_all(e, ec);
        if (!ec) done.push_back(e.string());
        continue;
      }
      if (place != fs::path(folder)) continue;
      for (const std::string& n : names) {
        if (ParseTemporaryName(name, n, &pid) && !RunAlive(pid, "")) {
          fs::remove(e, ec);
          if (!ec) done.push_back(e.string());
          break;
        }
      }
    }
  }
  return done;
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
    const std::string name = fs::path(f.path).filename().string();
    if (name.empty() || name == "." || name == "..") {
      throw InputError(f.path, option_, "expected a file name, not a folder");
    }
    names.push_back(name);
  }
  RemoveStale(folder_, names);

  std::error_code ec;
  const fs::path folder(folder_);
  if (fs::exists(folder, ec) && !fs::is_directory(folder, ec)) {
    throw InputError(folder_, option_, "is a file, not a folder; the outputs cannot go into it");
  }
  for (const OutputFile& f : files_) {
    const fs::file_status st = fs::status(f.path, ec);
    if (fs::is_directory(st)) {
      throw InputError(f.path, option_, "is a folder; an output file cannot replace it");
    }
    if (fs::exists(st) && !overwrite_) {
      throw InputError(f.path, option_, "file exists; pass --force to overwrite it");
    }
  }

  static std::atomic<unsigned> counter{0};
  const std::string tag = std::string(kStagingTag) + std::to_string(::getpid()) + "." +
                          OwnStartTime() + "." + std::to_string(counter++);
  fs::path abs = fs::absolute(folder).lexically_normal();
  if (abs.filename().empty()) abs = abs.parent_path();  // "dir/" normalises to "dir/"
  const bool exists = fs::exists(folder, ec);
  // The whole folder is staged beside it when it is new, or when it holds
  // nothing but files of this set (a rerun) and no one works inside it.
  whole_folder_ = !exists || (fs::is_directory(fs::symlink_status(folder, ec)) &&
                              OnlyFilesNamed(folder, names) && !HoldsWorkingDirectory(abs));
  if (whole_folder_) {
    const fs::path parent = abs.parent_path();
    // The missing folders above the destination, outermost first.
    std::vector<fs::path> missing;
    for (fs::path p = parent; !p.empty() && !fs::exists(p, ec); p = p.parent_path()) {
      missing.push_back(p);
      if (p == p.parent_path()) break;
    }
    std::reverse(missing.begin(), missing.end());
    const fs::path staging = parent / ("." + abs.filename().string() + tag);
    // Registered before anything is made: a signal from here on removes
    // whatever of it exists (io/interrupt.h).
    interrupt_slot_ = RegisterStaging(staging.string(), {missing.begin(), missing.end()});
    for (const fs::path& p : missing) {
      if (!fs::create_directory(p, ec) && ec) {
        const std::string why = ec.message();
        AbandonStaging();
        throw InputError(folder_, option_, "cannot create the folder " + p.string() + ": " + why);
      }
      created_.push_back(p.string());
    }
    if (::mkdir(staging.c_str(), 0777) == 0) {
      staging_ = staging.string();
      StagingCreated(interrupt_slot_);
      return;
    }
    const std::string why = std::strerror(errno);
    AbandonStaging();
    if (!exists) throw InputError(folder_, option_, "cannot create the output folder: " + why);
    whole_folder_ = false;  // a folder in a read-only parent: stage inside it
  }
  const fs::path staging = folder / tag;
  interrupt_slot_ = RegisterStaging(staging.string(), {});
  if (::mkdir(staging.c_str(), 0777) != 0) {
    const std::string why = std::strerror(errno);
    AbandonStaging();
    throw InputError(folder_, option_, "cannot create files in this folder: " + why);
  }
  staging_ = staging.string();
  StagingCreated(interrupt_slot_);
}

void OutputSet::AbandonStaging() {
  StagingCreated(interrupt_slot_);  // a signal meanwhile ends the run here
  RemoveCreated();
  UnregisterStaging(interrupt_slot_);
  interrupt_slot_ = -1;
}

void OutputSet::RemoveCreated() {
  std::error_code ec;
  // Innermost first; a folder that is no longer empty stays.
  for (auto it = created_.rbegin(); it != created_.rend(); ++it) fs::remove(*it, ec);
  created_.clear();
}

OutputSet::~OutputSet() {
  std::error_code ec;
  if (!committed_ && !staging_.empty()) fs::remove_all(staging_, ec);
  if (!committed_) RemoveCreated();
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
  WriteFileAtomically(Staged(path), contents, true);
}

void OutputSet::Write(const std::string& path,
                      const std::function<void(std::ostream&)>& write) const {
  WriteFileAtomically(Staged(path), write, true);
}

void OutputSet::RemoveOnCommit(const std::string& path) {
  if (FolderOf(path) != folder_) {
    throw std::logic_error("OutputSet: " + path + " is not in " + folder_);
  }
  remove_on_commit_.push_back(fs::path(path).filename().string());
}

std::vector<std::string> OutputSet::Commit() {
  if (committed_) throw std::logic_error("OutputSet: committed twice");
  // A signal from here on waits until the files are in place (or the
  // commit failed, and the staging folder is removed as in a failed run).
  BeginCommit(interrupt_slot_);
  std::vector<std::string> placed;
  try {
    placed = CommitFiles();
  } catch (...) {
    EndCommit(interrupt_slot_, false);
    throw;
  }
  EndCommit(interrupt_slot_, true);
  interrupt_slot_ = -1;
  return placed;
}

std::vector<std::string> OutputSet::CommitFiles() {
  std::error_code ec;
  // Whatever a writer left in the staging folder besides the declared files
  // (a temporary of a failed writer) is not part of the set.
  Journal j;
  j.destination = fs::absolute(folder_).lexically_normal().string();
  j.remove = remove_on_commit_;
  std::vector<std::string> placed;
  for (const OutputFile& f : files_) {
    const std::string name = fs::path(f.path).filename().string();
    if (fs::exists(fs::path(staging_) / name)) {
      (f.seal ? j.seal : j.move).push_back(name);
      placed.push_back(f.path);
    } else if (overwrite_) {
      j.remove.push_back(name);
    }
  }
  // Seals of the old set go first, so no old certificate is ever beside a new file.
  for (const std::string& s : j.seal) j.remove.push_back(s);

  if (whole_folder_) {
    for (const fs::directory_entry& e : fs::directory_iterator(staging_, ec)) {
      const std::string name = e.path().filename().string();
      if (std::find(j.move.begin(), j.move.end(), name) == j.move.end() &&
          std::find(j.seal.begin(), j.seal.end(), name) == j.seal.end()) {
        fs::remove_all(e.path(), ec);
      }
    }
    if (!fs::exists(folder_, ec)) {
      if (::rename(staging_.c_str(), folder_.c_str()) == 0) {
        committed_ = true;
        return placed;
      }
      if (errno != EEXIST && errno != ENOTEMPTY) {
        throw InputError(folder_, option_,
                         std::string("cannot create the output folder: ") + std::strerror(errno));
      }
    } else if (OnlyFilesNamed(folder_,
                              overwrite_ ? DeclaredNames(files_) : std::vector<std::string>{}) &&
               ::renameat2(AT_FDCWD, staging_.c_str(), AT_FDCWD, folder_.c_str(),
                           RENAME_EXCHANGE) == 0) {
      // One step from the old set to the new; the old one is now in the
      // staging folder (a dead run's leftover if this process dies here).
      committed_ = true;
      fs::remove_all(staging_, ec);
      return placed;
    }
    // The folder changed meanwhile (or cannot be exchanged): place the
    // files one by one into it.
  }
  {
    std::ofstream journal(fs::path(staging_) / kJournal, std::ios::trunc);
    journal << j.destination << "\n";
    for (const std::string& r : j.remove) journal << "remove " << r << "\n";
    for (const std::string& m : j.move) journal << "move " << m << "\n";
    for (const std::string& s : j.seal) journal << "seal " << s << "\n";
    journal.flush();
    if (!journal) throw InputError(folder_, option_, "cannot write into the staging folder");
  }
  const std::string error = RunJournal(staging_, j, overwrite_, nullptr);
  if (!error.empty()) {
    // The seals are moved last: a failure before them places no certificate.
    throw InputError(error.substr(0, error.find(": ")), option_,
                     error.substr(error.find(": ") + 2));
  }
  committed_ = true;
  fs::remove_all(staging_, ec);
  return placed;
}

}  // namespace vic::io
