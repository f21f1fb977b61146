// Shared fixtures of the bench_lib tests: sample records and scratch directories.
#pragma once

#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

#include "records/record.h"

namespace pgb::bench::testing {

/// A fresh empty directory named after the running test, removed by the destructor.
class ScratchDir {
 public:
  ScratchDir() {
    const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
    path_ = std::filesystem::temp_directory_path() /
            ("pgb_bench_lib_" + std::string(info->test_suite_name()) + "_" + info->name() + "_" +
             std::to_string(::getpid()));
    std::filesystem::remove_all(path_);
    std::filesystem::create_directories(path_);
  }
  ~ScratchDir() { std::filesystem::remove_all(path_); }
  std::string str() const { return path_.string(); }
  std::string file(const std::string& name) const { return (path_ / name).string(); }

 private:
  std::filesystem::path path_;
};

inline std::string readFile(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

inline void writeFile(const std::string& path, const std::string& text) {
  std::ofstream(path, std::ios::binary) << text;
}

/// A successful run with every field set to a value that is easy to get wrong.
inline RunRecord sampleRecord(const std::string& scene = "book_03", int seed = 7,
                              const std::string& algorithm = "reconfiguration_chomp") {
  RunRecord r;
  r.scene = scene;
  r.task = TaskType::Book;
  r.seed = seed;
  r.algorithm = algorithm;
  r.protocol = Protocol::TimeMatched;
  r.alpha = 0.1;
  r.key = runKey(r.scene, r.seed, r.algorithm, r.protocol, r.alpha, "cfg0123456789abc");
  r.success = true;
  r.status = RunStatus::Ok;
  r.message = "";
  r.cost = {12.345678901234567, 1.0 / 3.0, 2.5e-7};
  r.grasp_pose = {0.52, -0.31, 3.0};
  r.trajectory.resize(3, 7);
  for (int i = 0; i < 3; ++i) {
    for (int k = 0; k < 7; ++k) r.trajectory(i, k) = 0.1 * i - 0.37 * k + 1e-9 * (i * 7 + k);
  }
  r.push_path = {{0.2, 0.0, 0.0}, {0.35, -0.1, 0.05}, {0.52, -0.31, 3.0}};
  r.iterations = 137;
  r.time_s = 3.75;
  r.restarts = 2;
  r.time = {2.5, 1.0, 0.25};
  r.options = {{"chomp", {{"iterations", 200}, {"lambda", 0.05}}}, {"name", "default"}};
  return r;
}

/// A failed run: status collision, costs undefined.
inline RunRecord failedRecord(const std::string& scene = "book_03", int seed = 7,
                              const std::string& algorithm = "pregrasp_chomp") {
  RunRecord r = sampleRecord(scene, seed, algorithm);
  r.success = false;
  r.status = RunStatus::Collision;
  r.message = "arm hits the shelf, at waypoint 4";
  r.cost = RunCost{};
  return r;
}

}  // namespace pgb::bench::testing
