// Capped reads and all-or-nothing writes (POSIX: open, mkstemp, fsync,
// rename).
#include "core/file_io.h"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <climits>
#include <cstdio>
#include <cstdlib>
#include <cstring>

namespace tebvs {
namespace {

std::string Errno() { return std::strerror(errno); }

std::string FolderOf(const std::string& path) {
  const size_t slash = path.find_last_of('/');
  if (slash == std::string::npos) return ".";
  return slash == 0 ? "/" : path.substr(0, slash);
}

std::string BaseOf(const std::string& path) {
  const size_t slash = path.find_last_of('/');
  return slash == std::string::npos ? path : path.substr(slash + 1);
}

std::string MiB(size_t bytes) { return std::to_string(bytes >> 20) + " MiB"; }

Status WriteAll(int fd, const std::string& contents, const std::string& path) {
  size_t done = 0;
  while (done < contents.size()) {
    const ssize_t n =
        ::write(fd, contents.data() + done, contents.size() - done);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) return InternalError(path + ": write failed: " + Errno());
    done += static_cast<size_t>(n);
  }
  return Status::Ok();
}

// The file `path` resolves to and what it is.
struct Resolved {
  std::string path;  // symbolic links followed (regular files), else as given
  OutputKind kind = OutputKind::kNew;
  mode_t mode = 0644;
  bool append = false;   // the program's own stdin/stdout/stderr: O_APPEND
  std::string identity;  // "dev:ino", or the real folder and name of a new file
};

// The mode of a new file: 0666 less the process's umask, read from
// /proc/self/status (umask() itself would set it, racing other threads).
mode_t NewFileMode() {
  FILE* f = std::fopen("/proc/self/status", "r");
  mode_t mask = 022;
  if (f != nullptr) {
    char line[256];
    while (std::fgets(line, sizeof line, f) != nullptr) {
      unsigned m = 0;
      if (std::sscanf(line, "Umask: %o", &m) == 1) {
        mask = static_cast<mode_t>(m);
        break;
      }
    }
    std::fclose(f);
  }
  return 0666 & ~mask;
}

std::string Identity(const struct stat& st) {
  return std::to_string(st.st_dev) + ":" + std::to_string(st.st_ino);
}

// Whether `st` is one of the program's standard streams (--out /dev/stdout
// with stdout redirected to a file).
bool IsStandardStream(const struct stat& st) {
  for (int fd = 0; fd <= 2; ++fd) {
    struct stat s;
    if (::fstat(fd, &s) == 0 && s.st_dev == st.st_dev && s.st_ino == st.st_ino)
      return true;
  }
  return false;
}

StatusOr<Resolved> Resolve(const std::string& path) {
  if (path.empty()) return InvalidArgumentError("empty output file name");
  Resolved r;
  r.path = path;
  struct stat st;
  if (::lstat(path.c_str(), &st) != 0) {
    if (errno != ENOENT)
      return NotFoundError(path + ": cannot open for writing: " + Errno());
    const std::string folder = FolderOf(path);
    char real[PATH_MAX];
    struct stat dir;
    if (::stat(folder.c_str(), &dir) != 0 || !S_ISDIR(dir.st_mode) ||
        ::realpath(folder.c_str(), real) == nullptr)
      return NotFoundError(path + ": cannot open for writing (no folder " +
                           folder + ")");
    r.mode = NewFileMode();
    r.identity = std::string(real) + "/" + BaseOf(path);
    return r;
  }
  if (S_ISLNK(st.st_mode)) {
    // stat() follows the link, magic ones too (/dev/stdout -> /proc/self/fd/1
    // -> pipe:[...], which realpath() cannot name).
    if (::stat(path.c_str(), &st) != 0)
      return InvalidArgumentError(path + ": a symbolic link to nothing (" +
                                  Errno() +
                                  "); name the file to write instead");
    char real[PATH_MAX];
    if (S_ISREG(st.st_mode) && !IsStandardStream(st) &&
        ::realpath(path.c_str(), real) != nullptr)
      r.path = real;
  }
  r.identity = Identity(st);
  if (S_ISREG(st.st_mode) && IsStandardStream(st)) {
    r.kind = OutputKind::kWriteThrough;  // never replace the user's `>> log`
    r.append = true;
  } else if (S_ISREG(st.st_mode)) {
    r.kind = OutputKind::kRegular;
    r.mode = st.st_mode & 07777;
  } else if (S_ISCHR(st.st_mode) || S_ISFIFO(st.st_mode) ||
             S_ISSOCK(st.st_mode)) {
    r.kind = OutputKind::kWriteThrough;
  } else if (S_ISDIR(st.st_mode)) {
    return InvalidArgumentError(path + ": is a directory; expected a file");
  } else {
    return InvalidArgumentError(
        path + ": is not a regular file, a character device or a FIFO");
  }
  return r;
}

}  // namespace

