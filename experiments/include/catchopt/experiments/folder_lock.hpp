#pragma once
// FolderLock: one writer per result folder. A sweep (or a merge into a
// folder) holds an exclusive flock(2) on DIR/.catchopt.lock for its whole
// run; the file names the holder's pid. The kernel drops the lock when the
// holder exits in any way (a SIGKILL too), so a stale lock never blocks a
// --resume, while a second writer is refused at once.

#include <string>

namespace catchopt::experiments {

class FolderLock {
 public:
  /// Creates the folder if needed and takes the lock; throws InputError
  /// "DIR is in use by another catchopt run (pid P)" when it is held.
  explicit FolderLock(const std::string& folder);
  ~FolderLock();
  FolderLock(const FolderLock&) = delete;
  FolderLock& operator=(const FolderLock&) = delete;

 private:
  int fd_ = -1;
};

}  // namespace catchopt::experiments
