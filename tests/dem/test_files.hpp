#pragma once
// Helpers for the dem tests: a scratch directory per test and file writing.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <string>

namespace polyseg::dem::testing {

/// A fresh directory under the system temp folder, named after the running test.
inline std::filesystem::path scratch_directory() {
  const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
  const auto path = std::filesystem::temp_directory_path() / "polyseg_dem_tests" /
                    (std::string(info->test_suite_name()) + "." + info->name());
  std::filesystem::remove_all(path);
  std::filesystem::create_directories(path);
  return path;
}

inline std::filesystem::path write_file(const std::filesystem::path& path,
                                        const std::string& text) {
  std::ofstream(path) << text;
  return path;
}

}  // namespace polyseg::dem::testing
