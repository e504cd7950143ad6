#include "core/output_set.h"

#include <cerrno>
#include <climits>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <fstream>

#include <signal.h>
#include <csignal>

#include <dirent.h>
#include <fcntl.h>
#include <ftw.h>
#include <sys/file.h>
#include <sys/stat.h>
#include <unistd.h>

#include "core/errors.h"

namespace seamline {

namespace {

std::string folderOf(const std::string& path) {
  const auto slash = path.find_last_of('/');
  if (slash == std::string::npos) return ".";
  if (slash == 0) return "/";
  return path.substr(0, slash);
}

std::string nameOf(const std::string& path) {
  const auto slash = path.find_last_of('/');
  return slash == std::string::npos ? path : path.substr(slash + 1);
}

std::string errnoText() { return std::strerror(errno); }

// The file a path ends at after its symbolic links (which may not exist yet: a
// dangling link is written through, as a shell redirection would).
std::string followLinks(const std::string& path) {
  std::string p = path;
  for (int hops = 0; hops < 40; ++hops) {
    struct stat st {};
    if (lstat(p.c_str(), &st) != 0 || !S_ISLNK(st.st_mode)) return p;
    std::vector<char> buf(static_cast<std::size_t>(st.st_size > 0 ? st.st_size : PATH_MAX) + 1);
    const ssize_t n = readlink(p.c_str(), buf.data(), buf.size() - 1);
    if (n < 0) throw Error("cannot follow the symbolic link '" + p + "': " + errnoText());
    const std::string to(buf.data(), static_cast<std::size_t>(n));
    p = (!to.empty() && to[0] == '/') ? to : folderOf(p) + "/" + to;
  }
  throw Error("'" + path + "': too many levels of symbolic links");
}

std::string canonicalFolder(const std::string& folder) {
  char buf[PATH_MAX];
  if (!realpath(folder.c_str(), buf)) return folder;
  return buf;
}

// A fresh unused name next to `base` (reserved by creating it), for temporary
// files, folders and backups. With `lock`, the new file or folder stays open
// with an exclusive flock in *lock until closeLock(): the kernel drops the lock
// when the process dies, even by SIGKILL, and that is how a later run tells a
// stale temporary from one a live run is writing (removeStale below). Without
// it the reservation is removed again for a caller that only needs the name.
std::string reserveName(const std::string& base, bool folder, int* lock = nullptr) {
  std::string tmpl = base + "XXXXXX";
  std::vector<char> name(tmpl.begin(), tmpl.end());
  name.push_back('\0');
  int fd = -1;
  if (folder) {
    if (!mkdtemp(name.data())) return "";
    if (lock) fd = open(name.data(), O_RDONLY | O_DIRECTORY | O_CLOEXEC);
  } else {
    fd = mkstemp(name.data());
    if (fd < 0) return "";
    fcntl(fd, F_SETFD, FD_CLOEXEC);
  }
  if (lock) {
    if (fd >= 0) flock(fd, LOCK_EX);
    *lock = fd;
  } else if (fd >= 0) {
    close(fd);
  }
  return name.data();
}

void closeLock(int& fd) {
  if (fd >= 0) close(fd);
  fd = -1;
}

int removeEntry(const char* path, const struct stat*, int, struct FTW*) { return std::remove(path) == 0 ? 0 : -1; }

void removeTree(const std::string& path) {
  if (!path.empty()) nftw(path.c_str(), removeEntry, 16, FTW_DEPTH | FTW_PHYS);
}

// A name this class makes next to `target`: "<name>.tmp-XXXXXX" or
// "<name>.old-XXXXXX" (mkstemp's six characters).
bool isOurTemporary(const std::string& entry, const std::string& name) {
  for (const char* kind : {".tmp-", ".old-"}) {
    const std::string prefix = name + kind;
    if (entry.size() == prefix.size() + 6 && entry.compare(0, prefix.size(), prefix) == 0) return true;
  }
  return false;
}

// Removes what a run killed midway (SIGKILL, a power cut, a second Ctrl+C) left
// of the output `name` in `folder`: its temporary files and folders and its
// backups, and the folder's write probes. Only those nobody holds locked: a run
// writing the same output right now keeps its files.
void removeStale(const std::string& folder, const std::string& name) {
  DIR* d = opendir(folder.c_str());
  if (!d) return;
  std::vector<std::string> stale;
  while (const dirent* e = readdir(d)) {
    const std::string entry = e->d_name;
    const bool probe = entry.size() == std::strlen(".seamline-probe-") + 6 && entry.rfind(".seamline-probe-", 0) == 0;
    if (probe || isOurTemporary(entry, name)) stale.push_back(entry);
  }
  closedir(d);
  for (const auto& entry : stale) {
    const std::string path = folder + "/" + entry;
    struct stat st {};
    if (lstat(path.c_str(), &st) != 0 || (!S_ISREG(st.st_mode) && !S_ISDIR(st.st_mode))) continue;
    const int fd = open(path.c_str(), O_RDONLY | O_NOFOLLOW | O_CLOEXEC | (S_ISDIR(st.st_mode) ? O_DIRECTORY : 0));
    if (fd < 0) continue;
    if (flock(fd, LOCK_EX | LOCK_NB) == 0) {
      if (S_ISDIR(st.st_mode))
        removeTree(path);
      else
        unlink(path.c_str());
    }
    close(fd);
  }
}

// Ctrl+C and friends wait while outputs are renamed into place: all or none.
class SignalsHeld {
 public:
  SignalsHeld() {
    sigset_t set;
    sigemptyset(&set);
    for (int s : {SIGINT, SIGTERM, SIGHUP, SIGQUIT}) sigaddset(&set, s);
    pthread_sigmask(SIG_BLOCK, &set, &saved_);
  }
  ~SignalsHeld() { pthread_sigmask(SIG_SETMASK, &saved_, nullptr); }

