// Capped reads and all-or-nothing writes (POSIX: open, mkstemp, fsync,
// rename).
#include "core/file_io.h"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <climits>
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
  std::string path;  // symbolic links followed
  OutputKind kind = OutputKind::kNew;
  mode_t mode = 0644;
};

StatusOr<Resolved> Resolve(const std::string& path) {
  if (path.empty()) return InvalidArgumentError("empty output file name");
  Resolved r;
  r.path = path;
  struct stat st;
  if (::lstat(path.c_str(), &st) != 0) {
    if (errno != ENOENT)
      return InvalidArgumentError(path + ": cannot write here: " + Errno());
    struct stat dir;
    const std::string folder = FolderOf(path);
    if (::stat(folder.c_str(), &dir) != 0 || !S_ISDIR(dir.st_mode))
      return NotFoundError(path + ": cannot open for writing (no folder " +
                           folder + ")");
    return r;
  }
  if (S_ISLNK(st.st_mode)) {
    char real[PATH_MAX];
    if (::realpath(path.c_str(), real) == nullptr)
      return InvalidArgumentError(path + ": a symbolic link to nothing (" +
                                  Errno() +
                                  "); name the file to write instead");
    r.path = real;
    if (::stat(real, &st) != 0)
      return InvalidArgumentError(path + ": cannot write here: " + Errno());
  }
  if (S_ISREG(st.st_mode)) {
    r.kind = OutputKind::kRegular;
    r.mode = st.st_mode & 07777;
  } else if (S_ISCHR(st.st_mode) || S_ISFIFO(st.st_mode)) {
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
    struct stat out;
    if (::stat(r->path.c_str(), &out) == 0) {
      for (const std::string& in : inputs) {
        struct stat st;
        if (::stat(in.c_str(), &st) == 0 && st.st_dev == out.st_dev &&
            st.st_ino == out.st_ino)
          return InvalidArgumentError(path + ": is the input " + in +
                                      "; name another output file");
      }
    }
  }
  return r->kind;
}

struct OutputSet::Entry {
  std::string target;     // resolved
  std::string temporary;  // empty for write-through outputs
  std::string contents;   // write-through outputs only, written at Commit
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
    if (e->target == r->path)
      return InvalidArgumentError(path + ": named twice as an output");
  }
  auto entry = std::make_unique<Entry>();
  entry->target = r->path;
  if (r->kind == OutputKind::kWriteThrough) {
    entry->contents = contents;
    entries_.push_back(std::move(entry));
    return Status::Ok();
  }
  std::string name =
      FolderOf(r->path) + "/." + BaseOf(r->path) + ".tebvs-XXXXXX";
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
  for (const auto& e : entries_) {
    if (!e->temporary.empty()) continue;
    const int fd = ::open(e->target.c_str(), O_WRONLY | O_CLOEXEC | O_NOCTTY);
    if (fd < 0)
      return InternalError(e->target + ": cannot open for writing: " + Errno());
    Status s = WriteAll(fd, e->contents, e->target);
    ::close(fd);
    if (!s.ok()) return s;
    e->committed = true;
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
