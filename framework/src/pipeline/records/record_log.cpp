// The non-generic half of the record log (record_log.hpp): reading lines, appending, writing the
// files atomically and the merge's check that no shard is still written.
#include "orfield/pipeline/records/record_log.hpp"

#include "orfield/io/atomic_file.hpp"

namespace fs = std::filesystem;

namespace orfield::pipeline {

core::Expected<std::vector<std::string>> readLogLines(const fs::path& file) {
  std::vector<std::string> lines;
  std::error_code ec;
  if (!fs::exists(file, ec)) return lines;
  std::ifstream in(file);
  if (!in) return core::ioError(file.string() + ": cannot open");
  for (std::string line; std::getline(in, line);) {
    if (!line.empty()) lines.push_back(std::move(line));
  }
  return lines;
}

core::Status LogAppender::open(const fs::path& dir, const std::vector<std::string>& files) {
  dir_ = dir;
  out_.clear();
  for (const std::string& name : files) {
    out_.push_back(std::make_unique<std::ofstream>(dir / name, std::ios::app));
    if (!*out_.back()) return core::ioError(dir.string() + ": cannot append " + name);
  }
  return core::Status::ok();
}

core::Status LogAppender::write(const std::vector<std::string>& texts) {
  if (texts.size() != out_.size())
    return core::internalError(dir_.string() + ": the record log is not open for appending");
  bool ok = true;
  for (std::size_t k = 0; k < texts.size(); ++k) {
    *out_[k] << texts[k] << std::flush;
    ok = ok && static_cast<bool>(*out_[k]);
  }
  if (!ok) return core::ioError(dir_.string() + ": writing the records failed");
  return core::Status::ok();
}

void LogAppender::close() {
  for (auto& out : out_) out->close();
  out_.clear();
}

core::Status writeLogFiles(const fs::path& dir, const std::vector<std::string>& files,
                           const std::vector<std::string>& texts) {
  for (std::size_t k = 0; k < files.size() && k < texts.size(); ++k) {
    ORFIELD_RETURN_IF_ERROR(io::writeFileAtomic(dir / files[k], texts[k]));
  }
  return core::Status::ok();
}

core::Status checkShardsIdle(const std::vector<fs::path>& dirs, const fs::path& out_dir) {
  for (const fs::path& dir : dirs) {
    std::error_code ec;
    if (!fs::is_directory(dir, ec) || fs::equivalent(dir, out_dir, ec)) continue;
    auto shard_lock = FolderLock::acquire(dir);  // a read-only shard cannot be locked: fine
    if (!shard_lock && shard_lock.status().code() == core::StatusCode::kFailedPrecondition)
      return shard_lock.status().withContext("merge: a shard is still running");
  }
  return core::Status::ok();
}

}  // namespace orfield::pipeline
