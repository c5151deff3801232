// The checked-in generated files equal what the generator writes now.
#include <gtest/gtest.h>

#include <fstream>
#include <sstream>

#include "gen/emit.h"

namespace {

std::string slurp(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

TEST(TablesFresh, CppHeaderIsCurrent) {
  const std::string path = std::string(ESLAM_SOURCE_DIR) + "/" + eslam::gen::kCppTablesPath;
  EXPECT_EQ(slurp(path), eslam::gen::emit_cpp(eslam::gen::generate_tables()))
      << path << " is stale: run `make gen` and commit it";
}

TEST(TablesFresh, SvPackageIsCurrent) {
  const std::string path = std::string(ESLAM_SOURCE_DIR) + "/" + eslam::gen::kSvPackagePath;
  EXPECT_EQ(slurp(path), eslam::gen::emit_sv(eslam::gen::generate_tables()))
      << path << " is stale: run `make gen` and commit it";
}

}  // namespace
