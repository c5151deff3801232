// The real `eslam` binary: exit statuses (0 ok, 1 error, 2 usage), messages on
// stderr, and the text of `extract` and `match` on a synthetic image.
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <memory>
#include <opencv2/core.hpp>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>
#include <sstream>
#include <string>
#include <vector>

#include "support/eslam_cli.h"
#include "support/slurp.h"
#include "support/temp_dir.h"
#include "support/tum_data.h"

namespace {

namespace fs = std::filesystem;

const char* kHeader = "# level x y score orientation descriptor";
const char* kMatchHeader = "# query best_index best_distance second_distance";

using Result = eslam::test::CliRun;
using eslam::test::lines_of;
using eslam::test::slurp;

// Splits on single spaces, keeping empty fields (so "a  b" has three).
std::vector<std::string> fields_of(const std::string& line) {
  std::vector<std::string> out;
  size_t start = 0;
  while (true) {
    const size_t sp = line.find(' ', start);
    out.push_back(line.substr(start, sp == std::string::npos ? std::string::npos : sp - start));
    if (sp == std::string::npos) break;
    start = sp + 1;
  }
  return out;
}

bool is_int(const std::string& s) {
  size_t i = (!s.empty() && s[0] == '-') ? 1 : 0;
  if (i == s.size()) return false;
  for (; i < s.size(); ++i)
    if (s[i] < '0' || s[i] > '9') return false;
  return true;
}

bool is_lower_hex64(const std::string& s) {
  if (s.size() != 64) return false;
  for (char c : s)
    if (!((c >= '0' && c <= '9') || (c >= 'a' && c <= 'f'))) return false;
  return true;
}

int hex_nibble(char c) { return c <= '9' ? c - '0' : c - 'a' + 10; }

int hex_distance(const std::string& a, const std::string& b) {
  int d = 0;
  for (size_t i = 0; i < 64; ++i) {
    int x = hex_nibble(a[i]) ^ hex_nibble(b[i]);
    for (; x != 0; x >>= 1) d += x & 1;
  }
  return d;
}

class Cli : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    dir_ = std::make_unique<eslam::test::TempDir>("cli");
    scene_ = path("scene.png");
    // 160x120: mild noise with bright and dark squares (clear FAST corners).
    cv::Mat img(120, 160, CV_8UC1);
    cv::RNG rng(20190602);
    rng.fill(img, cv::RNG::UNIFORM, 90, 130);
    for (int k = 0; k < 12; ++k) {
      const int x = 20 + (k % 4) * 32 + (k * 7) % 9, y = 20 + (k / 4) * 30 + (k * 5) % 7;
      const int s = 8 + (k * 3) % 9;
      cv::rectangle(img, cv::Rect(x, y, s, s), cv::Scalar(k % 2 ? 230 : 20), cv::FILLED);
    }
    ASSERT_TRUE(cv::imwrite(scene_, img));
  }
  static void TearDownTestSuite() { dir_.reset(); }

  static std::string path(const std::string& name) { return dir_->file(name); }

  static Result run(const std::vector<std::string>& args) {
    return eslam::test::run_eslam(args, *dir_);
  }

  static std::string write_bytes(const std::string& name, const std::string& bytes) {
    return dir_->write(name, bytes);
  }

  // `eslam CMD --help`: exit 0, stdout starting with CMD's usage line and
  // naming every one of `options`, nothing on stderr.
  static void expect_command_help(const std::string& cmd, const std::vector<std::string>& options) {
    SCOPED_TRACE(cmd + " --help");
    const Result r = run({cmd, "--help"});
    EXPECT_EQ(r.status, 0);
    EXPECT_EQ(r.out.rfind("usage: eslam " + cmd, 0), 0u) << r.out;
    for (const std::string& o : options) EXPECT_NE(r.out.find(o), std::string::npos) << o;
    EXPECT_EQ(r.err, "");
  }

  static std::unique_ptr<eslam::test::TempDir> dir_;
  static std::string scene_;
};

