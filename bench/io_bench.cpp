// KITTI readers: velodyne .bin throughput (target >= 500 MB/s on one core) and poses.txt.
#include <benchmark/benchmark.h>

#include <filesystem>
#include <fstream>
#include <random>

#include "orfield/io/kitti_scan.hpp"
#include "orfield/io/kitti_sequence.hpp"

namespace {

// A synthetic scan of KITTI size (124 668 points, 1.99 MB) in the temp folder, written once.
std::filesystem::path scanFile() {
  static const std::filesystem::path file = [] {
    auto f = std::filesystem::temp_directory_path() / "orfield_io_bench_scan.bin";
    orfield::core::PointCloud c;
    c.points.resize(124668);
    std::mt19937 rng(1);
    std::uniform_real_distribution<float> u(-50.f, 50.f);
    for (auto& p : c.points) p = {u(rng), u(rng), u(rng) * 0.05f, 0.3f};
    std::ofstream(f, std::ios::binary) << orfield::io::encodeVelodyneBin(c);
    return f;
  }();
  return file;
}

void readVelodyneBin(benchmark::State& state) {
  const auto file = scanFile();
  const auto bytes = std::filesystem::file_size(file);
  for (auto _ : state) {
    auto cloud = orfield::io::readVelodyneBin(file);
    if (!cloud) state.SkipWithError(cloud.status().message().c_str());
    benchmark::DoNotOptimize(cloud);
  }
  state.SetBytesProcessed(static_cast<int64_t>(state.iterations() * bytes));
}
BENCHMARK(readVelodyneBin)->Name("io_readVelodyneBin/124668pts")->Unit(benchmark::kMicrosecond);

void readPoses(benchmark::State& state) {
  const auto file = std::filesystem::temp_directory_path() / "orfield_io_bench_poses.txt";
  std::vector<Eigen::Matrix4d> poses(4541, Eigen::Matrix4d::Identity());
  for (std::size_t i = 0; i < poses.size(); ++i) poses[i](2, 3) = 0.7 * static_cast<double>(i);
  std::ofstream(file) << orfield::io::formatPoses(poses);
  for (auto _ : state) {
    auto read = orfield::io::readPoses(file);
    benchmark::DoNotOptimize(read);
  }
}
BENCHMARK(readPoses)->Name("io_readPoses/4541")->Unit(benchmark::kMillisecond);

}  // namespace

BENCHMARK_MAIN();
