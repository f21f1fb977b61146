// Run directories between invocations: the lock, and what --resume compares.
#include "records/run_dir.h"

#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>

#include "core/error.h"
#include "fixtures.h"

namespace pgb::bench {
namespace {

using nlohmann::json;
using testing::ScratchDir;
using testing::writeFile;

std::string errorOf(const std::function<void()>& f) {
  try {
    f();
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

TEST(DirLock, ASecondHolderIsRefusedAtOnceAndTheFileGoesWithTheLock) {
  ScratchDir dir;
  const std::string file = DirLock::lockFile(dir.str());
  {
    const DirLock first(dir.str());
    EXPECT_TRUE(std::filesystem::exists(file));
    const std::string error = errorOf([&] { DirLock second(dir.str()); });
    EXPECT_EQ(error.rfind(dir.str() + ": in use by another pregrasp-bench process (pid " +
                              std::to_string(::getpid()) + " on ",
                          0),
              0u)
        << error;
    EXPECT_NE(error.find("): wait for it to end, or choose another directory"), std::string::npos)
        << error;
  }
  EXPECT_FALSE(std::filesystem::exists(file));
  // A lock file left by a process that died (the kernel dropped its lock) is taken over.
  writeFile(file, "pid 1 on elsewhere\n");
  const DirLock again(dir.str());
  EXPECT_TRUE(std::filesystem::exists(file));
}

TEST(OutputDir, AFileIsNoDirectory) {
  ScratchDir dir;
  writeFile(dir.file("f"), "x");
  EXPECT_EQ(errorOf([&] { requireOutputDir(dir.file("f"), "--out"); }),
            dir.file("f") + ": --out: expected a directory, got a regular file");
  EXPECT_EQ(errorOf([&] {
              createOutputDir(dir.file("f/sub"), "--out");
            }).rfind(dir.file("f/sub") + ": --out: cannot create the directory: ", 0),
            0u);
  EXPECT_TRUE(createOutputDir(dir.file("a/b"), "--out"));
  EXPECT_FALSE(createOutputDir(dir.file("a/b"), "--out"));
}

json manifest() {
  return {{"tool", "pregrasp-bench"},
          {"schema", 1},
          {"tool_version", "0.1.0"},
          {"git_sha", "aaaaaaaaaaaa"},
          {"config", {{"alpha", 0.5}, {"chomp", {{"lambda", 100}, {"n_points", 101}}}}},
          {"config_hash", "1111111111111111"},
          {"scene_files",
           {{{"name", "book_01"},
             {"path", "scenes/book_01.yaml"},
             {"hash", "0000000000000001"},
             {"urdf", "robots/herb.urdf"},
             {"urdf_hash", "0000000000000002"},
             {"seeds", "scenes/seeds/book_01.yaml"},
             {"seeds_hash", "0000000000000003"}},
            {{"name", "book_02"},
             {"path", "scenes/book_02.yaml"},
             {"hash", "0000000000000004"},
             {"urdf", "robots/herb.urdf"},
             {"urdf_hash", "0000000000000002"},
             {"seeds", "scenes/seeds/book_02.yaml"},
             {"seeds_hash", "0000000000000005"}}}}};
}

TEST(ResumeDifferences, EachDifferenceIsNamed) {
  const json old = manifest();
  EXPECT_TRUE(resumeDifferences(old, manifest(), false).empty());
  // Timestamps, hosts, argv and the like do not matter.
  json now = manifest();
  now["date"] = "2030-01-01T00:00:00Z";
  now["host"] = "elsewhere";
  EXPECT_TRUE(resumeDifferences(old, now, false).empty());

  now = manifest();
  now["config"]["chomp"]["lambda"] = 50;
  now["config"]["alpha"] = 0.3;
  now["config_hash"] = "2222222222222222";
  EXPECT_EQ(resumeDifferences(old, now, false),
            std::vector<std::string>{"config_hash: 1111111111111111 there, 2222222222222222 now"
                                     "\n    config.alpha: 0.5 there, 0.3 now"
                                     "\n    config.chomp.lambda: 100 there, 50 now"});

  now = manifest();
  now["scene_files"][0]["hash"] = "00000000000000f1";
  now["scene_files"][1]["seeds_hash"] = "00000000000000f5";
  EXPECT_EQ(resumeDifferences(old, now, false),
            (std::vector<std::string>{
                "scene book_01: scene file scenes/book_01.yaml: content hash 0000000000000001 "
                "there, 00000000000000f1 now",
                "scene book_02: seed file scenes/seeds/book_02.yaml: content hash "
                "0000000000000005 there, 00000000000000f5 now"}));

  now = manifest();
  now["scene_files"][0]["urdf_hash"] = "00000000000000f2";
  now["scene_files"].erase(1);
  EXPECT_EQ(resumeDifferences(old, now, false),
            (std::vector<std::string>{"scene book_01: URDF robots/herb.urdf: content hash "
                                      "0000000000000002 there, 00000000000000f2 now",
                                      "scene book_02 (scenes/book_02.yaml): in the batch there, "
                                      "not now"}));
  EXPECT_EQ(resumeDifferences(now, old, false),
            (std::vector<std::string>{"scene book_01: URDF robots/herb.urdf: content hash "
                                      "00000000000000f2 there, 0000000000000002 now",
                                      "scene book_02 (scenes/book_02.yaml): not in the batch "
                                      "there"}));
}

TEST(ResumeDifferences, AnotherBuildOnlyWhenAllowed) {
  const json old = manifest();
  json now = manifest();
  now["git_sha"] = "bbbbbbbbbbbb";
  EXPECT_TRUE(buildDiffers(old, now));
  EXPECT_FALSE(buildDiffers(old, manifest()));
  EXPECT_EQ(resumeDifferences(old, now, false),
            std::vector<std::string>{"git_sha: aaaaaaaaaaaa there, bbbbbbbbbbbb now (another "
                                     "build; --allow-version-change continues)"});
  EXPECT_TRUE(resumeDifferences(old, now, true).empty());
  // The configuration and the scenes are compared all the same.
  now["config_hash"] = "3333333333333333";
  EXPECT_EQ(resumeDifferences(old, now, true).size(), 1u);
}

TEST(ResumeDifferences, AManifestWithoutSceneFilesIsRefused) {
  json old = manifest();
  old.erase("scene_files");
  EXPECT_EQ(resumeDifferences(old, manifest(), true),
            std::vector<std::string>{"scene_files: not in the manifest (made by an older "
                                     "version): the scenes' content cannot be compared"});
}

}  // namespace
}  // namespace pgb::bench