std::unique_ptr<eslam::test::TempDir> Cli::dir_;
std::string Cli::scene_;

::testing::AssertionResult usage_error(const Result& r) {
  if (r.status != 2)
    return ::testing::AssertionFailure() << "exit " << r.status << ", want 2; stderr: " << r.err;
  if (r.err.find("--help") == std::string::npos)
    return ::testing::AssertionFailure() << "stderr has no --help hint: " << r.err;
  if (!r.out.empty()) return ::testing::AssertionFailure() << "stdout not empty: " << r.out;
  return ::testing::AssertionSuccess();
}

// Exit 1 with one line "eslam CMD: error: ..." on stderr containing `needle`.
// With one_line false, other text may come before that line (only checks the last).
::testing::AssertionResult runtime_error(const Result& r, const std::string& cmd,
                                         const std::string& needle, bool one_line = true) {
  if (r.status != 1)
    return ::testing::AssertionFailure() << "exit " << r.status << ", want 1; stderr: " << r.err;
  if (r.err.empty() || r.err.back() != '\n')
    return ::testing::AssertionFailure() << "stderr does not end in a newline: " << r.err;
  if (one_line && r.err.find('\n') != r.err.size() - 1)
    return ::testing::AssertionFailure() << "stderr is not exactly one line: " << r.err;
  const size_t nl = r.err.rfind('\n', r.err.size() - 2);
  const std::string last = r.err.substr(nl == std::string::npos ? 0 : nl + 1);
  const std::string prefix = "eslam " + cmd + ": error: ";
  if (last.rfind(prefix, 0) != 0)
    return ::testing::AssertionFailure() << "stderr line does not start with '" << prefix
                                         << "': " << r.err;
  if (last.find(needle) == std::string::npos)
    return ::testing::AssertionFailure() << "stderr line lacks '" << needle << "': " << r.err;
  if (!r.out.empty()) return ::testing::AssertionFailure() << "stdout not empty: " << r.out;
  return ::testing::AssertionSuccess();
}

// ---------------------------------------------------------------- help, usage

TEST_F(Cli, TopLevelHelp) {
  for (const char* h : {"--help", "-h", "help"}) {
    const Result r = run({h});
    EXPECT_EQ(r.status, 0) << h;
    EXPECT_EQ(r.out.rfind("usage: eslam COMMAND", 0), 0u) << r.out;
    // Every command main() dispatches, every back end, and nothing promised
    // for "later".
    for (const char* word : {"  extract ", "  match ", "  sim ", "  eval ", "  run ", "  synth ",
                             "golden", "rtl", "fpga", "opencv"})
      EXPECT_NE(r.out.find(word), std::string::npos) << word << " missing: " << r.out;
    EXPECT_EQ(r.out.find("later"), std::string::npos) << r.out;
    EXPECT_EQ(r.err, "");
  }
}

TEST_F(Cli, ExtractHelp) { expect_command_help("extract", {"--image", "--features"}); }

TEST_F(Cli, MatchHelp) { expect_command_help("match", {"--query", "--map"}); }

TEST_F(Cli, NoArgumentsIsUsageError) {
  const Result r = run({});
  EXPECT_EQ(r.status, 2);
  EXPECT_NE(r.err.find("usage: eslam"), std::string::npos) << r.err;
  EXPECT_EQ(r.out, "");
}

TEST_F(Cli, UnknownCommand) {
  const Result r = run({"frobnicate"});
  EXPECT_TRUE(usage_error(r));
  EXPECT_NE(r.err.find("frobnicate"), std::string::npos) << r.err;
}

TEST_F(Cli, ExtractWithoutImage) {
  const Result r = run({"extract"});
  EXPECT_TRUE(usage_error(r));
  EXPECT_NE(r.err.find("--image"), std::string::npos) << r.err;
  EXPECT_TRUE(usage_error(run({"extract", "--features", "10"})));
}

