// FolderLock: one writer per run folder. An exclusive advisory lock (flock) on <dir>/.lock, held
// while the lock object lives and released by the kernel when the process dies (a killed run can
// be resumed at once). The file records the holder (pid, host, start time) so that a refused
// second writer can name it.
#pragma once

#include <filesystem>
#include <string>

#include "orfield/core/expected.hpp"
#include "orfield/export.hpp"

namespace orfield::pipeline {

class ORFIELD_API FolderLock {
 public:
  // Fails with kFailedPrecondition naming the holder when another process holds the folder.
  static core::Expected<FolderLock> acquire(const std::filesystem::path& dir);

  FolderLock(FolderLock&& other) noexcept;
  FolderLock& operator=(FolderLock&& other) noexcept;
  FolderLock(const FolderLock&) = delete;
  FolderLock& operator=(const FolderLock&) = delete;
  ~FolderLock();

 private:
  explicit FolderLock(int fd) : fd_(fd) {}
  int fd_ = -1;
};

}  // namespace orfield::pipeline
