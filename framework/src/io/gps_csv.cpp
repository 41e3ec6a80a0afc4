#include "orfield/io/gps_csv.hpp"

#include <cmath>

#include "text_parse.hpp"

namespace orfield::io {

core::Expected<std::vector<GpsSample>> readGpsCsv(const std::filesystem::path& file) {
  auto text = detail::readWholeFile(file);
  if (!text) return text.status();
  std::vector<GpsSample> out;
  core::Status st = detail::forEachLine(*text, [&](std::size_t line, std::string_view l) {
    const auto fields = detail::splitFields(l, ',');
    const std::string at = file.string() + ":" + std::to_string(line);
    if (fields.size() < 3) {
      return core::parseError(at + ": expected 'time,lat,lon[,alt,...]', found " +
                              std::to_string(fields.size()) + " fields");
    }
    double v[4] = {0, 0, 0, 0};
    const std::size_t n = std::min<std::size_t>(fields.size(), 4);
    for (std::size_t k = 0; k < n; ++k) {
      if (!detail::parseDouble(fields[k], &v[k]) || !std::isfinite(v[k])) {
        return core::parseError(at + ": field " + std::to_string(k + 1) + " '" +
                                std::string(fields[k]) + "' is not a finite number");
      }
    }
    if (v[1] < -90.0 || v[1] > 90.0) {
      return core::parseError(at + ": latitude " + std::to_string(v[1]) +
                              " deg is outside [-90, 90]");
    }
    if (v[2] < -180.0 || v[2] > 180.0) {
      return core::parseError(at + ": longitude " + std::to_string(v[2]) +
                              " deg is outside [-180, 180]");
    }
    out.push_back({v[0], v[1], v[2], v[3]});
    return core::Status::ok();
  });
  if (!st) return st;
  if (out.empty()) return core::parseError(file.string() + ": no GPS samples");
  return out;
}

}  // namespace orfield::io
