#include "catchopt/experiments/folder_lock.hpp"

#include <fcntl.h>
#include <pthread.h>
#include <sys/file.h>
#include <unistd.h>

#include <array>
#include <atomic>
#include <cerrno>
#include <cstring>
#include <filesystem>
#include <mutex>
#include <string>

#include "catchopt/core/error.hpp"

namespace catchopt::experiments {

namespace {

// The lock descriptors this process holds. flock(2) belongs to the open file
// description, which a fork shares: a sweep's worker would keep the folder
// locked after the sweep itself was killed, until the worker exits too (a
// SIGKILL-ed sweep's workers die by PR_SET_PDEATHSIG, but not at once), and
// a --resume right after the kill would be refused. The child handler of
// pthread_atfork closes every held lock in every forked child; lock-free
// slots, because a child may only run async-signal-safe code. A slot holds
// fd + 1 (0: empty, the zero-initialized state).
std::array<std::atomic<int>, 16> g_held_locks{};

void closeHeldLocksInChild() {
  for (auto& slot : g_held_locks) {
    const int fd = slot.exchange(0) - 1;
    if (fd >= 0) ::close(fd);
  }
}

void rememberHeldLock(int fd) {
  static std::once_flag registered;
  std::call_once(registered, [] { ::pthread_atfork(nullptr, nullptr, &closeHeldLocksInChild); });
  for (auto& slot : g_held_locks) {
    int empty = 0;
    if (slot.compare_exchange_strong(empty, fd + 1)) return;
  }
  // More than 16 folders locked at once: the extra one stays open in a
  // child, which only delays its release until the child exits.
}

void forgetHeldLock(int fd) {
  for (auto& slot : g_held_locks) {
    int held = fd + 1;
    if (slot.compare_exchange_strong(held, 0)) return;
  }
}

}  // namespace

FolderLock::FolderLock(const std::string& folder) {
  std::error_code error;
  std::filesystem::create_directories(folder, error);
  if (error) throw InputError(folder + ": cannot create the folder (" + error.message() + ")");
  const std::string path = (std::filesystem::path(folder) / ".catchopt.lock").string();
  // O_CLOEXEC: programs the sweep may exec do not keep the folder locked.
  fd_ = ::open(path.c_str(), O_RDWR | O_CREAT | O_CLOEXEC, 0644);
  if (fd_ < 0) throw InputError(path + ": cannot open the lock file (" + std::strerror(errno) + ")");
  if (::flock(fd_, LOCK_EX | LOCK_NB) != 0) {
    const int reason = errno;
    char holder[32] = {};
    const ssize_t n = ::pread(fd_, holder, sizeof holder - 1, 0);
    ::close(fd_);
    fd_ = -1;
    if (reason == EWOULDBLOCK) {
      std::string pid = n > 0 ? std::string(holder, static_cast<std::size_t>(n)) : "unknown";
      while (!pid.empty() && (pid.back() == '\n' || pid.back() == ' ')) pid.pop_back();
      throw InputError(folder + " is in use by another catchopt run (pid " + pid + "); wait for it or choose another --out");
    }
    throw InputError(path + ": cannot lock (" + std::strerror(reason) + ")");
  }
  rememberHeldLock(fd_);
  const std::string pid = std::to_string(::getpid()) + "\n";
  if (::ftruncate(fd_, 0) != 0 || ::pwrite(fd_, pid.data(), pid.size(), 0) != static_cast<ssize_t>(pid.size())) {
    // The lock holds without the pid; only the message of a refused writer is poorer.
  }
}

FolderLock::~FolderLock() {
  if (fd_ < 0) return;
  forgetHeldLock(fd_);
  ::close(fd_);  // closing releases the flock
}

}  // namespace catchopt::experiments