TEST_F(Cli, UnknownOption) {
  const Result r = run({"extract", "--image", scene_, "--bogus", "1"});
  EXPECT_TRUE(usage_error(r));
  EXPECT_NE(r.err.find("--bogus"), std::string::npos) << r.err;
  EXPECT_TRUE(usage_error(run({"match", "--query", scene_, "--map", scene_, "--bogus"})));
}

TEST_F(Cli, StrayArgumentAndMissingValue) {
  EXPECT_TRUE(usage_error(run({"extract", scene_})));
  EXPECT_TRUE(usage_error(run({"extract", "--image"})));
  EXPECT_TRUE(usage_error(run({"extract", "--image", scene_, "--features"})));
}

TEST_F(Cli, BadFeatureCount) {
  for (const char* n : {"0", "2000", "1025", "-1", "abc", "10x", ""}) {
    const Result r = run({"extract", "--image", scene_, "--features", n});
    EXPECT_TRUE(usage_error(r)) << "--features '" << n << "'";
    EXPECT_NE(r.err.find("--features"), std::string::npos) << r.err;
  }
}

TEST_F(Cli, BadThreshold) {
  for (const char* t : {"300", "256", "-1", "x"}) {
    const Result r = run({"extract", "--image", scene_, "--threshold", t});
    EXPECT_TRUE(usage_error(r)) << "--threshold " << t;
    EXPECT_NE(r.err.find("--threshold"), std::string::npos) << r.err;
  }
}

TEST_F(Cli, ThresholdLowAboveThreshold) {
  const Result r = run({"extract", "--image", scene_, "--threshold", "10", "--threshold-low", "11"});
  EXPECT_TRUE(usage_error(r));
  EXPECT_NE(r.err.find("--threshold-low"), std::string::npos) << r.err;
  // Above the default main threshold (20) too.
  EXPECT_TRUE(usage_error(run({"extract", "--image", scene_, "--threshold-low", "21"})));
}

TEST_F(Cli, BadDescriptorAndBackend) {
  const Result r = run({"extract", "--image", scene_, "--descriptor", "foo"});
  EXPECT_TRUE(usage_error(r));
  EXPECT_NE(r.err.find("foo"), std::string::npos) << r.err;
  EXPECT_TRUE(usage_error(run({"extract", "--image", scene_, "--backend", "fpga"})));
}

TEST_F(Cli, MatchWithoutQueryOrMap) {
  EXPECT_TRUE(usage_error(run({"match"})));
  EXPECT_TRUE(usage_error(run({"match", "--query", scene_})));
  EXPECT_TRUE(usage_error(run({"match", "--map", scene_})));
}

// ---------------------------------------------------------------- runtime errors

TEST_F(Cli, MissingImageFile) {
  const std::string p = path("no_such_image.png");
  EXPECT_TRUE(runtime_error(run({"extract", "--image", p}), "extract", p));
}

// A PNG signature followed by garbage bytes.
std::string corrupt_png_bytes() {
  std::string bytes = "\x89PNG\r\n\x1a\n";
  for (int i = 0; i < 2000; ++i) bytes += static_cast<char>((i * 37 + 11) & 0xFF);
  return bytes;
}

TEST_F(Cli, CorruptPng) {
  const std::string p = write_bytes("corrupt.png", corrupt_png_bytes());
  EXPECT_TRUE(runtime_error(run({"extract", "--image", p}), "extract", p, /*one_line=*/false));
  const std::string g = write_bytes("garbage.png", "this is not an image at all\n");
  EXPECT_TRUE(runtime_error(run({"extract", "--image", g}), "extract", g));
}

// Errors are reported once, in main: nothing else (no decoder chatter) on stderr.
TEST_F(Cli, CorruptPngStderrIsOneLine) {
  const std::string p = write_bytes("corrupt1.png", corrupt_png_bytes());
  EXPECT_TRUE(runtime_error(run({"extract", "--image", p}), "extract", p));
}

TEST_F(Cli, TooSmallImage) {
  const std::string p = path("small32.png");
  ASSERT_TRUE(cv::imwrite(p, cv::Mat(32, 32, CV_8UC1, cv::Scalar(100))));
  EXPECT_TRUE(runtime_error(run({"extract", "--image", p}), "extract", "32x32"));
}

