#pragma once
// A command's output files as one set: every file is written into a staging
// folder, and moved into place only when all of them are written. A failed
// run leaves the destination as it was; the next run removes what a killed
// one left behind.
//
//   output::OutputSet out({{dir + "/schedule.yaml"}, {dir + "/certificate.json", true}},
//                         force, "--out");      // before the work: clashes, writability
//   ... the long computation ...
//   io::WriteScheduleYaml(out.Staged(dir + "/schedule.yaml"), s, false, comment);
//   out.Write(dir + "/certificate.json", text);
//   for (const std::string& p : out.Commit()) std::cout << "wrote " << p << "\n";
//
// How the files reach their place
// -------------------------------
// * A folder of its own: the destination folder is absent, or holds nothing
//   but files of this set (a rerun). The staging folder
//   `.NAME.vic-staging.PID.N` is made beside it and, at Commit(), renamed to
//   it (refused if the folder appeared meanwhile: another run made it) or
//   exchanged with it in one step (renameat2 RENAME_EXCHANGE), the old set
//   then removed. An observer, and a run killed at any moment, sees the old
//   set or the new one, never a mixture.
// * A shared folder: the destination holds other files too (a prefix in the
//   working directory) or is the working directory. The staging folder
//   `.vic-staging.PID.N` is made inside it, and Commit() moves the files one
//   by one: an old seal (certificate) is removed first and the new one moved
//   last, so a certificate is never beside files it does not describe. Only
//   SIGKILL during these renames (microseconds) can leave some new files
//   beside old ones, without a certificate.
// Without `overwrite` a commit never removes or replaces a file: a file that
// another run placed meanwhile makes it fail, with its own files withdrawn.
//
// Each staging folder is locked (flock) while its run lives; the kernel
// drops the lock when the process ends, however it ends. A later run
// removes every unlocked staging folder in and beside its destination.
// An interrupted run (SIGINT, SIGTERM, SIGHUP: interrupt.h) removes its
// staging folder and the folders it created before it ends; a signal during
// Commit() waits until the set is in place.
//
// Every output path must be a regular file or absent: a device, a FIFO, a
// socket, a symbolic link or a folder is refused, with or without
// `overwrite`, and left as it is.
//
// Common mistakes: writing to the final path instead of Staged(path) (the
// file then bypasses the set and Commit() replaces it by nothing or removes
// it); forgetting Commit() (the destructor discards everything).

#include <functional>
#include <ostream>
#include <string>
#include <vector>

namespace vic::output {

/// A file of the set.
struct OutputFile {
  std::string path;  ///< final path; every file of a set lies in one folder
  /// A file that vouches for the others (a certificate): an old one is
  /// removed before any other file is replaced, the new one is moved last.
  bool seal = false;
};

class OutputSet {
 public:
  /// Plans writing `files` (overwriting existing ones only if `overwrite`).
  /// A declared file that is not written this time is removed at Commit()
  /// when `overwrite`: the set replaces every file it owns. Before
  /// returning, it removes stale staging beside the files, checks the
  /// destination (a dangling or looping symbolic link, a folder that cannot
  /// be written, a clash without `overwrite`, an output that is not a
  /// regular file) and creates the staging folder, creating the missing
  /// folders of the destination's parent: an unwritable destination fails
  /// here, before the work. `option` names the destination in messages (the
  /// command line passes its option, "--out" or "--plot").
  /// @throws io::FileExistsError for a clash without `overwrite`, else
  /// io::InputError (file: the offending path, field: `option`).
  /// @throws std::logic_error if `files` is empty or spans several folders.
  OutputSet(std::vector<OutputFile> files, bool overwrite, std::string option = "output");
  /// Not committed: removes the staging folder and every folder the set
  /// created, so that a failed run leaves no empty output folder.
  ~OutputSet();
  OutputSet(const OutputSet&) = delete;
  OutputSet& operator=(const OutputSet&) = delete;

  /// Where to write `path` now: a declared file, or a prefix of files in the
  /// destination folder (the staged prefix keeps the file-name part).
  /// @throws std::logic_error if `path` is not in the destination folder.
  std::string Staged(const std::string& path) const;
  /// The staging folder: it stands for the destination folder.
  const std::string& StagingFolder() const { return staging_; }
  /// The destination folder ("." for files in the working directory).
  const std::string& Folder() const { return folder_; }

  /// Writes `contents` to Staged(path).
  void Write(const std::string& path, const std::string& contents) const;
  void Write(const std::string& path, const std::function<void(std::ostream&)>& write) const;

  /// Also removes `path` (in the destination folder) at Commit(): a file of
  /// an earlier set that would no longer match the new one (a certificate
  /// beside a replaced table). Removed before any file is moved.
  void RemoveOnCommit(const std::string& path);

  /// Moves every staged declared file into place, the seals last. Returns
  /// the final paths moved into place, in declaration order. Call once.
  /// @throws io::InputError if a target cannot be placed (another run
  ///         placed files there meanwhile, permissions); the files of that
  ///         other run are left as they are.
  std::vector<std::string> Commit();

  /// Removes the staging folders of ended runs (the unlocked ones) in
  /// `folder` and beside it; the constructor calls it. Never throws;
  /// returns the paths removed.
  static std::vector<std::string> RemoveStale(const std::string& folder);

 private:
  std::vector<OutputFile> files_;
  std::vector<std::string> remove_on_commit_;  // file names in folder_
  bool overwrite_;
  std::string option_;
  std::string folder_;                // destination folder
  std::string staging_;               // staging folder
  int lock_fd_ = -1;                  // holds the staging folder's lock
  bool whole_folder_ = false;         // staging_ becomes folder_ by one rename
  bool folder_existed_ = false;       // folder_ was there when the set was planned
  std::vector<std::string> created_;  // folders this set created, outermost first
  bool committed_ = false;
  int interrupt_slot_ = -1;  // interrupt.h: removed on SIGINT/SIGTERM/SIGHUP

  void CheckDestination(const std::vector<std::string>& names) const;
  // Makes (and locks) the staging folder `path`, after the folders
  // `missing`; false if `path` cannot be made (errno says why).
  bool MakeStaging(const std::string& path, const std::vector<std::string>& missing);
  void RemoveCreated();
  void Unlock();
  std::vector<std::string> CommitWholeFolder(const std::vector<std::string>& placed);
  std::vector<std::string> CommitFileByFile(const std::vector<std::string>& placed);
};

/// `prefix` as a file prefix: one that names a folder (it ends in a path
/// separator, or is "." or "..", or ends in "/." or "/..") becomes
/// FOLDER/`default_name` (`--out so2/` writes so2/NAME.csv, `--out .`
/// ./NAME.csv, not a hidden so2/.csv or ..csv).
std::string OutputPrefix(const std::string& prefix, const std::string& default_name);

/// The folder an output file `path` lies in, as a set sees it ("." for a
/// bare name). Files in one folder must be one set: a second set planned in
/// the same folder finds the first one's files there at its commit.
std::string OutputFolder(const std::string& path);

}  // namespace vic::output
