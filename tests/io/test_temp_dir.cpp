// The tests' temporary folder (support/temp_dir.h): fresh and empty, a
// different folder for each TempDir, file() inside it, write() replacing a
// file with exact bytes, and the folder gone with everything in it once the
// TempDir is destroyed.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <iterator>
#include <optional>
#include <string>

#include "support/temp_dir.h"

namespace eslam::test {
namespace {

namespace fs = std::filesystem;

TEST(TempDir, FreshEmptyFolderNamedAfterTheTag) {
  const TempDir dir("temp_dir");
  ASSERT_TRUE(fs::is_directory(dir.path()));
  EXPECT_TRUE(fs::is_empty(dir.path()));
  EXPECT_EQ(dir.path().parent_path(), fs::temp_directory_path());
  const std::string name = dir.path().filename().string();
  EXPECT_EQ(name.rfind("eslam_test_temp_dir_", 0), 0u) << name;
}

TEST(TempDir, TwoInOneProcessDiffer) {
  const TempDir a("temp_dir");
  const TempDir b("temp_dir");
  EXPECT_NE(a.path(), b.path());
  EXPECT_TRUE(fs::is_directory(a.path()));
  EXPECT_TRUE(fs::is_directory(b.path()));
}

TEST(TempDir, FileIsAPathInsideTheFolder) {
  const TempDir dir("temp_dir");
  EXPECT_EQ(dir.file("a.txt"), (dir.path() / "a.txt").string());
  EXPECT_FALSE(fs::exists(dir.file("a.txt")));  // named, not created
  std::ofstream(dir.file("a.txt")) << "text\n";
  EXPECT_TRUE(fs::is_regular_file(dir.path() / "a.txt"));
}

TEST(TempDir, WriteReplacesTheFileWithTheBytes) {
  const TempDir dir("temp_dir");
  EXPECT_EQ(dir.write("a.bin", "first, longer\n"), dir.file("a.bin"));
  const std::string bytes("x\0\r\ny", 5);
  EXPECT_EQ(dir.write("a.bin", bytes), dir.file("a.bin"));
  std::ifstream in(dir.file("a.bin"), std::ios::binary);
  EXPECT_EQ(std::string(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()),
            bytes);
}

TEST(TempDir, RemovedWithItsContentsOnDestruction) {
  std::optional<TempDir> dir;
  dir.emplace("temp_dir");
  const fs::path p = dir->path();
  fs::create_directories(p / "sub" / "deeper");
  std::ofstream(dir->file("top.txt")) << "top\n";
  std::ofstream(p / "sub" / "deeper" / "low.txt") << "low\n";
  ASSERT_TRUE(fs::exists(p / "sub" / "deeper" / "low.txt"));
  dir.reset();
  EXPECT_FALSE(fs::exists(p)) << p;
}

}  // namespace
}  // namespace eslam::test