TEST_F(Cli, SixteenBitImage) {
  const std::string p = path("depth16.png");
  ASSERT_TRUE(cv::imwrite(p, cv::Mat(120, 160, CV_16UC1, cv::Scalar(5000))));
  const Result r = run({"extract", "--image", p});
  EXPECT_TRUE(runtime_error(r, "extract", p));
  EXPECT_NE(r.err.find("8 bits"), std::string::npos) << r.err;
}

TEST_F(Cli, OutIntoMissingFolder) {
  const std::string out = path("no_such_dir/feats.txt");
  EXPECT_TRUE(runtime_error(run({"extract", "--image", scene_, "--out", out}), "extract", out));
  EXPECT_FALSE(fs::exists(out));
}

// ---------------------------------------------------------------- success

// Checks the extract text; returns the descriptors in order.
std::vector<std::string> check_features_text(const std::string& text, int max_orientation) {
  std::vector<std::string> desc;
  const std::vector<std::string> lines = lines_of(text);
  EXPECT_FALSE(lines.empty());
  if (lines.empty()) return desc;
  EXPECT_EQ(lines[0], kHeader);
  EXPECT_TRUE(!text.empty() && text.back() == '\n');
  for (size_t i = 1; i < lines.size(); ++i) {
    const std::vector<std::string> f = fields_of(lines[i]);
    EXPECT_EQ(f.size(), 6u) << "line " << i + 1 << ": '" << lines[i] << "'";
    if (f.size() != 6) continue;
    for (int k = 0; k < 5; ++k) EXPECT_TRUE(is_int(f[k])) << "line " << i + 1 << " field " << k;
    if (!is_int(f[0]) || !is_int(f[1]) || !is_int(f[2]) || !is_int(f[4])) continue;
    const int level = std::stoi(f[0]), x = std::stoi(f[1]), y = std::stoi(f[2]), o = std::stoi(f[4]);
    EXPECT_GE(level, 0);
    EXPECT_LE(level, 3);
    EXPECT_GE(x, 18) << lines[i];  // kFeatureBorder
    EXPECT_GE(y, 18) << lines[i];
    EXPECT_LT(x, 160 - 18) << lines[i];
    EXPECT_LT(y, 120 - 18) << lines[i];
    EXPECT_GE(o, 0);
    EXPECT_LE(o, max_orientation);
    EXPECT_TRUE(is_lower_hex64(f[5])) << "line " << i + 1 << ": '" << f[5] << "'";
    desc.push_back(f[5]);
  }
  return desc;
}

TEST_F(Cli, ExtractSyntheticImage) {
  const Result r = run({"extract", "--image", scene_});
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_EQ(r.err, "");
  const std::vector<std::string> desc = check_features_text(r.out, 31);
  EXPECT_GE(desc.size(), 20u) << "too few features on the synthetic image to test anything";
  EXPECT_LE(desc.size(), 1024u);
  EXPECT_EQ(lines_of(r.out).size(), desc.size() + 1);

  // Deterministic.
  const Result again = run({"extract", "--image", scene_});
  EXPECT_EQ(again.status, 0);
  EXPECT_EQ(again.out, r.out);

  // --features N: at most N, and the N first of the full ranking.
  const std::vector<std::string> all = lines_of(r.out);
  for (int n : {1, 5, 17}) {
    const Result few = run({"extract", "--image", scene_, "--features", std::to_string(n)});
    ASSERT_EQ(few.status, 0) << few.err;
    const std::vector<std::string> got = lines_of(few.out);
    ASSERT_LE(got.size(), static_cast<size_t>(n) + 1);
    ASSERT_EQ(got.size(), std::min(all.size(), static_cast<size_t>(n) + 1)) << "--features " << n;
    for (size_t i = 0; i < got.size(); ++i) EXPECT_EQ(got[i], all[i]) << "--features " << n;
  }

  // --out writes the same bytes, and nothing on stdout.
  const std::string out = path("scene_feats.txt");
  const Result to_file = run({"extract", "--image", scene_, "--out", out});
  ASSERT_EQ(to_file.status, 0) << to_file.err;
  EXPECT_EQ(to_file.out, "");
  EXPECT_EQ(to_file.err, "");
  EXPECT_EQ(slurp(out), r.out);
}

