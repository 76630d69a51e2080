#include "catchopt/core/checked_output.hpp"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <atomic>
#include <cerrno>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <iostream>

#include "catchopt/core/error.hpp"
#include "catchopt/core/message_text.hpp"

namespace catchopt {

namespace {

std::atomic<bool> symlinks_allowed{false};

[[noreturn]] void fail(const std::string& path, const std::string& problem) {
  throw InputError(escapedText(path, 200) + ": " + problem);
}

std::string reason(int error_number) { return std::strerror(error_number); }

// Writes all of bytes to fd; false (errno set) on the first failed write.
bool writeAll(int fd, std::string_view bytes) {
  while (!bytes.empty()) {
    const ssize_t written = ::write(fd, bytes.data(), bytes.size());
    if (written < 0) {
      if (errno == EINTR) continue;
      return false;
    }
    bytes.remove_prefix(static_cast<std::size_t>(written));
  }
  return true;
}

// A device, a pipe or a socket already at path: written in place (there is
// nothing to rename over), every write checked.
void writeInPlace(const std::string& path, std::string_view bytes) {
  const int fd = ::open(path.c_str(), O_WRONLY | O_CLOEXEC);
  if (fd < 0) fail(path, "cannot open for writing: " + reason(errno));
  const bool ok = writeAll(fd, bytes);
  const int write_error = errno;
  if (::close(fd) != 0 && ok) fail(path, "cannot write: " + reason(errno));
  if (!ok) fail(path, "cannot write: " + reason(write_error));
}

}  // namespace

void setSymlinkOutputAllowed(bool allowed) { symlinks_allowed = allowed; }
bool symlinkOutputAllowed() { return symlinks_allowed; }

void writeFileAtomically(const std::string& path, std::string_view bytes) {
  if (path.empty()) throw InputError("output path is empty");
  std::string target = path;
  struct stat info {};
  if (::lstat(path.c_str(), &info) == 0) {
    if (S_ISLNK(info.st_mode)) {
      if (!symlinkOutputAllowed()) fail(path, "is a symbolic link; refused as an output path (--allow-symlinks allows it)");
      std::error_code error;
      target = std::filesystem::weakly_canonical(path, error).string();
      if (error) fail(path, "cannot resolve the symbolic link: " + error.message());
      if (::stat(target.c_str(), &info) != 0) info.st_mode = S_IFREG;
    }
    if (S_ISDIR(info.st_mode)) fail(path, "is a folder, expected a file name");
    if (!S_ISREG(info.st_mode)) return writeInPlace(target, bytes);
  }
  const std::filesystem::path folder = std::filesystem::path(target).parent_path();
  std::string temporary = (folder.empty() ? std::string(".") : folder.string()) + "/.catchopt-XXXXXX";
  const int fd = ::mkstemp(temporary.data());
  if (fd < 0) fail(path, "cannot create a file in its folder: " + reason(errno));
  // mkstemp creates mode 0600; an output file gets the usual 0666 & ~umask.
  const mode_t mask = ::umask(0);
  ::umask(mask);
  (void)::fchmod(fd, 0666 & ~mask);
  const bool ok = writeAll(fd, bytes);
  const int write_error = errno;
  const bool closed = ::close(fd) == 0;
  const int close_error = errno;
  if (!ok || !closed) {
    ::unlink(temporary.c_str());
    fail(path, "cannot write: " + reason(ok ? close_error : write_error));
  }
  if (::rename(temporary.c_str(), target.c_str()) != 0) {
    const int rename_error = errno;
    ::unlink(temporary.c_str());
    fail(path, "cannot move the written file into place: " + reason(rename_error));
  }
}

void makeOutputFolder(const std::string& folder) {
  if (folder.empty()) throw InputError("output folder is empty");
  std::error_code error;
  const auto status = std::filesystem::symlink_status(folder, error);
  if (!error && std::filesystem::is_symlink(status) && !symlinkOutputAllowed()) {
    fail(folder, "is a symbolic link; refused as an output folder (--allow-symlinks allows it)");
  }
  error.clear();
  if (std::filesystem::is_directory(folder, error)) return;
  if (std::filesystem::exists(folder, error)) fail(folder, "exists and is not a folder");
  error.clear();
  std::filesystem::create_directories(folder, error);
  if (error) fail(folder, "cannot create the folder: " + error.message());
}

void CheckedOutputFile::commit() { writeFileAtomically(path_, buffer_.view()); }

void flushStandardOutput() {
  std::cout.flush();
  const bool stream_failed = !std::cout;
  errno = 0;
  const bool flush_failed = std::fflush(stdout) != 0;
  const int flush_error = errno;
  if (stream_failed || flush_failed || std::ferror(stdout)) {
    std::cout.clear();
    std::clearerr(stdout);
    throw InputError(std::string("cannot write the standard output") +
                     (flush_error != 0 ? ": " + reason(flush_error) : std::string()));
  }
}

}  // namespace catchopt
