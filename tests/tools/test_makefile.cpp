// The Makefile's front door as a newcomer meets it: `make` before `make setup`
// (no cmake, or a configure that fails and leaves build/CMakeCache.txt behind),
// then `make` again once the packages are there. A stand-in `cmake` on PATH
// records its calls and can fail its configure, so the test needs no second
// build of the project.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "support/shell.h"
#include "support/temp_dir.h"

namespace {

namespace fs = std::filesystem;

using eslam::test::ScriptRun;

class Makefile : public ::testing::Test {
 protected:
  void SetUp() override {
    fs::create_directories(dir_.path() / "bin");
    build_ = dir_.path() / "build";
    const std::string cmake = dir_.file("bin/cmake");
    // The stand-in: logs "configure" or "build"; a configure writes the
    // cache first and, unless $FAKE_CMAKE_FAIL is set, the build files.
    std::ofstream(cmake) << "#!/bin/sh\n"
                            "log=\"" << dir_.file("calls") << "\"\n"
                            "case \"$1\" in\n"
                            "  --build) echo build >> \"$log\"; exit 0;;\n"
                            "  -S) echo configure >> \"$log\"\n"
                            "      mkdir -p \"$4\"; echo cache > \"$4/CMakeCache.txt\"\n"
                            "      [ -n \"$FAKE_CMAKE_FAIL\" ] && { echo 'CMake Error: "
                            "Could not find GTest' >&2; exit 1; }\n"
                            "      echo all: > \"$4/Makefile\"; exit 0;;\n"
                            "esac\n"
                            "exit 3\n";
    fs::permissions(cmake, fs::perms::owner_all);
  }

  // `make TARGET` in the source tree with the stand-in cmake first on PATH.
  ScriptRun make(const std::string& target, const std::string& env = "") {
    return eslam::test::run_shell(env + " PATH=" + dir_.file("bin") + ":$PATH make -s -C " +
                                  ESLAM_SOURCE_DIR + " " + target + " BUILD=" + build_.string() +
                                  " 2>&1");
  }

  std::vector<std::string> calls() {
    std::vector<std::string> out;
    std::ifstream in(dir_.path() / "calls");
    for (std::string line; std::getline(in, line);) out.push_back(line);
    fs::remove(dir_.path() / "calls");
    return out;
  }

  eslam::test::TempDir dir_{"makefile"};
  fs::path build_;
};

using Calls = std::vector<std::string>;

TEST_F(Makefile, AFreshBuildFolderIsConfiguredThenBuilt) {
  const ScriptRun r = make("build");
  EXPECT_EQ(r.status, 0) << r.out;
  EXPECT_EQ(calls(), (Calls{"configure", "build"}));
}

TEST_F(Makefile, AConfiguredBuildFolderIsOnlyBuilt) {
  ASSERT_EQ(make("build").status, 0);
  calls();
  const ScriptRun r = make("build");
  EXPECT_EQ(r.status, 0) << r.out;
  EXPECT_EQ(calls(), (Calls{"build"}));
}

// The trap: the first configure fails (packages missing) and leaves
// CMakeCache.txt; once they are installed, make must configure again.
TEST_F(Makefile, AFailedConfigureIsRetriedByTheNextMake) {
  const ScriptRun failed = make("build", "FAKE_CMAKE_FAIL=1");
  EXPECT_NE(failed.status, 0) << failed.out;
  EXPECT_NE(failed.out.find("make setup"), std::string::npos) << failed.out;
  EXPECT_TRUE(fs::exists(build_ / "CMakeCache.txt"));
  EXPECT_FALSE(fs::exists(build_ / "Makefile"));
  EXPECT_EQ(calls(), (Calls{"configure"}));

  const ScriptRun ok = make("build");
  EXPECT_EQ(ok.status, 0) << ok.out;
  EXPECT_EQ(calls(), (Calls{"configure", "build"}));
}

TEST_F(Makefile, WithoutCmakeItSaysToRunSetup) {
  // A PATH with make and a shell but no cmake.
  fs::create_directories(dir_.path() / "nocmake");
  for (const char* tool : {"make", "sh"}) {
    const ScriptRun where = eslam::test::run_shell(std::string("command -v ") + tool);
    ASSERT_EQ(where.status, 0) << tool;
    std::string path = where.out.substr(0, where.out.find('\n'));
    fs::create_symlink(path, dir_.path() / "nocmake" / tool);
  }
  const ScriptRun r = eslam::test::run_shell("PATH=" + dir_.file("nocmake") + " make -s -C " +
                                             ESLAM_SOURCE_DIR + " build BUILD=" + build_.string() +
                                             " 2>&1");
  EXPECT_NE(r.status, 0) << r.out;
  EXPECT_NE(r.out.find("cmake not found: run 'make setup' first"), std::string::npos) << r.out;
  EXPECT_FALSE(fs::exists(build_));
}

}  // namespace
