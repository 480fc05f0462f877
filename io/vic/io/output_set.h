#pragma once
// A command's output files as one transaction: every file is written into a
// staging folder beside the destination, and moved into place only when all
// of them are written. A killed or failed run leaves the destination as it
// was; the next run removes what the dead one left behind.
//
//   io::OutputSet out({{dir + "/schedule.yaml"}, {dir + "/certificate.json", true}},
//                     force, "--out");          // before the work: clashes, writability
//   ... the long computation ...
//   io::WriteScheduleYaml(out.Staged(dir + "/schedule.yaml"), s, false, comment);
//   out.Write(dir + "/certificate.json", text);
//   for (const std::string& p : out.Commit()) std::cout << "wrote " << p << "\n";
//
// How the files reach their place
// -------------------------------
// * The destination folder is absent, or holds nothing but files of this
//   set (a rerun): the staging folder `.NAME.vic-staging.PID.START.N` is
//   made beside it (in its parent) and, at Commit(), renamed to it, or
//   exchanged with it in one step (renameat2 RENAME_EXCHANGE) and the old
//   set removed: an observer sees the old set, the new set or (between
//   those, never) nothing else.
// * The destination folder holds other files too (a prefix in the working
//   directory), or is the working directory: the staging folder
//   `.vic-staging.PID.START.N` is made inside it. Commit() first writes a
//   journal (`.commit`) into the staging folder, removes the old "seal"
//   files (certificates), moves the other files over their targets one by
//   one, and the seals last. A run killed during these renames is rolled
//   forward by the next run (every file was complete before the first
//   rename), so a certificate never sits beside files it does not describe.
// PID and START (the process start time, /proc/PID/stat field 22) let a
// later run tell a staging folder of a dead process (or of a reused PID)
// from one of a live run, which it leaves alone. Temporaries of the former
// write-then-rename scheme (`FILE.tmp.PID.N`, `FILE.tmp.PID.N.png`) of dead
// processes beside a declared file are removed too.
//
// An interrupted run (SIGINT, SIGTERM, SIGHUP: interrupt.h) removes its
// staging folder and the folders it created before it ends; a signal during
// Commit() waits until the set is in place.
//
// Common mistakes: writing to the final path instead of Staged(path) (the
// file then bypasses the transaction and Commit() replaces it by nothing or
// removes it); forgetting Commit() (the destructor discards everything).

#include <functional>
#include <ostream>
#include <string>
#include <vector>

namespace vic::io {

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
  /// Before returning, it removes stale staging of dead runs beside the
  /// files, checks every target (a clash without `overwrite`, a folder in
  /// the way) and creates the staging folder, creating the missing folders
  /// of the destination's parent: an unwritable destination fails here,
  /// before the work. `option` names the command-line option of the
  /// destination in messages ("--out", "--plot").
  /// @throws InputError (file: the offending path, field: `option`).
  /// @throws std::logic_error if `files` is empty or spans several folders.
  OutputSet(std::vector<OutputFile> files, bool overwrite, std::string option = "--out");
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

  /// Moves every staged declared file into place, the seals last. A declared
  /// file that was not staged is removed from the destination if there (it
  /// belonged to the replaced set). Returns the final paths moved into
  /// place, in declaration order. Call once.
  /// @throws InputError if a target cannot be replaced (a file that appeared
  ///         meanwhile without `overwrite`, permissions).
  std::vector<std::string> Commit();

  /// Removes the staging folders and temporaries of dead processes in
  /// `folder` and beside it (rolling forward an interrupted commit); the
  /// constructor calls it. `names`: the declared file names, whose former
  /// `NAME.tmp.PID.N*` temporaries are removed. Never throws; returns the
  /// paths removed or completed.
  static std::vector<std::string> RemoveStale(const std::string& folder,
                                              const std::vector<std::string>& names);

 private:
  std::vector<OutputFile> files_;
  std::vector<std::string> remove_on_commit_;  // file names in folder_
  bool overwrite_;
  std::string option_;
  std::string folder_;                // destination folder
  std::string staging_;               // staging folder
  bool whole_folder_ = false;         // staging_ becomes folder_ by one rename
  std::vector<std::string> created_;  // folders this set created, outermost first
  bool committed_ = false;
  int interrupt_slot_ = -1;  // interrupt.h: removed on SIGINT/SIGTERM/SIGHUP

  void RemoveCreated();
  // Making the staging folder failed: removes the folders made for it and
  // forgets its registration.
  void AbandonStaging();
  std::vector<std::string> CommitFiles();
};

/// `prefix` as a file prefix: one that ends in a path separator names a
/// folder and becomes FOLDER/`default_name` (`--out so2/` writes
/// so2/NAME.csv, not a hidden so2/.csv).
std::string OutputPrefix(const std::string& prefix, const std::string& default_name);

}  // namespace vic::io