 private:
  sigset_t saved_;
};

void checkFolderWritable(const std::string& given, const std::string& label, const std::string& folder) {
  struct stat st {};
  if (stat(folder.c_str(), &st) != 0)
    throw Error("cannot write " + label + " '" + given + "': the folder '" + folder + "' does not exist");
  if (!S_ISDIR(st.st_mode)) throw Error("cannot write " + label + " '" + given + "': '" + folder + "' is not a folder");
  // access() says yes to root on a read-only mount: create a file to be sure.
  int lock = -1;
  const std::string probe = reserveName(folder + "/.seamline-probe-", false, &lock);
  if (probe.empty())
    throw Error("cannot write " + label + " '" + given + "': " + errnoText() + " (folder '" + folder + "')");
  unlink(probe.c_str());
  closeLock(lock);
}

bool folderIsEmpty(const std::string& path) {
  DIR* d = opendir(path.c_str());
  if (!d) return false;
  bool empty = true;
  while (const dirent* e = readdir(d)) {
    if (std::strcmp(e->d_name, ".") != 0 && std::strcmp(e->d_name, "..") != 0) {
      empty = false;
      break;
    }
  }
  closedir(d);
  return empty;
}

// The renames commit has made so far, to undo them all when a later one fails
// and to drop the old contents once every one has worked.
struct Renames {
  struct Done {
    std::string target, backup;
    bool folder, existed;
    int lock;  // on the backup, until it is removed
  };
  std::vector<Done> done;

  // Newest first: a file goes back before the folder it was renamed into.
  void rollback() {
    for (auto it = done.rbegin(); it != done.rend(); ++it) {
      closeLock(it->lock);
      if (it->folder) {
        removeTree(it->target);
        if (!it->backup.empty()) std::rename(it->backup.c_str(), it->target.c_str());
      } else if (!it->backup.empty()) {
        std::rename(it->backup.c_str(), it->target.c_str());
      } else if (!it->existed) {
        unlink(it->target.c_str());
      }
    }
  }

