#include "orfield/io/atomic_file.hpp"

#include <unistd.h>

#include <cstdio>
#include <fstream>
#include <string>

namespace orfield::io {

core::Status writeFileAtomic(const std::filesystem::path& file, std::string_view content) {
  std::error_code ec;
  if (file.has_parent_path()) std::filesystem::create_directories(file.parent_path(), ec);
  if (ec)
    return core::ioError("cannot create directory " + file.parent_path().string() + ": " +
                         ec.message());
  std::filesystem::path tmp = file;
  tmp += ".tmp." + std::to_string(::getpid());
  {
    std::ofstream out(tmp, std::ios::binary | std::ios::trunc);
    if (!out) return core::ioError("cannot open " + tmp.string() + " for writing");
    out.write(content.data(), static_cast<std::streamsize>(content.size()));
    out.flush();
    if (!out) {
      std::filesystem::remove(tmp, ec);
      return core::ioError("write to " + tmp.string() + " failed (disk full?)");
    }
  }
  std::filesystem::rename(tmp, file, ec);
  if (ec) {
    // The rename's reason, before the clean-up's error code overwrites it ("Success").
    const std::string why = ec.message();
    std::filesystem::remove(tmp, ec);
    return core::ioError("cannot rename " + tmp.string() + " to " + file.string() + ": " + why);
  }
  return core::Status::ok();
}

}  // namespace orfield::io