TEST_F(Cli, ExtractOptionsAccepted) {
  const Result orb = run({"extract", "--image", scene_, "--descriptor", "orb", "--features", "50"});
  ASSERT_EQ(orb.status, 0) << orb.err;
  const std::vector<std::string> d = check_features_text(orb.out, 29);
  EXPECT_GE(d.size(), 1u);
  EXPECT_LE(d.size(), 50u);

  const Result no_fallback = run({"extract", "--image", scene_, "--threshold", "30",
                               "--threshold-low", "30", "--backend", "golden"});
  ASSERT_EQ(no_fallback.status, 0) << no_fallback.err;
  check_features_text(no_fallback.out, 31);
}

TEST_F(Cli, MatchFeaturesAgainstThemselves) {
  const std::string feats = path("self.txt");
  const Result ex = run({"extract", "--image", scene_, "--out", feats});
  ASSERT_EQ(ex.status, 0) << ex.err;
  const std::vector<std::string> desc = check_features_text(slurp(feats), 31);
  ASSERT_GE(desc.size(), 2u);

  const Result m = run({"match", "--query", feats, "--map", feats});
  ASSERT_EQ(m.status, 0) << m.err;
  EXPECT_EQ(m.err, "");
  const std::vector<std::string> lines = lines_of(m.out);
  ASSERT_EQ(lines.size(), desc.size() + 1);
  EXPECT_EQ(lines[0], kMatchHeader);
  for (size_t i = 0; i < desc.size(); ++i) {
    size_t first = 0;
    while (desc[first] != desc[i]) ++first;
    int second = 256 + 1;
    for (size_t j = 0; j < desc.size(); ++j)
      if (j != first) second = std::min(second, hex_distance(desc[i], desc[j]));
    const std::string want =
        std::to_string(i) + " " + std::to_string(first) + " 0 " + std::to_string(second);
    EXPECT_EQ(lines[i + 1], want) << "query " << i;
  }

  // --out gives the same bytes.
  const std::string out = path("self_match.txt");
  const Result mo = run({"match", "--query", feats, "--map", feats, "--out", out});
  ASSERT_EQ(mo.status, 0) << mo.err;
  EXPECT_EQ(mo.out, "");
  EXPECT_EQ(slurp(out), m.out);
}

TEST_F(Cli, MatchAgainstEmptyAndOneEntryMaps) {
  const std::string feats = path("q.txt");
  ASSERT_EQ(run({"extract", "--image", scene_, "--features", "3", "--out", feats}).status, 0);
  const std::vector<std::string> lines = lines_of(slurp(feats));
  ASSERT_EQ(lines.size(), 4u);

  const std::string empty = write_bytes("empty_map.txt", std::string(kHeader) + "\n");
  Result m = run({"match", "--query", feats, "--map", empty});
  ASSERT_EQ(m.status, 0) << m.err;
  EXPECT_EQ(m.out, std::string(kMatchHeader) + "\n0 -1 -1 -1\n1 -1 -1 -1\n2 -1 -1 -1\n");

  const std::string one = write_bytes("one_map.txt", std::string(kHeader) + "\n" + lines[2] + "\n");
  m = run({"match", "--query", feats, "--map", one});
  ASSERT_EQ(m.status, 0) << m.err;
  const std::vector<std::string> got = lines_of(m.out);
  ASSERT_EQ(got.size(), 4u);
  EXPECT_EQ(got[2], "1 0 0 -1");  // lines[2] is query 1 itself
  for (size_t i = 1; i < 4; ++i) {
    const std::vector<std::string> f = fields_of(got[i]);
    ASSERT_EQ(f.size(), 4u);
    EXPECT_EQ(f[0], std::to_string(i - 1));
    EXPECT_EQ(f[1], "0");
    EXPECT_EQ(f[2], std::to_string(hex_distance(fields_of(lines[i])[5], fields_of(lines[2])[5])));
    EXPECT_EQ(f[3], "-1");
  }

  // An empty query file: the header only.
  m = run({"match", "--query", empty, "--map", feats});
  ASSERT_EQ(m.status, 0) << m.err;
  EXPECT_EQ(m.out, std::string(kMatchHeader) + "\n");
}

