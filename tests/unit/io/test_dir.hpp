// A fresh temporary folder per test, removed afterwards.
#pragma once

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <random>
#include <string>

namespace orfield_test {

inline std::filesystem::path freshDir(const std::string& name) {
  std::random_device rd;
  auto dir =
      std::filesystem::temp_directory_path() / ("orfield_" + name + "_" + std::to_string(rd()));
  std::filesystem::create_directories(dir);
  return dir;
}

inline void writeText(const std::filesystem::path& file, const std::string& text) {
  std::filesystem::create_directories(file.parent_path());
  std::ofstream(file, std::ios::binary) << text;
}

}  // namespace orfield_test