StatusOr<std::string> ReadFileLimited(const std::string& path, size_t max_bytes,
                                      const char* what) {
  const int fd = ::open(path.c_str(), O_RDONLY | O_CLOEXEC | O_NOCTTY);
  if (fd < 0) return NotFoundError(path + ": cannot open " + what);
  struct stat st;
  if (::fstat(fd, &st) == 0 && S_ISDIR(st.st_mode)) {
    ::close(fd);
    return InvalidArgumentError(path + ": is a directory; expected a file");
  }
  if (::fstat(fd, &st) == 0 && S_ISREG(st.st_mode) &&
      static_cast<uint64_t>(st.st_size) > max_bytes) {
    ::close(fd);
    return InvalidArgumentError(path + ": larger than the " + MiB(max_bytes) +
                                " limit for this kind of file");
  }
  std::string text;
  char buf[1 << 16];
  while (true) {
    const ssize_t n = ::read(fd, buf, sizeof buf);
    if (n < 0 && errno == EINTR) continue;
    if (n < 0) {
      const std::string why = Errno();
      ::close(fd);
      return NotFoundError(path + ": cannot read file: " + why);
    }
    if (n == 0) break;
    if (text.size() + static_cast<size_t>(n) > max_bytes) {
      ::close(fd);
      return InvalidArgumentError(path + ": larger than the " + MiB(max_bytes) +
                                  " limit for this kind of file");
    }
    text.append(buf, static_cast<size_t>(n));
  }
  ::close(fd);
  return text;
}

StatusOr<OutputKind> CheckOutputPath(const std::string& path,
                                     const std::vector<std::string>& inputs,
                                     bool regular_only) {
  StatusOr<Resolved> r = Resolve(path);
  if (!r.ok()) return r.status();
  if (regular_only && r->kind == OutputKind::kWriteThrough)
    return InvalidArgumentError(
        path +
        ": expected a regular file (a device or a FIFO cannot be "
        "read back)");
  if (r->kind == OutputKind::kRegular) {
    for (const std::string& in : inputs) {
      struct stat st;
      if (::stat(in.c_str(), &st) == 0 && Identity(st) == r->identity)
        return InvalidArgumentError(path + ": is the input " + in +
                                    "; name another output file");
    }
  }
  return r->kind;
}

bool SameOutputFile(const std::string& a, const std::string& b) {
  StatusOr<Resolved> ra = Resolve(a), rb = Resolve(b);
  return ra.ok() && rb.ok() && ra->identity == rb->identity;
}

struct OutputSet::Entry {
  std::string target;     // resolved
  std::string identity;   // Resolved::identity
  std::string temporary;  // empty for write-through outputs
  std::string contents;   // write-through outputs only, written at Commit
  bool append = false;
  bool committed = false;
};

OutputSet::OutputSet() = default;

OutputSet::~OutputSet() {
  for (const auto& e : entries_) {
    if (!e->committed && !e->temporary.empty()) ::unlink(e->temporary.c_str());
  }
}

Status OutputSet::Add(const std::string& path, const std::string& contents) {
  StatusOr<Resolved> r = Resolve(path);
  if (!r.ok()) return r.status();
  for (const auto& e : entries_) {
    if (e->identity == r->identity)
      return InvalidArgumentError(path + ": named twice as an output");
  }
  auto entry = std::make_unique<Entry>();
  entry->target = r->path;
  entry->identity = r->identity;
  entry->append = r->append;
  if (r->kind == OutputKind::kWriteThrough) {
    entry->contents = contents;
    entries_.push_back(std::move(entry));
    return Status::Ok();
  }
  // A short fixed prefix: a name near NAME_MAX must not fail only here.
  std::string name = FolderOf(r->path) + "/.tebvs-XXXXXX";
  std::vector<char> templ(name.begin(), name.end());
  templ.push_back('\0');
  const int fd = ::mkstemp(templ.data());
  if (fd < 0)
    return InternalError(path + ": cannot create a file beside it: " + Errno());
  entry->temporary = templ.data();
  entries_.push_back(std::move(entry));  // removed on failure from here on
  Status s = WriteAll(fd, contents, path);
  if (s.ok() && ::fchmod(fd, r->mode) != 0)
    s = InternalError(path + ": cannot set its mode: " + Errno());
  if (s.ok() && ::fsync(fd) != 0)
    s = InternalError(path + ": write failed: " + Errno());
  if (::close(fd) != 0 && s.ok())
    s = InternalError(path + ": write failed: " + Errno());
  return s;
}

Status OutputSet::Commit() {
  // Devices and FIFOs first: they are the outputs that can still fail (a full
  // device, a reader that went away), and nothing has been renamed yet then.
  for (const auto& e : entries_) {
    if (!e->temporary.empty()) continue;
    const int fd = ::open(e->target.c_str(), O_WRONLY | O_CLOEXEC | O_NOCTTY |
                                                 (e->append ? O_APPEND : 0));
    if (fd < 0)
      return InternalError(e->target + ": cannot open for writing: " + Errno());
    Status s = WriteAll(fd, e->contents, e->target);
    ::close(fd);
    if (!s.ok()) return s;
    e->committed = true;
  }
  // Then the renames, which fail only if the folder changed under us (a
  // failed later rename cannot undo an earlier one).
  for (const auto& e : entries_) {
    if (e->temporary.empty()) continue;
    if (::rename(e->temporary.c_str(), e->target.c_str()) != 0)
      return InternalError(e->target +
                           ": cannot move the new file into place: " + Errno());
    e->committed = true;
    const int dir = ::open(FolderOf(e->target).c_str(), O_RDONLY | O_CLOEXEC);
    if (dir >= 0) {
      ::fsync(dir);  // the rename itself on disk; best effort
      ::close(dir);
    }
  }
  return Status::Ok();
}

Status WriteFileAtomically(const std::string& path,
                           const std::string& contents) {
  OutputSet out;
  if (Status s = out.Add(path, contents); !s.ok()) return s;
  return out.Commit();
}

std::string ClipForMessage(const std::string& text, size_t max_chars) {
  if (text.size() <= max_chars) return text;
  return text.substr(0, max_chars) + "... (" +
         std::to_string(text.size() - max_chars) + " more characters)";
}

}  // namespace tebvs