TEST_F(Cli, MatchMalformedFeatureFile) {
  const std::string good = "0 20 20 5 3 " + std::string(64, 'a');
  const std::string bad =
      write_bytes("bad.txt", std::string(kHeader) + "\n" + good + "\n0 20 20 5 3 xyz\n");
  const std::string ok = write_bytes("ok.txt", std::string(kHeader) + "\n" + good + "\n");
  EXPECT_TRUE(runtime_error(run({"match", "--query", bad, "--map", ok}), "match", bad + ":3"));
  EXPECT_TRUE(runtime_error(run({"match", "--query", ok, "--map", bad}), "match", bad + ":3"));
  const std::string missing = path("missing_feats.txt");
  EXPECT_TRUE(runtime_error(run({"match", "--query", missing, "--map", ok}), "match", missing));
}

TEST_F(Cli, ExtractRealFrame) {
  ESLAM_REQUIRE_FRAMES(frames, "rgbd_dataset_freiburg1_xyz");
  const Result r = run({"extract", "--image", frames[0]});
  ASSERT_EQ(r.status, 0) << r.err;
  const std::vector<std::string> lines = lines_of(r.out);
  ASSERT_FALSE(lines.empty());
  EXPECT_EQ(lines[0], kHeader);
  EXPECT_EQ(lines.size(), 1025u);
  for (size_t i = 1; i < lines.size(); ++i) {
    const std::vector<std::string> f = fields_of(lines[i]);
    ASSERT_EQ(f.size(), 6u) << lines[i];
    EXPECT_TRUE(is_lower_hex64(f[5])) << lines[i];
  }
}

// The verilated accelerator gives the same output file as the golden model,
// and `eslam sim` ends with its summary line; with a waveform when asked.
TEST_F(Cli, RtlBackendMatchesGoldenAndSimSummarises) {
  const Result golden = run({"extract", "--image", scene_});
  const Result rtl = run({"extract", "--image", scene_, "--backend", "rtl"});
  ASSERT_EQ(rtl.status, 0) << rtl.err;
  EXPECT_EQ(rtl.out, golden.out);
  EXPECT_GT(lines_of(rtl.out).size(), 1u);

  // The matcher: the scene's features against themselves and an empty map.
  const std::string feats = path("scene_feats.txt");
  ASSERT_EQ(run({"extract", "--image", scene_, "--out", feats}).status, 0);
  const std::string empty = path("empty_feats.txt");
  std::ofstream(empty) << "# level x y score orientation descriptor\n";
  for (const std::string& map : {feats, empty}) {
    const Result gm = run({"match", "--query", feats, "--map", map});
    const Result rm = run({"match", "--query", feats, "--map", map, "--backend", "rtl"});
    ASSERT_EQ(rm.status, 0) << rm.err;
    EXPECT_EQ(rm.out, gm.out) << map;
    EXPECT_NE(rm.err.find("cycles"), std::string::npos) << rm.err;
  }

  const std::string fst = path("scene.fst");
  const Result traced = run({"extract", "--image", scene_, "--backend", "rtl", "--trace", fst});
  ASSERT_EQ(traced.status, 0) << traced.err;
  EXPECT_EQ(traced.out, golden.out);
  EXPECT_GT(fs::file_size(fst), 1000u);

  EXPECT_EQ(run({"extract", "--image", scene_, "--backend", "rtl", "--descriptor", "orb"}).status, 1);

  ESLAM_REQUIRE_FRAMES(frames, "rgbd_dataset_freiburg1_xyz");
  const std::string dir = fs::path(frames[0]).parent_path().parent_path().string();
  const Result sim = run({"sim", "--dataset", dir, "--frames", "1", "--seed", "5"});
  ASSERT_EQ(sim.status, 0) << sim.out << sim.err;
  const std::vector<std::string> out = lines_of(sim.out);
  ASSERT_FALSE(out.empty());
  EXPECT_EQ(out.back().rfind("frames: 1, mismatching: 0, match-mismatching: 0, cycles/frame median: ", 0), 0u) << out.back();
  EXPECT_EQ(run({"sim", "--dataset", path("no-such-sequence")}).status, 1);
  EXPECT_EQ(run({"sim", "--dataset", dir, "--stall", "2"}).status, 2);
  for (const char* bad : {"nan", "-nan", "inf", "0.1x", ""}) {
    const Result r = run({"sim", "--dataset", dir, "--stall", bad});
    EXPECT_EQ(r.status, 2) << "--stall " << bad;
    EXPECT_NE(r.err.find("--stall takes a probability from 0 to 0.9"), std::string::npos) << r.err;
  }
}

