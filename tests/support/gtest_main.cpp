// main() of every test binary: GoogleTest's, except for the exit status when
// tests skipped. A binary in which nothing failed but some test skipped (TUM
// data missing outside CI, say) exits with kSkipExitCode, which ctest reports
// as skipped (SKIP_RETURN_CODE, tests/CMakeLists.txt); a failure anywhere in
// the binary is still a failure, whatever else skipped.
#include <gtest/gtest.h>

namespace {

constexpr int kSkipExitCode = 77;  // the automake convention ctest is told about

}  // namespace

int main(int argc, char** argv) {
  ::testing::InitGoogleTest(&argc, argv);
  const int status = RUN_ALL_TESTS();
  if (status != 0) return status;
  const ::testing::UnitTest& all = *::testing::UnitTest::GetInstance();
  return all.skipped_test_count() > 0 ? kSkipExitCode : 0;
}
