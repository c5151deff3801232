// The by-hand Vivado call of docs/fpga.md (section 2), run as a reader would:
// the test takes the block after the `<!-- recipe: vivado-build` marker from
// the document itself, so the text and the test cannot drift, and runs it
// from the root of a scratch checkout (its fpga/ a link to the real one) with
// a stand-in `vivado` first on PATH that records its folder and arguments and
// fails, as Vivado would, when the script it is given does not exist. Then:
// the script is the repository's build.tcl, every -tclargs option is one
// build.tcl knows, the part is its default, and the outputs land in the
// checkout's build/fpga, where the document says they are.
#include <gtest/gtest.h>
#include <unistd.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <regex>
#include <set>
#include <sstream>
#include <string>
#include <vector>

#include "support/shell.h"
#include "support/slurp.h"

namespace {

namespace fs = std::filesystem;
using eslam::test::run_shell;
using eslam::test::ScriptRun;

const fs::path kRoot = ESLAM_SOURCE_DIR;
constexpr const char* kMarker = "<!-- recipe: vivado-build";

// The ```sh block right after the marker; "" when there is none.
std::string recipe(const std::string& doc) {
  const size_t marker = doc.find(kMarker);
  if (marker == std::string::npos) return "";
  const size_t open = doc.find("```sh\n", marker);
  // Nothing but the rest of the marker line between the marker and the block.
  if (open == std::string::npos || doc.find('\n', marker) + 1 != open) return "";
  const size_t body = open + 6;
  const size_t close = doc.find("\n```", body);
  if (close == std::string::npos) return "";
  return doc.substr(body, close - body + 1);
}

class Recipe : public ::testing::Test {
 protected:
  void SetUp() override {
    root_ = fs::temp_directory_path() / ("eslam_test_recipe_" + std::to_string(::getpid()));
    fs::remove_all(root_);
    fs::create_directories(root_ / "bin");
    fs::create_symlink(kRoot / "fpga", root_ / "fpga");
    // The stand-in: its folder, then one argument a line; like Vivado it
    // fails when the -source script cannot be read.
    std::ofstream(root_ / "bin/vivado")
        << "#!/bin/sh\n"
           "log=\"" << (root_ / "vivado.calls").string() << "\"\n"
           "pwd > \"$log\"\n"
           "for a in \"$@\"; do printf '%s\\n' \"$a\" >> \"$log\"; done\n"
           "prev=\n"
           "for a in \"$@\"; do\n"
           "  if [ \"$prev\" = -source ] && [ ! -r \"$a\" ]; then\n"
           "    echo \"ERROR: File '$a' does not exist\" >&2\n"
           "    exit 1\n"
           "  fi\n"
           "  prev=$a\n"
           "done\n"
           "exit 0\n";
    fs::permissions(root_ / "bin/vivado", fs::perms::owner_all);
  }
  void TearDown() override { fs::remove_all(root_); }

  // Runs the block from the checkout's root; the stand-in's record.
  ScriptRun run(const std::string& block) {
    std::ofstream(root_ / "recipe.sh") << block;
    return run_shell("cd '" + root_.string() + "' && PATH='" + (root_ / "bin").string() +
                     "':\"$PATH\" sh -e recipe.sh");
  }
  std::vector<std::string> calls() {
    std::vector<std::string> lines;
    std::ifstream in(root_ / "vivado.calls");
    for (std::string line; std::getline(in, line);) lines.push_back(line);
    return lines;
  }

  fs::path root_;
};

TEST_F(Recipe, TheDocumentHasOneMarkedRecipe) {
  const std::string doc = eslam::test::slurp(kRoot / "docs/fpga.md");
  const size_t first = doc.find(kMarker);
  ASSERT_NE(first, std::string::npos) << "docs/fpga.md lost the marker " << kMarker;
  EXPECT_EQ(doc.find(kMarker, first + 1), std::string::npos) << "two marked recipes";
  EXPECT_NE(recipe(doc), "") << "no ```sh block right after the marker";
}

TEST_F(Recipe, RunsFromTheRepositoryRootWithTheFilesItNames) {
  const std::string block = recipe(eslam::test::slurp(kRoot / "docs/fpga.md"));
  ASSERT_NE(block, "");
  const ScriptRun r = run(block);
  ASSERT_EQ(r.status, 0) << "the recipe of docs/fpga.md fails as written:\n" << block << r.out;
  const std::vector<std::string> c = calls();
  ASSERT_GE(c.size(), 2u) << "vivado was not called:\n" << r.out;
  const fs::path cwd = c[0];
  const std::vector<std::string> args(c.begin() + 1, c.end());
  const auto value = [&](const std::string& opt, size_t from = 0) -> std::string {
    for (size_t i = from; i + 1 < args.size(); ++i)
      if (args[i] == opt) return args[i + 1];
    return "";
  };
  const fs::path out_dir = fs::canonical(root_) / "build/fpga";
  // Vivado runs in build/fpga (its log, journal and .Xil/ stay out of the sources).
  EXPECT_EQ(fs::canonical(cwd), out_dir);
  EXPECT_EQ(value("-mode"), "batch");
  const std::string source = value("-source");
  ASSERT_NE(source, "");
  EXPECT_EQ(fs::canonical(cwd / source), fs::canonical(kRoot / "fpga/vivado/build.tcl"))
      << "-source " << source << " from " << cwd;
  if (const std::string log = value("-log"); !log.empty()) {
    EXPECT_TRUE(fs::is_directory((cwd / log).parent_path())) << "-log " << log;
  }

  // The options after -tclargs, in pairs, each one build.tcl knows.
  std::smatch m;
  const std::string tcl = eslam::test::slurp(kRoot / "fpga/vivado/build.tcl");
  ASSERT_TRUE(std::regex_search(tcl, m, std::regex(R"(set known \{([^}]*)\})")));
  std::set<std::string> known;
  std::istringstream names(m[1].str());
  for (std::string n; names >> n;) known.insert(n);
  const auto tclargs = std::find(args.begin(), args.end(), "-tclargs");
  ASSERT_NE(tclargs, args.end()) << "no -tclargs";
  const size_t first = static_cast<size_t>(tclargs - args.begin()) + 1;
  ASSERT_EQ((args.size() - first) % 2, 0u) << "an option of build.tcl without its value";
  for (size_t i = first; i < args.size(); i += 2)
    EXPECT_TRUE(known.count(args[i])) << args[i] << " is not an option of build.tcl";
  ASSERT_TRUE(std::regex_search(tcl, m, std::regex(R"(set default_part (\S+))")));
  EXPECT_EQ(value("-part", first), m[1].str());
  // The outputs go where section 2 lists them: build/fpga of the checkout.
  const std::string out = value("-out", first);
  ASSERT_NE(out, "") << "the recipe names no -out";
  EXPECT_EQ(fs::weakly_canonical(cwd / out), out_dir) << "-out " << out << " from " << cwd;
}

TEST_F(Recipe, TheStandInCatchesARepositoryRelativeScriptAfterTheCd) {
  // The guard of the test above: a path that is only right from the root.
  EXPECT_NE(run("mkdir -p build/fpga && cd build/fpga && vivado -mode batch "
                "-source fpga/vivado/build.tcl -tclargs -out build/fpga\n")
                .status,
            0);
  EXPECT_EQ(run("vivado -mode batch -source fpga/vivado/build.tcl\n").status, 0);
}

}  // namespace