  void removeBackups() {
    for (auto& d : done) {
      if (!d.backup.empty()) {
        if (d.folder)
          removeTree(d.backup);
        else
          unlink(d.backup.c_str());
      }
      closeLock(d.lock);
    }
  }
};

}  // namespace

OutputSet::~OutputSet() {
  for (auto& f : files_) {
    if (!committed_ && !f.tmp.empty()) unlink(f.tmp.c_str());
    closeLock(f.lock);
  }
  for (auto& d : folders_) {
    if (!committed_) removeTree(d.tmp);
    closeLock(d.lock);
  }
}

void OutputSet::addInput(const std::string& path) {
  Input in;
  in.path = path;
  struct stat st {};
  if (stat(path.c_str(), &st) == 0) in.id = Identity{true, st.st_dev, st.st_ino};
  inputs_.push_back(in);
}

void OutputSet::checkNotTaken(const std::string& given, const std::string& label, const std::string& canonical,
                              const Identity& id) const {
  for (const auto& in : inputs_)
    if (id.exists && in.id.exists && in.id.dev == id.dev && in.id.ino == id.ino)
      throw Error(label + " '" + given + "' is the input '" + in.path +
                  "' (the same file): a run never replaces its own input; choose another output name");
  for (const auto& f : files_)
    if (f.canonical == canonical || (id.exists && f.id.exists && f.id.dev == id.dev && f.id.ino == id.ino))
      throw Error(f.label + " '" + f.given + "' and " + label + " '" + given +
                  "' are the same file; give each output its own name");
  for (const auto& d : folders_)
    if (d.canonical == canonical)
      throw Error(d.label + " '" + d.given + "' and " + label + " '" + given + "' are the same path");
}

std::size_t OutputSet::addFile(const std::string& path, const std::string& label) {
  if (path.empty()) throw Error(label + " needs a file name");
  if (committed_) throw Error("internal: output added after commit");
  File f;
  f.given = path;
  f.label = label;
  f.target = followLinks(path);
  const std::string folder = folderOf(f.target);
  checkFolderWritable(path, label, folder);
  removeStale(folder, nameOf(f.target));
  f.canonical = canonicalFolder(folder) + "/" + nameOf(f.target);
  struct stat st {};
  if (stat(f.target.c_str(), &st) == 0) {
    if (S_ISDIR(st.st_mode)) throw Error(label + " '" + path + "' is a folder; give a file name");
    if (!S_ISREG(st.st_mode))
      throw Error(label + " '" + path + "' is not a regular file (a device or a pipe); give a file name");
    f.id = Identity{true, st.st_dev, st.st_ino};
    f.mode = st.st_mode & 07777;
  } else {
    const mode_t mask = umask(0);
    umask(mask);
    f.mode = 0666 & ~mask;
  }
  checkNotTaken(path, label, f.canonical, f.id);
  files_.push_back(f);
  return files_.size() - 1;
}

std::string OutputSet::addFolder(const std::string& path, const std::string& label, bool replace,
                                 const std::string& marker) {
  if (path.empty()) throw Error(label + " needs a folder name");
  Folder d;
  d.given = path;
  d.label = label;
  d.target = followLinks(path);
  while (d.target.size() > 1 && d.target.back() == '/') d.target.pop_back();
  const std::string parent = folderOf(d.target);
  checkFolderWritable(path, label, parent);
  removeStale(parent, nameOf(d.target));
  d.canonical = canonicalFolder(parent) + "/" + nameOf(d.target);
  struct stat st {};
  Identity id;
  if (stat(d.target.c_str(), &st) == 0) {
    if (!S_ISDIR(st.st_mode)) throw Error(label + " '" + path + "' exists and is not a folder");
    id = Identity{true, st.st_dev, st.st_ino};
    if (!folderIsEmpty(d.target)) {
      if (!replace)
        throw Error(label + " '" + path +
                    "' is not empty; choose a new folder, or add --overwrite to replace the recording in it");
      struct stat m {};
      if (stat((d.target + "/" + marker).c_str(), &m) != 0)
        throw Error(label + " '" + path + "' is not empty and holds no recording (no " + marker +
                    "); --overwrite replaces only recordings: choose another folder");
    }
    d.replaces = true;
  }
  checkNotTaken(path, label, d.canonical, id);
  if (d.replaces) {
    // An input in the folder (a recording played back into itself) would vanish
    // with the old recording.
    const std::string inside = canonicalFolder(d.target) + "/";
    for (const auto& in : inputs_) {
      const std::string where = canonicalFolder(in.path) + "/";
      if (where.rfind(inside, 0) == 0)
        throw Error(label + " '" + path + "' holds the input '" + in.path + "'; record into another folder");
    }
  }
  d.tmp = reserveName(d.target + ".tmp-", true, &d.lock);
  if (d.tmp.empty()) throw Error("cannot create a folder next to " + label + " '" + path + "': " + errnoText());
  chmod(d.tmp.c_str(), 0755);
  folders_.push_back(d);
  return d.tmp;
}

void OutputSet::write(std::size_t handle, const std::function<void(std::ostream&)>& fill, bool binary) {
  File& f = files_.at(handle);
  if (!f.tmp.empty()) {
    unlink(f.tmp.c_str());
    f.tmp.clear();
    closeLock(f.lock);
  }
  const std::string tmp = reserveName(f.target + ".tmp-", false, &f.lock);
  if (tmp.empty()) throw Error("cannot write " + f.label + " '" + f.given + "': " + errnoText());
  f.tmp = tmp;
  chmod(tmp.c_str(), f.mode);
  {
    std::ofstream out(tmp, binary ? std::ios::binary | std::ios::trunc : std::ios::trunc);
    if (!out) throw Error("cannot write " + f.label + " '" + f.given + "': " + errnoText());
    fill(out);
    out.flush();
    if (!out) throw Error("writing " + f.label + " '" + f.given + "' failed (disk full?)");
  }
  // On the disk before the rename, so a power cut leaves the old file or the new
  // one, never an empty one.
  const int fd = open(tmp.c_str(), O_RDONLY);
  if (fd >= 0) {
    const bool synced = fsync(fd) == 0;
    close(fd);
    if (!synced) throw Error("writing " + f.label + " '" + f.given + "' failed: " + errnoText());
  }
}

void OutputSet::write(std::size_t handle, const std::string& text) {
  write(handle, [&](std::ostream& o) { o << text; });
}

void OutputSet::commit() {
  if (committed_) return;
  for (const auto& f : files_)
    if (f.tmp.empty()) throw Error("internal: " + f.label + " '" + f.given + "' was never written");
  const SignalsHeld held;

  // Folders first: their renames are the ones that can still fail (a folder
  // appearing meanwhile); files are plain renames in checked folders.
  Renames renames;
  for (auto& d : folders_) {
    std::string backup;
    if (d.replaces) {
      backup = reserveName(d.target + ".old-", true);
      if (backup.empty() || std::rename(d.target.c_str(), backup.c_str()) != 0) {
        const std::string why = errnoText();
        if (!backup.empty()) rmdir(backup.c_str());
        renames.rollback();
        throw Error("cannot replace " + d.label + " '" + d.given + "': " + why);
      }
    }
    if (std::rename(d.tmp.c_str(), d.target.c_str()) != 0) {
      const std::string why = errnoText();
      if (!backup.empty()) std::rename(backup.c_str(), d.target.c_str());
      renames.rollback();
      throw Error("cannot put " + d.label + " '" + d.given + "' in place: " + why);
    }
    d.tmp.clear();
    int lock = backup.empty() ? -1 : open(backup.c_str(), O_RDONLY | O_DIRECTORY | O_CLOEXEC);
    if (lock >= 0) flock(lock, LOCK_EX);
    renames.done.push_back({d.target, backup, true, d.replaces, lock});
  }
  for (auto& f : files_) {
    std::string backup;
    int lock = -1;
    if (f.id.exists) {
      // A hard link keeps the old content reachable until every rename worked.
      backup = reserveName(f.target + ".old-", false);
      if (!backup.empty()) {
        unlink(backup.c_str());
        if (link(f.target.c_str(), backup.c_str()) != 0) backup.clear();
      }
      lock = backup.empty() ? -1 : open(backup.c_str(), O_RDONLY | O_CLOEXEC);
      if (lock >= 0) flock(lock, LOCK_EX);
    }
    if (std::rename(f.tmp.c_str(), f.target.c_str()) != 0) {
      const std::string why = errnoText();
      if (!backup.empty()) unlink(backup.c_str());
      closeLock(lock);
      renames.rollback();
      throw Error("cannot replace " + f.label + " '" + f.given + "': " + why);
    }
    f.tmp.clear();
    renames.done.push_back({f.target, backup, false, f.id.exists, lock});
  }
  committed_ = true;
  renames.removeBackups();
}

}  // namespace seamline
