#include "orfield/pipeline/records/run_folder.hpp"

#include <ctime>

namespace fs = std::filesystem;

namespace orfield::pipeline {

core::Expected<fs::path> createRunFolder(const fs::path& base, const std::string& name) {
  std::error_code ec;
  fs::create_directories(base, ec);
  if (ec) return core::ioError("cannot create " + base.string() + ": " + ec.message());
  const std::time_t now = std::time(nullptr);
  std::tm tm{};
  localtime_r(&now, &tm);
  char stamp[32];
  std::strftime(stamp, sizeof(stamp), "%Y%m%d-%H%M%S", &tm);
  fs::path dir = base / (std::string(stamp) + "_" + name);
  for (int i = 1; fs::exists(dir); ++i) {
    dir = base / (std::string(stamp) + "_" + name + "_" + std::to_string(i));
  }
  fs::create_directories(dir, ec);
  if (ec) return core::ioError("cannot create " + dir.string() + ": " + ec.message());
  const fs::path latest = base / "latest";
  const fs::path tmp = base / ("latest.tmp." + dir.filename().string());
  fs::remove(tmp, ec);
  fs::create_directory_symlink(dir.filename(), tmp, ec);
  if (!ec) fs::rename(tmp, latest, ec);  // atomic replace of the link
  if (ec)
    return core::ioError("cannot point " + latest.string() + " at " + dir.string() + ": " +
                         ec.message());
  return dir;
}

fs::path latestRunTarget(const fs::path& base) {
  std::error_code ec;
  const fs::path target = fs::read_symlink(base / "latest", ec);
  return ec ? fs::path() : target;
}

core::Status discardRunFolder(const fs::path& base, const fs::path& dir,
                              const fs::path& previous_latest) {
  std::error_code ec;
  fs::remove_all(dir, ec);
  if (ec) return core::ioError("cannot remove " + dir.string() + ": " + ec.message());
  const fs::path latest = base / "latest";
  fs::remove(latest, ec);
  if (previous_latest.empty()) return core::Status::ok();
  fs::create_directory_symlink(previous_latest, latest, ec);
  if (ec)
    return core::ioError("cannot point " + latest.string() + " back at " +
                         previous_latest.string() + ": " + ec.message());
  return core::Status::ok();
}

}  // namespace orfield::pipeline
