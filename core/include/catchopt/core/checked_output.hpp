#pragma once
// Every file the program writes goes through writeFileAtomically (or a
// CheckedOutputFile, which buffers and then calls it): the bytes go to a
// temporary file in the target's folder, every write and the close are
// checked, and the temporary file is renamed into place. A failed write (a
// full disk, a read-only folder) leaves the old file or nothing, never a
// truncated file, and is an InputError naming the path and the reason.
//
// Output paths that are symbolic links are refused (a link planted at an
// output path would otherwise redirect the write) unless
// setSymlinkOutputAllowed(true) (the CLI's --allow-symlinks) is in force.
// An existing device or pipe (/dev/null, /dev/stdout, a FIFO) is written
// directly, every write still checked.

#include <sstream>
#include <string>
#include <string_view>

namespace catchopt {

/// Whether output paths (files and folders) may be symbolic links; false by default.
void setSymlinkOutputAllowed(bool allowed);
bool symlinkOutputAllowed();

/// Writes bytes to path through a temporary file and a rename; throws InputError.
void writeFileAtomically(const std::string& path, std::string_view bytes);

/// Creates folder (and its parents) for output; throws InputError when it
/// cannot, when it names a file, or when it is a symbolic link (unless allowed).
void makeOutputFolder(const std::string& folder);

/// A text file assembled in memory and written by commit() through
/// writeFileAtomically. Nothing is written unless commit() is called.
class CheckedOutputFile {
 public:
  explicit CheckedOutputFile(std::string path) : path_(std::move(path)) {}
  std::ostream& stream() { return buffer_; }
  const std::string& path() const { return path_; }
  void commit();

 private:
  std::string path_;
  std::ostringstream buffer_;
};

/// Flushes std::cout and C's stdout; throws InputError("cannot write the
/// standard output: <reason>") when a write to it failed (a full device, a closed pipe).
void flushStandardOutput();

}  // namespace catchopt
