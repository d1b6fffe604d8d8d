// Reading and writing files with the discipline of docs/formats.md ("Limits",
// "Outputs"): every read is capped, every write is all-or-nothing and never
// replaces what it must not (a device, a FIFO, a symbolic link, an input).
#ifndef TEBVS_CORE_FILE_IO_H_
#define TEBVS_CORE_FILE_IO_H_

#include <cstddef>
#include <memory>
#include <string>
#include <vector>

#include "tebvs/core/status.h"

namespace tebvs {

// The largest files tebvs reads (docs/formats.md, "Limits").
inline constexpr size_t kMaxJsonFileBytes = size_t{64} << 20;    // problems
inline constexpr size_t kMaxImageFileBytes = size_t{128} << 20;  // PGM images
inline constexpr size_t kMaxRowsFileBytes = size_t{256} << 20;   // sweep rows

// The whole file at `path`, at most `max_bytes` of it. NotFound when it cannot
// be opened ("<path>: cannot open <what>"); InvalidArgument for a directory or
// a longer file ("larger than the 64 MiB limit"). Devices and pipes are read
// too (capped the same way).
StatusOr<std::string> ReadFileLimited(const std::string& path, size_t max_bytes,
                                      const char* what = "file");

// What an output path is, followed through symbolic links.
enum class OutputKind {
  kNew,          // nothing there yet (its folder exists)
  kRegular,      // a regular file: replaced by rename
  kWriteThrough  // a character device or a FIFO: written in place
};

// Checks `path` as an output before any work is done. InvalidArgument for a
// directory, a block device, a socket, a dangling symbolic link, or the same
// file as one of `inputs` (device and inode); with `regular_only`, also for a
// device or a FIFO. NotFound for a missing folder (the file cannot be
// written: exit 1 in the commands).
StatusOr<OutputKind> CheckOutputPath(const std::string& path,
                                     const std::vector<std::string>& inputs,
                                     bool regular_only = false);

// Several outputs that land together or not at all. Add() writes each regular
// output to a unique temporary file beside its target (mkstemp, fsync);
// Commit() writes the devices and FIFOs through (the program's own stdout
// redirected to a file is appended to), then renames the regular outputs
// into place (a symbolic link is kept and its target replaced). Whatever was
// not committed is removed by the destructor, so a failure leaves the targets
// as they were.
class OutputSet {
 public:
  OutputSet();
  ~OutputSet();
  OutputSet(const OutputSet&) = delete;
  OutputSet& operator=(const OutputSet&) = delete;

  Status Add(const std::string& path, const std::string& contents);
  Status Commit();

 private:
  struct Entry;
  std::vector<std::unique_ptr<Entry>> entries_;
};

// Whether two output paths name one file (device and inode, or the same real
// folder and name for files not there yet).
bool SameOutputFile(const std::string& a, const std::string& b);

// One output: OutputSet with a single Add and Commit.
Status WriteFileAtomically(const std::string& path,
                           const std::string& contents);

// Clips `text` for an error message: at most `max_chars` characters, then
// "... (N more)". Messages never echo a whole 50 MB value.
std::string ClipForMessage(const std::string& text, size_t max_chars = 80);

}  // namespace tebvs

#endif  // TEBVS_CORE_FILE_IO_H_
