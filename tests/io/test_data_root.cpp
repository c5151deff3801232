// io/data_root.h: where the TUM data is, and whether a missing data folder is
// a skip (a developer's machine) or a failure (CI).
#include "io/data_root.h"

#include <gtest/gtest.h>

#include <cstdlib>
#include <optional>
#include <string>

namespace {

// Sets an environment variable for one scope and restores it after.
class ScopedEnv {
 public:
  ScopedEnv(const char* name, const char* value) : name_(name) {
    if (const char* old = std::getenv(name)) old_ = old;
    if (value != nullptr)
      setenv(name, value, 1);
    else
      unsetenv(name);
  }
  ~ScopedEnv() {
    if (old_)
      setenv(name_.c_str(), old_->c_str(), 1);
    else
      unsetenv(name_.c_str());
  }
  ScopedEnv(const ScopedEnv&) = delete;
  ScopedEnv& operator=(const ScopedEnv&) = delete;

 private:
  std::string name_;
  std::optional<std::string> old_;
};

TEST(RunningUnderCi, EveryValueButAnExplicitOffIsCi) {
  for (const char* on : {"true", "TRUE", "True", "1", "yes", "on", "github", "2"}) {
    ScopedEnv ci("CI", on);
    EXPECT_TRUE(eslam::running_under_ci()) << "CI=" << on;
  }
}

TEST(RunningUnderCi, UnsetEmptyOrOffIsNotCi) {
  {
    ScopedEnv ci("CI", nullptr);
    EXPECT_FALSE(eslam::running_under_ci());
  }
  for (const char* off : {"", "false", "FALSE", "False", "0", "no", "NO", "off", "Off"}) {
    ScopedEnv ci("CI", off);
    EXPECT_FALSE(eslam::running_under_ci()) << "CI='" << off << "'";
  }
}

TEST(DataRoot, EslamDataWinsAndSequencesLieBelowIt) {
  ScopedEnv data("ESLAM_DATA", "/some/where");
  EXPECT_EQ(eslam::data_root(), "/some/where");
  EXPECT_EQ(eslam::sequence_dir("rgbd_dataset_freiburg1_rpy"),
            "/some/where/rgbd_dataset_freiburg1_rpy");
}

TEST(DataRoot, EmptyEslamDataFallsBackToTheSharedFolder) {
  ScopedEnv data("ESLAM_DATA", "");
  const std::string root = eslam::data_root();
  EXPECT_FALSE(root.empty());
  EXPECT_NE(root.find("shared/data/tum"), std::string::npos) << root;
}

}  // namespace
