// Result record byte images (io/records.h): every field at its
// tables::kFeatureRecord*/kMatchRecord* offset, little-endian; round trips;
// corrupt records rejected.
#include <gtest/gtest.h>

#include <array>
#include <cstdint>
#include <random>
#include <stdexcept>
#include <string>
#include <vector>

#include "common/tables.h"
#include "io/records.h"
#include "support/features.h"

namespace eslam {
namespace {

using namespace tables;

Feature chosen_feature() {
  const int32_t negative_score = static_cast<int32_t>(0x89ABCDEFu);
  return test::make_feature(3, 0x1234, 0x5678, negative_score, 31, 0xA0);
}

Feature random_feature(std::mt19937_64& rng) {
  Feature f;
  f.x = static_cast<int>(rng() % 65536);
  f.y = static_cast<int>(rng() % 65536);
  f.level = static_cast<int>(rng() % kPyramidLevels);
  f.orientation = static_cast<int>(rng() % kRsbriefBins);
  f.score = static_cast<int32_t>(static_cast<uint32_t>(rng()));
  f.strong = (rng() & 1) != 0;
  for (auto& b : f.descriptor) b = static_cast<uint8_t>(rng());
  return f;
}

TEST(Records, Sizes) {
  EXPECT_EQ(kFeatureRecordBytes, 48);
  EXPECT_EQ(sizeof(FeatureRecord), 48u);
  EXPECT_EQ(kMatchRecordBytes, 8);
  EXPECT_EQ(sizeof(MatchRecord), 8u);
}

// The fields, each {offset, size}, cover bytes 0 .. record_bytes - 1 of the
// record exactly once.
void expect_fields_tile(const std::vector<std::array<int, 2>>& fields, int record_bytes) {
  std::vector<int> used(record_bytes, 0);
  for (const auto& f : fields)
    for (int i = 0; i < f[1]; ++i) {
      ASSERT_LT(f[0] + i, record_bytes);
      ++used[f[0] + i];
    }
  for (int i = 0; i < record_bytes; ++i) EXPECT_EQ(used[i], 1) << "byte " << i;
}

TEST(Records, FeatureFieldsTileTheRecord) {
  // offset, size of every field: together they cover bytes 0..47 once.
  expect_fields_tile({{kFeatureRecordXOffset, 2},
                      {kFeatureRecordYOffset, 2},
                      {kFeatureRecordLevelOffset, 1},
                      {kFeatureRecordOrientationOffset, 1},
                      {kFeatureRecordFlagsOffset, 1},
                      {kFeatureRecordReserved0Offset, 1},
                      {kFeatureRecordScoreOffset, 4},
                      {kFeatureRecordReserved1Offset, 4},
                      {kFeatureRecordDescriptorOffset, 32}},
                     kFeatureRecordBytes);
}

TEST(Records, MatchFieldsTileTheRecord) {
  expect_fields_tile({{kMatchRecordBestIndexOffset, 4},
                      {kMatchRecordBestDistanceOffset, 2},
                      {kMatchRecordSecondDistanceOffset, 2}},
                     kMatchRecordBytes);
}

TEST(Records, PackFeatureRawBytes) {
  const FeatureRecord r = pack_feature(chosen_feature());
  std::array<uint8_t, 48> want{};
  want[kFeatureRecordXOffset + 0] = 0x34;
  want[kFeatureRecordXOffset + 1] = 0x12;
  want[kFeatureRecordYOffset + 0] = 0x78;
  want[kFeatureRecordYOffset + 1] = 0x56;
  want[kFeatureRecordLevelOffset] = 3;
  want[kFeatureRecordOrientationOffset] = 31;
  want[kFeatureRecordFlagsOffset] = 0x01;
  want[kFeatureRecordReserved0Offset] = 0;
  want[kFeatureRecordScoreOffset + 0] = 0xEF;
  want[kFeatureRecordScoreOffset + 1] = 0xCD;
  want[kFeatureRecordScoreOffset + 2] = 0xAB;
  want[kFeatureRecordScoreOffset + 3] = 0x89;
  for (int i = 0; i < 4; ++i) want[kFeatureRecordReserved1Offset + i] = 0;
  for (int i = 0; i < 32; ++i) want[kFeatureRecordDescriptorOffset + i] = static_cast<uint8_t>(0xA0 + i);
  for (int i = 0; i < 48; ++i) EXPECT_EQ(int{r[i]}, int{want[i]}) << "byte " << i;
}

TEST(Records, PackFeatureWeakHasFlagsZero) {
  Feature f = chosen_feature();
  f.strong = false;
  const FeatureRecord r = pack_feature(f);
  EXPECT_EQ(r[kFeatureRecordFlagsOffset], 0);
  EXPECT_EQ(r[kFeatureRecordReserved0Offset], 0);
}

TEST(Records, PackFeatureExtremeValues) {
  // Level 0, x 65535, y 0, the lowest score, weak, orientation 0, every descriptor bit set.
  Feature f{0, 65535, 0, INT32_MIN, false, 0, {}};
  f.descriptor.fill(0xFF);
  FeatureRecord r = pack_feature(f);
  EXPECT_EQ(r[kFeatureRecordXOffset], 0xFF);
  EXPECT_EQ(r[kFeatureRecordXOffset + 1], 0xFF);
  EXPECT_EQ(r[kFeatureRecordYOffset], 0);
  EXPECT_EQ(r[kFeatureRecordYOffset + 1], 0);
  EXPECT_EQ(r[kFeatureRecordScoreOffset + 0], 0x00);
  EXPECT_EQ(r[kFeatureRecordScoreOffset + 3], 0x80);
  EXPECT_EQ(unpack_feature(r), f);

  f.score = -1;
  r = pack_feature(f);
  for (int i = 0; i < 4; ++i) EXPECT_EQ(r[kFeatureRecordScoreOffset + i], 0xFF);
  for (int i = 0; i < 4; ++i) EXPECT_EQ(r[kFeatureRecordReserved1Offset + i], 0);
  EXPECT_EQ(unpack_feature(r).score, -1);

  f.score = INT32_MAX;
  EXPECT_EQ(unpack_feature(pack_feature(f)).score, INT32_MAX);
}

TEST(Records, UnpackPackIsIdentityForRandomFeatures) {
  std::mt19937_64 rng(42);
  int strong = 0, weak = 0;
  for (int k = 0; k < 2000; ++k) {
    const Feature f = random_feature(rng);
    (f.strong ? strong : weak)++;
    const Feature back = unpack_feature(pack_feature(f));
    ASSERT_EQ(back, f) << "feature " << k;
    ASSERT_EQ(pack_feature(back), pack_feature(f));
  }
  EXPECT_GT(strong, 0);
  EXPECT_GT(weak, 0);
  const Feature c = chosen_feature();
  EXPECT_EQ(unpack_feature(pack_feature(c)), c);
}

TEST(Records, UnpackBoundaryFieldsAccepted) {
  Feature f = chosen_feature();
  f.level = kPyramidLevels - 1;
  f.orientation = kRsbriefBins - 1;
  EXPECT_EQ(unpack_feature(pack_feature(f)), f);
  f.level = 0;
  f.orientation = 0;
  EXPECT_EQ(unpack_feature(pack_feature(f)), f);
}

TEST(Records, UnpackRejectsNonZeroReservedBytes) {
  const FeatureRecord good = pack_feature(chosen_feature());
  for (uint8_t v : {uint8_t{1}, uint8_t{0x80}, uint8_t{0xFF}}) {
    FeatureRecord r = good;
    r[kFeatureRecordReserved0Offset] = v;
    EXPECT_THROW(unpack_feature(r), std::runtime_error) << "reserved0 = " << int{v};
    for (int i = 0; i < 4; ++i) {
      r = good;
      r[kFeatureRecordReserved1Offset + i] = v;
      EXPECT_THROW(unpack_feature(r), std::runtime_error)
          << "reserved1 byte " << i << " = " << int{v};
    }
  }
}

TEST(Records, UnpackRejectsFlagBitsOtherThanBitZero) {
  const FeatureRecord good = pack_feature(chosen_feature());
  for (int bit = 1; bit < 8; ++bit) {
    for (uint8_t base : {uint8_t{0}, uint8_t{1}}) {
      FeatureRecord r = good;
      r[kFeatureRecordFlagsOffset] = static_cast<uint8_t>(base | (1u << bit));
      EXPECT_THROW(unpack_feature(r), std::runtime_error) << "flags " << int{r[kFeatureRecordFlagsOffset]};
    }
  }
  FeatureRecord r = good;
  r[kFeatureRecordFlagsOffset] = 0;
  EXPECT_FALSE(unpack_feature(r).strong);
  r[kFeatureRecordFlagsOffset] = 1;
  EXPECT_TRUE(unpack_feature(r).strong);
}

TEST(Records, UnpackRejectsLevelOutOfRange) {
  const FeatureRecord good = pack_feature(chosen_feature());
  for (int level : {4, 5, 127, 128, 255}) {
    FeatureRecord r = good;
    r[kFeatureRecordLevelOffset] = static_cast<uint8_t>(level);
    EXPECT_THROW(unpack_feature(r), std::runtime_error) << "level " << level;
  }
}

TEST(Records, UnpackRejectsOrientationOutOfRange) {
  const FeatureRecord good = pack_feature(chosen_feature());
  for (int o : {32, 33, 128, 255}) {
    FeatureRecord r = good;
    r[kFeatureRecordOrientationOffset] = static_cast<uint8_t>(o);
    EXPECT_THROW(unpack_feature(r), std::runtime_error) << "orientation " << o;
  }
}

TEST(Records, UnpackErrorMentionsCorruption) {
  FeatureRecord r = pack_feature(chosen_feature());
  r[kFeatureRecordLevelOffset] = 9;
  try {
    unpack_feature(r);
    FAIL() << "accepted level 9";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("level 9"), std::string::npos) << e.what();
  }
}

TEST(Records, PackMatchRawBytes) {
  const MatchRecord r = pack_match(MatchResult{0x01020304u, 0x0506, 0x0708});
  uint8_t want[8] = {};
  want[kMatchRecordBestIndexOffset + 0] = 0x04;
  want[kMatchRecordBestIndexOffset + 1] = 0x03;
  want[kMatchRecordBestIndexOffset + 2] = 0x02;
  want[kMatchRecordBestIndexOffset + 3] = 0x01;
  want[kMatchRecordBestDistanceOffset + 0] = 0x06;
  want[kMatchRecordBestDistanceOffset + 1] = 0x05;
  want[kMatchRecordSecondDistanceOffset + 0] = 0x08;
  want[kMatchRecordSecondDistanceOffset + 1] = 0x07;
  for (int i = 0; i < 8; ++i) EXPECT_EQ(int{r[i]}, int{want[i]}) << "byte " << i;
}

TEST(Records, PackMatchNoneIsAllOnes) {
  const MatchRecord r = pack_match(MatchResult{});
  for (int i = 0; i < 8; ++i) EXPECT_EQ(r[i], 0xFF) << "byte " << i;
  const MatchResult back = unpack_match(r);
  EXPECT_EQ(back.best_index, kNoIndex);
  EXPECT_EQ(back.best_distance, kNoDistance);
  EXPECT_EQ(back.second_distance, kNoDistance);
}

TEST(Records, MatchRoundTrip) {
  const std::vector<MatchResult> cases = {
      {0, 0, 0},       {0, 0, kNoDistance},          {kNoIndex, kNoDistance, kNoDistance},
      {1023, 256, 256}, {0xFFFFFFFEu, 255, 256},     {7, 12, 40}};
  for (const MatchResult& m : cases) {
    const MatchResult back = unpack_match(pack_match(m));
    EXPECT_EQ(back, m) << m.best_index << " " << m.best_distance << " " << m.second_distance;
  }
  std::mt19937_64 rng(7);
  for (int k = 0; k < 1000; ++k) {
    MatchResult m;
    m.best_index = static_cast<uint32_t>(rng());
    m.best_distance = static_cast<uint16_t>(rng());
    m.second_distance = static_cast<uint16_t>(rng());
    ASSERT_EQ(unpack_match(pack_match(m)), m);
  }
}

TEST(Records, UnpackMatchReadsLittleEndian) {
  MatchRecord r{};
  r[kMatchRecordBestIndexOffset + 1] = 0x02;  // 0x200
  r[kMatchRecordBestDistanceOffset] = 0x00;
  r[kMatchRecordBestDistanceOffset + 1] = 0x01;  // 256
  r[kMatchRecordSecondDistanceOffset] = 0xFF;    // 255
  const MatchResult m = unpack_match(r);
  EXPECT_EQ(m.best_index, 0x200u);
  EXPECT_EQ(m.best_distance, 256);
  EXPECT_EQ(m.second_distance, 255);
}

}  // namespace
}  // namespace eslam
