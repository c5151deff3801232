// Replays every seed (fuzz/corpus/NAME/) and every input a fuzzer once crashed
// on (tests/fuzz_regressions/NAME/) through the same entry the libFuzzer target
// NAME runs (fuzz/entries.h). A rejected input is a std::runtime_error, caught
// inside the entry; any other exception fails here, and a sanitizer report or
// an abort fails the whole test binary (run it under `make test-asan`).
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>
#include <vector>

#include "fuzz/entries.h"

namespace {

namespace fs = std::filesystem;

std::vector<fs::path> files_under(const fs::path& dir) {
  std::vector<fs::path> out;
  if (!fs::is_directory(dir)) return out;
  for (const auto& e : fs::directory_iterator(dir))
    if (e.is_regular_file() && e.path().filename() != "README.md") out.push_back(e.path());
  std::sort(out.begin(), out.end());
  return out;
}

std::vector<uint8_t> read_bytes(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

void replay(const eslam::fuzz::Target& target, const fs::path& dir, size_t min_files) {
  const std::vector<fs::path> files = files_under(dir);
  EXPECT_GE(files.size(), min_files) << dir;
  for (const fs::path& f : files) {
    const std::vector<uint8_t> bytes = read_bytes(f);
    EXPECT_NO_THROW(target.run(bytes.data(), bytes.size())) << target.name << ": " << f;
  }
}

const fs::path kSource = ESLAM_SOURCE_DIR;

TEST(FuzzRegressions, SeedCorporaRunClean) {
  for (const auto& t : eslam::fuzz::targets()) replay(t, kSource / "fuzz/corpus" / t.name, 1);
}

TEST(FuzzRegressions, SavedCrashInputsRunClean) {
  // The inputs kept after the fuzzers found crashes (docs/reliability.md):
  // two settings-loader bugs. Fewer files means the folder moved or was
  // emptied, and the replay below would pass having run nothing.
  constexpr size_t kSavedCrashInputs = 2;
  size_t total = 0;
  for (const auto& t : eslam::fuzz::targets()) {
    const fs::path dir = kSource / "tests/fuzz_regressions" / t.name;
    total += files_under(dir).size();
    replay(t, dir, 0);
  }
  EXPECT_GE(total, kSavedCrashInputs) << kSource / "tests/fuzz_regressions";
}

// A seed or crash folder whose name is no target's would never be replayed.
TEST(FuzzRegressions, EveryInputFolderNamesATarget) {
  std::vector<std::string> names;
  for (const auto& t : eslam::fuzz::targets()) names.push_back(t.name);
  for (const char* root : {"fuzz/corpus", "tests/fuzz_regressions"}) {
    ASSERT_TRUE(fs::is_directory(kSource / root)) << kSource / root;
    for (const auto& e : fs::directory_iterator(kSource / root)) {
      if (!e.is_directory()) continue;
      const std::string name = e.path().filename().string();
      EXPECT_NE(std::find(names.begin(), names.end(), name), names.end())
          << e.path() << " is no fuzz target's folder (fuzz/entries.h)";
    }
  }
}

TEST(FuzzRegressions, EmptyAndBinaryInputsRunClean) {
  std::vector<uint8_t> noise(4096);
  uint32_t s = 12345;  // fixed LCG: the same bytes every run
  for (uint8_t& b : noise) b = static_cast<uint8_t>((s = s * 1664525u + 1013904223u) >> 24);
  for (const auto& t : eslam::fuzz::targets()) {
    EXPECT_NO_THROW(t.run(nullptr, 0)) << t.name;
    EXPECT_NO_THROW(t.run(noise.data(), noise.size())) << t.name;
  }
}

}  // namespace