// A run cut into shards and merged prints the whole run's last line: each
// frame is simulated once, under the same stalls, and a later shard's first
// frame is matched against the frame before it. Frames of 160x120 (the scene,
// shifted) keep it fast.
TEST_F(Cli, SimShardsMergeIntoTheWholeRunsSummary) {
  const fs::path seq = dir_->path() / "tiny_sequence";
  fs::create_directories(seq / "rgb");
  const cv::Mat scene = cv::imread(scene_, cv::IMREAD_GRAYSCALE);
  std::ofstream list(seq / "rgb.txt");
  list << "# color images\n# file: 'tiny'\n# timestamp filename\n";
  for (int k = 0; k < 4; ++k) {
    cv::Mat shifted;
    const cv::Mat m = (cv::Mat_<double>(2, 3) << 1, 0, 2 * k, 0, 1, k);
    cv::warpAffine(scene, shifted, m, scene.size(), cv::INTER_NEAREST, cv::BORDER_REFLECT);
    const std::string name = "rgb/" + std::to_string(100 + k) + ".5.png";
    ASSERT_TRUE(cv::imwrite((seq / name).string(), shifted));
    list << 100 + k << ".5 " << name << "\n";
  }
  list.close();
  const std::string d = seq.string();

  const Result whole = run({"sim", "--dataset", d, "--record", path("whole.simrec")});
  ASSERT_EQ(whole.status, 0) << whole.out << whole.err;
  const std::string summary = lines_of(whole.out).back();
  EXPECT_EQ(summary.rfind("frames: 4, mismatching: 0, match-mismatching: 0, ", 0), 0u) << summary;

  fs::create_directories(dir_->path() / "shards");
  for (int i = 0; i < 3; ++i) {
    const std::string rec = path("shards/s" + std::to_string(i) + ".simrec");
    const Result r = run({"sim", "--dataset", d, "--shard", std::to_string(i) + "/3", "--record", rec});
    ASSERT_EQ(r.status, 0) << r.out << r.err;
    EXPECT_NE(r.out.find("shard " + std::to_string(i) + "/3: frames "), std::string::npos) << r.out;
  }
  const Result merged = run({"sim", "--merge", path("shards")});
  ASSERT_EQ(merged.status, 0) << merged.out << merged.err;
  EXPECT_EQ(lines_of(merged.out).back(), summary);
  // Frame for frame the same results and cycles: the whole run's record is
  // the shards' records together.
  std::string frames_of_shards;
  for (int i = 0; i < 3; ++i) {
    const std::vector<std::string> lines =
        lines_of(slurp(path("shards/s" + std::to_string(i) + ".simrec")));
    for (size_t k = 3; k < lines.size(); ++k) frames_of_shards += lines[k] + "\n";
  }
  std::string frames_of_whole;
  const std::vector<std::string> lines = lines_of(slurp(path("whole.simrec")));
  ASSERT_EQ(lines.size(), 7u);
  for (size_t k = 3; k < lines.size(); ++k) frames_of_whole += lines[k] + "\n";
  EXPECT_EQ(frames_of_shards, frames_of_whole);

  // A skipped range is a run of its own: frame 4 as frame 1 of 1.
  const Result tail = run({"sim", "--dataset", d, "--skip", "3"});
  ASSERT_EQ(tail.status, 0) << tail.out << tail.err;
  EXPECT_EQ(lines_of(tail.out).back().rfind("frames: 1, mismatching: 0, ", 0), 0u) << tail.out;
  EXPECT_EQ(lines_of(tail.out).front().rfind("[1/1] 103.5: ", 0), 0u) << tail.out;

  EXPECT_TRUE(usage_error(run({"sim", "--dataset", d, "--shard", "3/3"})));
  EXPECT_TRUE(usage_error(run({"sim", "--dataset", d, "--shard", "1"})));
  EXPECT_TRUE(usage_error(run({"sim", "--dataset", d, "--shard", "-1/2"})));
}

