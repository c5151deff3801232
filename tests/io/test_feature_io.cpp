// Feature text files (io/feature_io.h): exact text written, round trips, and
// every malformed line rejected with "NAME:LINE:" in the message.
#include <gtest/gtest.h>

#include <climits>
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

#include "io/feature_io.h"
#include "support/features.h"
#include "support/temp_dir.h"

namespace eslam {
namespace {

using test::make_feature;

// 64 hex digits: bytes 00 01 02 ... 1f.
const std::string kHex0to31 = "000102030405060708090a0b0c0d0e0f101112131415161718191a1b1c1d1e1f";
const std::string kGoodLine = "0 10 20 -5 3 " + kHex0to31;

std::string written(const std::vector<Feature>& fs) {
  std::ostringstream out;
  write_features(out, fs);
  return out.str();
}

std::vector<Feature> parse(const std::string& text, const std::string& name = "feats.txt") {
  std::istringstream in(text);
  return read_features(in, name);
}

// The message of the runtime_error that reading `text` throws ("" when none).
std::string error_of(const std::string& text, const std::string& name = "feats.txt") {
  try {
    parse(text, name);
  } catch (const std::runtime_error& e) {
    return e.what();
  } catch (const std::exception& e) {
    return std::string("WRONG EXCEPTION TYPE: ") + e.what();
  }
  return "";
}

// A file whose line 3 (after the header and one good line) is `bad`.
std::string with_bad_third_line(const std::string& bad) {
  return std::string(kFeatureHeader) + "\n" + kGoodLine + "\n" + bad + "\n" + kGoodLine + "\n";
}

void expect_rejected_at_line_3(const std::string& bad) {
  const std::string msg = error_of(with_bad_third_line(bad), "q.feat");
  ASSERT_FALSE(msg.empty()) << "accepted: '" << bad << "'";
  EXPECT_NE(msg.find("q.feat:3:"), std::string::npos) << "line '" << bad << "' gave: " << msg;
  EXPECT_EQ(msg.find("WRONG EXCEPTION TYPE"), std::string::npos) << msg;
}

// ---------------------------------------------------------------- writing

TEST(FeatureIo, HeaderLineIsExact) {
  const std::string text = written({});
  EXPECT_EQ(text, std::string(kFeatureHeader) + "\n");
  EXPECT_EQ(std::string(kFeatureHeader), "# level x y score orientation descriptor");
  const std::string one = written({make_feature(0, 1, 2, 3, 4, 0)});
  EXPECT_EQ(one.substr(0, one.find('\n')), "# level x y score orientation descriptor");
}

TEST(FeatureIo, WritesExactLines) {
  const std::string text =
      written({make_feature(3, 65535, 0, INT32_MIN, 31, 0), make_feature(0, 0, 65535, INT32_MAX, 0, 0)});
  EXPECT_EQ(text, std::string(kFeatureHeader) + "\n" + "3 65535 0 -2147483648 31 " + kHex0to31 +
                      "\n" + "0 0 65535 2147483647 0 " + kHex0to31 + "\n");
}

TEST(FeatureIo, DescriptorToHexIsByteZeroFirstLowerCase) {
  Descriptor d{};
  d[0] = 0xAB;
  d[1] = 0x01;
  d[30] = 0xF0;
  d[31] = 0xCD;
  EXPECT_EQ(descriptor_to_hex(d),
            "ab01" + std::string(28 * 2, '0') + "f0cd");
  Descriptor seq;
  for (int i = 0; i < 32; ++i) seq[i] = static_cast<uint8_t>(i);
  EXPECT_EQ(descriptor_to_hex(seq), kHex0to31);
  Descriptor ff;
  ff.fill(0xFF);
  EXPECT_EQ(descriptor_to_hex(ff), std::string(64, 'f'));
}

TEST(FeatureIo, DescriptorHexRoundTripsEveryByteValue) {
  for (int base = 0; base < 256; base += 32) {
    Descriptor d;
    for (int i = 0; i < 32; ++i) d[i] = static_cast<uint8_t>(base + i);
    const std::string hex = descriptor_to_hex(d);
    ASSERT_EQ(hex.size(), 64u);
    EXPECT_EQ(descriptor_from_hex(hex), d);
  }
  // Upper-case digits are hex digits too.
  Descriptor d{};
  d[0] = 0xAB;
  EXPECT_EQ(descriptor_from_hex("AB" + std::string(62, '0')), d);
  EXPECT_THROW(descriptor_from_hex(std::string(63, '0')), std::invalid_argument);
  EXPECT_THROW(descriptor_from_hex(std::string(65, '0')), std::invalid_argument);
  EXPECT_THROW(descriptor_from_hex(std::string(63, '0') + "g"), std::invalid_argument);
}

// ---------------------------------------------------------------- round trip

TEST(FeatureIo, RoundTripAllFields) {
  std::vector<Feature> fs;
  // Eight features cover all 256 descriptor byte values.
  for (int k = 0; k < 8; ++k)
    fs.push_back(make_feature(k % 4, 1000 * k, 65535 - 7 * k, -1000 * k - 1, 4 * k + 3,
                              static_cast<uint8_t>(32 * k)));
  fs.push_back(make_feature(3, 65535, 65535, INT32_MIN, 31, 0x10));
  fs.push_back(make_feature(0, 0, 0, INT32_MAX, 0, 0xE0));
  fs.push_back(make_feature(2, 17, 18, -1, 29, 0x80));
  fs.push_back(make_feature(1, 65535, 0, 0, 30, 0x7F));
  const std::vector<Feature> back = parse(written(fs));
  ASSERT_EQ(back.size(), fs.size());
  for (size_t i = 0; i < fs.size(); ++i) EXPECT_EQ(back[i], fs[i]) << "feature " << i;
  EXPECT_EQ(back[8].score, INT32_MIN);
  EXPECT_EQ(back[9].score, INT32_MAX);
  EXPECT_EQ(back[8].x, 65535);
  EXPECT_EQ(back[8].level, 3);
}

TEST(FeatureIo, RoundTripThroughFile) {
  const test::TempDir dir("feature_io");
  const std::string path = dir.file("f.txt");
  const std::vector<Feature> feats = {make_feature(1, 2, 3, -4, 5, 6),
                                      make_feature(3, 65535, 65535, INT32_MIN, 31, 250)};
  {
    std::ofstream out(path);
    write_features(out, feats);
  }
  std::vector<Feature> back;
  EXPECT_NO_THROW(back = read_features_file(path));
  ASSERT_EQ(back.size(), 2u);
  EXPECT_EQ(back[0], feats[0]);
  EXPECT_EQ(back[1], feats[1]);
}

TEST(FeatureIo, EmptyFileAndHeaderOnlyGiveNoFeatures) {
  EXPECT_TRUE(parse("").empty());
  EXPECT_TRUE(parse(std::string(kFeatureHeader) + "\n").empty());
}

TEST(FeatureIo, BlankAndCommentLinesSkipped) {
  const std::string text = std::string("\n") + kFeatureHeader + "\n\n# a comment\n" + kGoodLine +
                           "\n\n#another\n" + kGoodLine + "\n\n";
  const std::vector<Feature> back = parse(text);
  ASSERT_EQ(back.size(), 2u);
  EXPECT_EQ(back[0], make_feature(0, 10, 20, -5, 3, 0));
  EXPECT_EQ(back[1], back[0]);
}

TEST(FeatureIo, SkippedLinesStillCountForLineNumbers) {
  const std::string text = std::string(kFeatureHeader) + "\n\n# c\n" + kGoodLine + "\nbad line\n";
  const std::string msg = error_of(text, "x.txt");
  EXPECT_NE(msg.find("x.txt:5:"), std::string::npos) << msg;
}

TEST(FeatureIo, CrlfLineEndsAccepted) {
  const std::string text = std::string(kFeatureHeader) + "\r\n" + kGoodLine + "\r\n\r\n# c\r\n" +
                           "3 65535 7 -2147483648 31 " + std::string(64, 'f') + "\r\n";
  std::vector<Feature> back;
  ASSERT_NO_THROW(back = parse(text));
  ASSERT_EQ(back.size(), 2u);
  EXPECT_EQ(back[0], make_feature(0, 10, 20, -5, 3, 0));
  EXPECT_EQ(back[1].level, 3);
  EXPECT_EQ(back[1].x, 65535);
  EXPECT_EQ(back[1].y, 7);
  EXPECT_EQ(back[1].score, INT32_MIN);
  EXPECT_EQ(back[1].orientation, 31);
  Descriptor ff;
  ff.fill(0xFF);
  EXPECT_EQ(back[1].descriptor, ff);
}

TEST(FeatureIo, LastLineWithoutNewline) {
  const std::vector<Feature> back = parse(std::string(kFeatureHeader) + "\n" + kGoodLine);
  ASSERT_EQ(back.size(), 1u);
  EXPECT_EQ(back[0], make_feature(0, 10, 20, -5, 3, 0));
}

TEST(FeatureIo, BoundaryValuesAccepted) {
  const std::vector<Feature> back =
      parse("0 0 0 -2147483648 0 " + kHex0to31 + "\n3 65535 65535 2147483647 31 " + kHex0to31 + "\n");
  ASSERT_EQ(back.size(), 2u);
  EXPECT_EQ(back[0].score, INT32_MIN);
  EXPECT_EQ(back[1].score, INT32_MAX);
  EXPECT_EQ(back[1].x, 65535);
  EXPECT_EQ(back[1].y, 65535);
}

// ---------------------------------------------------------------- malformed

TEST(FeatureIoMalformed, TooFewFields) {
  expect_rejected_at_line_3("0 10 20 -5 3");
  expect_rejected_at_line_3("0");
  expect_rejected_at_line_3(kHex0to31);
}

TEST(FeatureIoMalformed, TooManyFields) {
  expect_rejected_at_line_3(kGoodLine + " 7");
  expect_rejected_at_line_3("0 " + kGoodLine);
}

TEST(FeatureIoMalformed, NonNumericX) {
  expect_rejected_at_line_3("0 abc 20 -5 3 " + kHex0to31);
  expect_rejected_at_line_3("0 - 20 -5 3 " + kHex0to31);
  expect_rejected_at_line_3("0 1.5 20 -5 3 " + kHex0to31);
}

TEST(FeatureIoMalformed, XOutOfRange) {
  expect_rejected_at_line_3("0 65536 20 -5 3 " + kHex0to31);
  expect_rejected_at_line_3("0 -1 20 -5 3 " + kHex0to31);
  expect_rejected_at_line_3("0 10 65536 -5 3 " + kHex0to31);
  expect_rejected_at_line_3("0 99999999999999999999 20 -5 3 " + kHex0to31);
}

TEST(FeatureIoMalformed, NegativeLevel) {
  expect_rejected_at_line_3("-1 10 20 -5 3 " + kHex0to31);
}

TEST(FeatureIoMalformed, NegativeOrientation) {
  expect_rejected_at_line_3("0 10 20 -5 -1 " + kHex0to31);
}

TEST(FeatureIoMalformed, ScoreBeyondInt32) {
  expect_rejected_at_line_3("0 10 20 2147483648 3 " + kHex0to31);
  expect_rejected_at_line_3("0 10 20 -2147483649 3 " + kHex0to31);
  expect_rejected_at_line_3("0 10 20 4294967296 3 " + kHex0to31);
}

TEST(FeatureIoMalformed, DescriptorLength) {
  expect_rejected_at_line_3("0 10 20 -5 3 " + kHex0to31.substr(0, 63));
  expect_rejected_at_line_3("0 10 20 -5 3 " + kHex0to31 + "0");
  expect_rejected_at_line_3("0 10 20 -5 3 " + kHex0to31.substr(0, 62));
}

TEST(FeatureIoMalformed, NonHexDigit) {
  std::string bad = kHex0to31;
  bad[10] = 'g';
  expect_rejected_at_line_3("0 10 20 -5 3 " + bad);
  bad = kHex0to31;
  bad[63] = 'x';
  expect_rejected_at_line_3("0 10 20 -5 3 " + bad);
  bad = kHex0to31;
  bad[0] = '-';
  expect_rejected_at_line_3("0 10 20 -5 3 " + bad);
}

TEST(FeatureIoMalformed, PartialNumbers) {
  expect_rejected_at_line_3("12abc 10 20 -5 3 " + kHex0to31);
  expect_rejected_at_line_3("0 12abc 20 -5 3 " + kHex0to31);
  expect_rejected_at_line_3("0 10 12abc -5 3 " + kHex0to31);
  expect_rejected_at_line_3("0 10 20 12abc 3 " + kHex0to31);
  expect_rejected_at_line_3("0 10 20 -5 12abc " + kHex0to31);
  expect_rejected_at_line_3("0 10 20 -5x 3 " + kHex0to31);
}

TEST(FeatureIoMalformed, FirstLineNumberIsOne) {
  const std::string msg = error_of("garbage\n", "first.txt");
  EXPECT_NE(msg.find("first.txt:1:"), std::string::npos) << msg;
}

TEST(FeatureIoMalformed, MessageNamesTheColumns) {
  const std::string msg = error_of(with_bad_third_line("0 65536 20 -5 3 " + kHex0to31), "q.feat");
  EXPECT_NE(msg.find("65536"), std::string::npos) << msg;
  EXPECT_NE(msg.find("level x y score orientation descriptor"), std::string::npos) << msg;
}

TEST(FeatureIo, MissingFileNamesThePath) {
  const test::TempDir dir("feature_io_missing");
  const std::string path = (dir.path() / "no_such_dir" / "missing.txt").string();
  try {
    read_features_file(path);
    FAIL() << "no exception for " << path;
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find(path), std::string::npos) << e.what();
  }
}

TEST(FeatureIo, FileErrorsNameThePathAndLine) {
  const test::TempDir dir("feature_io_bad");
  const std::string path = dir.file("bad.txt");
  {
    std::ofstream out(path);
    out << with_bad_third_line("0 10 20 -5 3 zz");
  }
  std::string msg;
  try {
    read_features_file(path);
  } catch (const std::runtime_error& e) {
    msg = e.what();
  }
  EXPECT_NE(msg.find(path + ":3:"), std::string::npos) << msg;
}

}  // namespace
}  // namespace eslam
