#include "orfield/io/kitti_sequence.hpp"

#include <cmath>
#include <cstdio>
#include <sstream>

#include "text_parse.hpp"

namespace orfield::io {
namespace {

std::string where(const std::filesystem::path& file, std::size_t line) {
  return file.string() + ":" + std::to_string(line);
}

core::Status parseNumbers(const std::vector<std::string_view>& fields, std::size_t first,
                          std::size_t count, double* out, const std::filesystem::path& file,
                          std::size_t line) {
  if (fields.size() < first + count) {
    return core::parseError(where(file, line) + ": expected " + std::to_string(count) +
                            " numbers, found " + std::to_string(fields.size() - first));
  }
  for (std::size_t k = 0; k < count; ++k) {
    if (!detail::parseDouble(fields[first + k], &out[k]) || !std::isfinite(out[k])) {
      return core::parseError(where(file, line) + ": '" + std::string(fields[first + k]) +
                              "' is not a finite number");
    }
  }
  return core::Status::ok();
}

// A pose's rotation must be a rotation: orthonormal (R^T R = I) and right-handed (det +1), to
// 1e-3 (KITTI's poses are within 2e-6). A singular matrix (12 zeros) or a scaled one would give
// NaN or skewed poses downstream.
core::Status checkRigid(const Eigen::Matrix4d& m, const std::filesystem::path& file,
                        std::size_t line) {
  constexpr double kTolerance = 1e-3;
  const Eigen::Matrix3d r = m.topLeftCorner<3, 3>();
  const double orthonormality =
      (r.transpose() * r - Eigen::Matrix3d::Identity()).cwiseAbs().maxCoeff();
  const double det = r.determinant();
  if (orthonormality <= kTolerance && std::abs(det - 1.0) <= kTolerance) return core::Status::ok();
  char buf[160];
  std::snprintf(buf, sizeof buf,
                ": the pose's rotation is not a rotation (determinant %.6g, max |R^T R - I| = "
                "%.3g; a rigid transform needs 1 and 0 within 1e-3)",
                det, orthonormality);
  return core::parseError(where(file, line) + buf);
}

// Coordinates beyond kMaxPlausibleCoordinate_m (1e300 parses as a finite number) are an error:
// squared distances overflow to inf and every grid index downstream is garbage.
core::Status checkPlausible(const double* v, std::size_t count, const char* what,
                            const std::filesystem::path& file, std::size_t line) {
  for (std::size_t k = 0; k < count; ++k) {
    if (std::abs(v[k]) <= kMaxPlausibleCoordinate_m) continue;
    char buf[200];
    std::snprintf(buf, sizeof buf,
                  ": %s %.6g m is not a plausible coordinate (|value| <= %.0e m, the local frame "
                  "of scan 0)",
                  what, v[k], kMaxPlausibleCoordinate_m);
    return core::parseError(where(file, line) + buf);
  }
  return core::Status::ok();
}

std::string num(double v) {
  char buf[64];
  std::snprintf(buf, sizeof(buf), "%.12e", v);
  return buf;
}

}  // namespace

KittiCalib kittiOdometryCalib() {
  KittiCalib c;
  Eigen::Matrix<double, 3, 4> p0;
  p0 << 7.188560e+02, 0, 6.071928e+02, 0, 0, 7.188560e+02, 1.852157e+02, 0, 0, 0, 1, 0;
  Eigen::Matrix<double, 3, 4> p1 = p0;
  p1(0, 3) = -3.861448e+02;
  Eigen::Matrix<double, 3, 4> p2 = p0;
  p2(0, 3) = 4.538225e+01;
  p2(1, 3) = -1.130887e-01;
  p2(2, 3) = 3.779761e-03;
  Eigen::Matrix<double, 3, 4> p3 = p0;
  p3(0, 3) = -3.372877e+02;
  p3(1, 3) = 2.369057e+00;
  p3(2, 3) = 4.915215e-03;
  Eigen::Matrix<double, 3, 4> tr;
  tr << 4.276802385584e-04, -9.999672484946e-01, -8.084491683471e-03, -1.198459927713e-02,
      -7.210626507497e-03, 8.081198471645e-03, -9.999413164504e-01, -5.403984729748e-02,
      9.999738645903e-01, 4.859485810390e-04, -7.206933692422e-03, -2.921968648686e-01;
  c.matrices = {{"P0", p0}, {"P1", p1}, {"P2", p2}, {"P3", p3}, {"Tr", tr}};
  c.tr.topRows<3>() = tr;
  return c;
}

core::Expected<KittiCalib> readCalib(const std::filesystem::path& file) {
  auto text = detail::readWholeFile(file);
  if (!text) return text.status();
  KittiCalib calib;
  core::Status st = detail::forEachLine(*text, [&](std::size_t line, std::string_view l) {
    const auto colon = l.find(':');
    if (colon == std::string_view::npos) {
      return core::parseError(where(file, line) + ": expected 'KEY: 12 numbers'");
    }
    std::string key(l.substr(0, colon));
    while (!key.empty() && key.back() == ' ') key.pop_back();
    const auto fields = detail::splitFields(l.substr(colon + 1));
    double v[12];
    ORFIELD_RETURN_IF_ERROR(parseNumbers(fields, 0, 12, v, file, line));
    Eigen::Matrix<double, 3, 4> m;
    for (int r = 0; r < 3; ++r)
      for (int c = 0; c < 4; ++c) m(r, c) = v[r * 4 + c];
    calib.matrices[key] = m;
    return core::Status::ok();
  });
  if (!st) return st;
  auto it = calib.matrices.find("Tr");
  if (it == calib.matrices.end()) {
    return core::parseError(file.string() + ": no 'Tr:' line (velodyne -> camera 0 transform)");
  }
  calib.tr.topRows<3>() = it->second;
  if (std::abs(calib.tr.topLeftCorner<3, 3>().determinant() - 1.0) > 0.05) {
    return core::parseError(file.string() + ": Tr's rotation has determinant " +
                            std::to_string(calib.tr.topLeftCorner<3, 3>().determinant()) +
                            ", not a rotation");
  }
  return calib;
}

core::Expected<std::vector<Eigen::Matrix4d>> readPoses(const std::filesystem::path& file) {
  auto text = detail::readWholeFile(file);
  if (!text) return text.status();
  std::vector<Eigen::Matrix4d> poses;
  poses.reserve(text->size() / 100);
  core::Status st = detail::forEachLine(*text, [&](std::size_t line, std::string_view l) {
    const auto fields = detail::splitFields(l);
    if (fields.size() != 12) {
      return core::parseError(where(file, line) + ": expected 12 numbers (3x4 pose), found " +
                              std::to_string(fields.size()));
    }
    double v[12];
    ORFIELD_RETURN_IF_ERROR(parseNumbers(fields, 0, 12, v, file, line));
    Eigen::Matrix4d m = Eigen::Matrix4d::Identity();
    for (int r = 0; r < 3; ++r)
      for (int c = 0; c < 4; ++c) m(r, c) = v[r * 4 + c];
    ORFIELD_RETURN_IF_ERROR(checkRigid(m, file, line));
    const double t[3] = {v[3], v[7], v[11]};
    ORFIELD_RETURN_IF_ERROR(checkPlausible(t, 3, "translation", file, line));
    poses.push_back(m);
    return core::Status::ok();
  });
  if (!st) return st;
  if (poses.empty()) return core::parseError(file.string() + ": no poses");
  return poses;
}

core::Expected<std::vector<double>> readTimes(const std::filesystem::path& file) {
  auto text = detail::readWholeFile(file);
  if (!text) return text.status();
  std::vector<double> times;
  core::Status st = detail::forEachLine(*text, [&](std::size_t line, std::string_view l) {
    const auto fields = detail::splitFields(l);
    double t = 0;
    ORFIELD_RETURN_IF_ERROR(parseNumbers(fields, 0, 1, &t, file, line));
    if (!times.empty() && t < times.back()) {
      return core::parseError(where(file, line) + ": time " + std::to_string(t) +
                              " s is before the previous one " + std::to_string(times.back()));
    }
    times.push_back(t);
    return core::Status::ok();
  });
  if (!st) return st;
  if (times.empty()) return core::parseError(file.string() + ": no times");
  return times;
}

core::Expected<core::Path> readGuidance(const std::filesystem::path& file) {
  auto text = detail::readWholeFile(file);
  if (!text) return text.status();
  core::Path route;
  core::Status st = detail::forEachLine(*text, [&](std::size_t line, std::string_view l) {
    const auto fields = detail::splitFields(l);
    if (fields.size() != 3 && fields.size() != 2) {
      return core::parseError(where(file, line) + ": expected 'x y 0', found " +
                              std::to_string(fields.size()) + " fields");
    }
    double v[3] = {0, 0, 0};
    ORFIELD_RETURN_IF_ERROR(parseNumbers(fields, 0, fields.size(), v, file, line));
    ORFIELD_RETURN_IF_ERROR(checkPlausible(v, fields.size(), "route point coordinate", file, line));
    const Eigen::Vector2d p(v[0], v[1]);
    if (!route.points.empty() && (p - route.points.back()).norm() > kMaxGuidanceSegment_m) {
      char buf[220];
      std::snprintf(buf, sizeof buf,
                    ": route vertex %zu (%.3f, %.3f) is %.1f m from the previous one, more than "
                    "%.0f m (guidance_osm.txt is sampled every 0.5 m): a far-off vertex?",
                    route.points.size(), p.x(), p.y(), (p - route.points.back()).norm(),
                    kMaxGuidanceSegment_m);
      return core::parseError(where(file, line) + buf);
    }
    route.points.push_back(p);
    return core::Status::ok();
  });
  if (!st) return st;
  if (route.points.size() < 2) {
    return core::parseError(file.string() + ": a route needs at least 2 points, found " +
                            std::to_string(route.points.size()));
  }
  return route;
}

std::vector<core::Pose3> cameraToLidarPoses(const std::vector<Eigen::Matrix4d>& camera,
                                            const Eigen::Matrix4d& tr) {
  std::vector<core::Pose3> out;
  out.reserve(camera.size());
  if (camera.empty()) return out;
  const Eigen::Matrix4d tr_inv = tr.inverse();
  const Eigen::Matrix4d p0_inv = camera.front().inverse();
  for (const auto& p : camera) {
    Eigen::Matrix4d m = tr_inv * p0_inv * p * tr;
    core::Pose3 pose = core::Pose3::Identity();
    // Re-orthonormalise: KITTI's Tr is not exactly a rotation.
    Eigen::JacobiSVD<Eigen::Matrix3d> svd(m.topLeftCorner<3, 3>(),
                                          Eigen::ComputeFullU | Eigen::ComputeFullV);
    pose.linear() = svd.matrixU() * svd.matrixV().transpose();
    pose.translation() = m.topRightCorner<3, 1>();
    out.push_back(pose);
  }
  return out;
}

std::vector<Eigen::Matrix4d> lidarToCameraPoses(const std::vector<core::Pose3>& lidar,
                                                const Eigen::Matrix4d& tr) {
  std::vector<Eigen::Matrix4d> out;
  out.reserve(lidar.size());
  if (lidar.empty()) return out;
  const Eigen::Matrix4d tr_inv = tr.inverse();
  const Eigen::Matrix4d l0_inv = lidar.front().inverse().matrix();
  for (const auto& l : lidar) out.push_back(tr * l0_inv * l.matrix() * tr_inv);
  return out;
}

std::string formatPoses(const std::vector<Eigen::Matrix4d>& camera) {
  std::string out;
  out.reserve(camera.size() * 12 * 20);
  for (const auto& m : camera) {
    for (int r = 0; r < 3; ++r)
      for (int c = 0; c < 4; ++c) {
        out += num(m(r, c));
        out += (r == 2 && c == 3) ? '\n' : ' ';
      }
  }
  return out;
}

std::string formatCalib(const KittiCalib& calib) {
  std::string out;
  for (const char* key : {"P0", "P1", "P2", "P3"}) {
    auto it = calib.matrices.find(key);
    if (it == calib.matrices.end()) continue;
    out += std::string(key) + ":";
    for (int r = 0; r < 3; ++r)
      for (int c = 0; c < 4; ++c) out += " " + num(it->second(r, c));
    out += "\n";
  }
  out += "Tr:";
  for (int r = 0; r < 3; ++r)
    for (int c = 0; c < 4; ++c) out += " " + num(calib.tr(r, c));
  out += "\n";
  return out;
}

std::string formatTimes(const std::vector<double>& times_s) {
  std::string out;
  char buf[64];
  for (double t : times_s) {
    std::snprintf(buf, sizeof(buf), "%.6e\n", t);
    out += buf;
  }
  return out;
}

std::string formatGuidance(const core::Path& route) {
  std::string out;
  char buf[96];
  for (const auto& p : route.points) {
    std::snprintf(buf, sizeof(buf), "%.17g %.17g 0.0\n", p.x(), p.y());
    out += buf;
  }
  return out;
}

}  // namespace orfield::io
