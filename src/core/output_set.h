#pragma once
// All the outputs of one run, put in place together or not at all.
//
// A command registers its inputs and outputs before it does any work, so that a
// wrong output path fails in a second and not after the processing; it writes
// every output into a temporary file next to its target and only then renames
// them all. A failed run (bad input, a full disk, an error in the second output)
// leaves every existing file as it was.
//
// A run killed outright (SIGKILL, a power cut) cannot remove its temporary
// files ("<target>.tmp-XXXXXX", backups "<target>.old-XXXXXX"). Each is held
// with an flock while its run lives, so the next run of the same output finds
// the unlocked ones and removes them (addFile, addFolder): stale files never
// pile up, and a run writing the same output at the same time keeps its own.
#include <functional>
#include <ostream>
#include <string>
#include <vector>

namespace seamline {

class OutputSet {
 public:
  OutputSet() = default;
  ~OutputSet();  // removes the temporary files and folders of an uncommitted set
  OutputSet(const OutputSet&) = delete;
  OutputSet& operator=(const OutputSet&) = delete;

  // A file that no output may replace: the same file by name, through a symbolic
  // link or as a hard link (same device and inode). A missing input is ignored
  // here; reading it reports that.
  void addInput(const std::string& path);

  // Checks an output file now: its folder exists and is writable, it is a regular
  // file or does not exist yet, it is no input and no other output. `label` names
  // it in messages ("-o", "--json"). A symbolic link stays a link: the file it
  // points to is replaced, through a temporary file in that file's folder.
  // Returns the handle for write().
  std::size_t addFile(const std::string& path, const std::string& label);

  // An output folder (a recording). An existing folder that is not empty is
  // refused unless `replace`, and even then only when it holds a recording
  // (`marker` is a file every such folder has), so a typo never empties a folder
  // of other files. Returns a new, empty folder next to it to fill; commit() puts
  // it in the place of the old one.
  std::string addFolder(const std::string& path, const std::string& label, bool replace, const std::string& marker);

  // Writes one output's content into its temporary file; throws Error when that
  // fails (a full disk), and then nothing is replaced.
  void write(std::size_t handle, const std::function<void(std::ostream&)>& fill, bool binary = false);
  void write(std::size_t handle, const std::string& text);

  // Renames every output into place, each over its old file; when a rename fails,
  // the ones already done are rolled back. Every file must have been written.
  void commit();

  // The path given for an output (for messages).
  const std::string& path(std::size_t handle) const { return files_.at(handle).given; }

 private:
  struct Identity {
    bool exists = false;
    unsigned long long dev = 0, ino = 0;
  };
  struct Input {
    std::string path;
    Identity id;
  };
  struct File {
    std::string given, label;
    std::string target;     // after following symbolic links
    std::string canonical;  // the target's folder resolved, for comparing names
    Identity id;
    std::string tmp;    // written content, empty until write()
    int lock = -1;      // the open, flock'ed tmp: a live run's, not stale
    unsigned mode = 0;  // the old file's permissions, or 0666 & ~umask
  };
  struct Folder {
    std::string given, label, target, canonical, tmp;
    int lock = -1;
    bool replaces = false;
  };
  void checkNotTaken(const std::string& given, const std::string& label, const std::string& canonical,
                     const Identity& id) const;

  std::vector<Input> inputs_;
  std::vector<File> files_;
  std::vector<Folder> folders_;
  bool committed_ = false;
};

}  // namespace seamline