// --merge refuses what would count a frame twice or not at all, and records
// of another run; a missing or mismatching frame fails the merged run.
TEST_F(Cli, SimMergeChecksTheRecords) {
  const std::string head = "# eslam sim record 1\nrun: seq skip=0 frames=3\ntotal: 3\n";
  const std::string a = write_bytes("a.simrec", head + "1 1.0 ok ok 100 10\n2 2.0 ok ok 300 30\n");
  const std::string b = write_bytes("b.simrec", head + "3 3.0 ok ok 200 20\n");
  const Result ok = run({"sim", "--merge", a + "," + b});
  ASSERT_EQ(ok.status, 0) << ok.out << ok.err;
  EXPECT_EQ(lines_of(ok.out).back(),
            "frames: 3, mismatching: 0, match-mismatching: 0, cycles/frame median: 200, "
            "match cycles median: 20");

  const Result twice = run({"sim", "--merge", a + "," + a + "," + b});
  EXPECT_TRUE(runtime_error(twice, "sim", "frame 1 is in more than one record"));

  const Result gap = run({"sim", "--merge", a});
  EXPECT_EQ(gap.status, 1) << gap.out;
  EXPECT_NE(gap.out.find("missing: 1 of 3 frames (first 3)"), std::string::npos) << gap.out;

  const std::string bad = write_bytes("bad.simrec", head + "3 3.0 MISMATCH ok 200 20\n");
  const Result mismatch = run({"sim", "--merge", a + "," + bad});
  EXPECT_EQ(mismatch.status, 1) << mismatch.out;
  EXPECT_NE(mismatch.out.find("frame 3 (3.0): feature records differ"), std::string::npos)
      << mismatch.out;
  EXPECT_NE(mismatch.out.find("frames: 3, mismatching: 1, match-mismatching: 0"),
            std::string::npos)
      << mismatch.out;

  const std::string other = write_bytes(
      "other.simrec", "# eslam sim record 1\nrun: seq skip=0 frames=4\ntotal: 4\n4 4.0 ok ok 1 1\n");
  EXPECT_TRUE(runtime_error(run({"sim", "--merge", a + "," + other}), "sim", "different runs"));
  const std::string junk = write_bytes("junk.simrec", head + "1 1.0 ok maybe 100 10\n");
  EXPECT_TRUE(runtime_error(run({"sim", "--merge", junk}), "sim", "junk.simrec:4: expected ok or MISMATCH"));
  EXPECT_TRUE(runtime_error(run({"sim", "--merge", write_bytes("x.simrec", "hello\n")}), "sim",
                            "x.simrec:1: not an 'eslam sim --record' file"));
  EXPECT_TRUE(runtime_error(run({"sim", "--merge", path("none.simrec")}), "sim", "cannot read"));
  EXPECT_TRUE(usage_error(run({"sim", "--merge", a, "--dataset", "x"})));
}

}  // namespace
