#include "io/records.h"

#include <algorithm>
#include <stdexcept>
#include <string>

namespace eslam {
namespace {

template <size_t N>
void put(std::array<uint8_t, N>& r, int offset, uint64_t v, int bytes) {
  for (int i = 0; i < bytes; ++i) r[offset + i] = static_cast<uint8_t>(v >> (8 * i));
}

template <size_t N>
uint64_t get(const std::array<uint8_t, N>& r, int offset, int bytes) {
  uint64_t v = 0;
  for (int i = 0; i < bytes; ++i) v |= uint64_t{r[offset + i]} << (8 * i);
  return v;
}

}  // namespace

FeatureRecord pack_feature(const Feature& f) {
  using namespace tables;
  FeatureRecord r{};
  put(r, kFeatureRecordXOffset, static_cast<uint16_t>(f.x), 2);
  put(r, kFeatureRecordYOffset, static_cast<uint16_t>(f.y), 2);
  put(r, kFeatureRecordLevelOffset, static_cast<uint8_t>(f.level), 1);
  put(r, kFeatureRecordOrientationOffset, static_cast<uint8_t>(f.orientation), 1);
  put(r, kFeatureRecordFlagsOffset, f.strong ? 1u : 0u, 1);
  put(r, kFeatureRecordScoreOffset, static_cast<uint32_t>(f.score), 4);
  for (int i = 0; i < 32; ++i) r[kFeatureRecordDescriptorOffset + i] = f.descriptor[i];
  return r;
}

Feature unpack_feature(const FeatureRecord& r) {
  using namespace tables;
  if (get(r, kFeatureRecordReserved0Offset, 1) != 0 || get(r, kFeatureRecordReserved1Offset, 4) != 0 ||
      (r[kFeatureRecordFlagsOffset] & 0xFE) != 0)
    throw std::runtime_error("feature record has non-zero reserved bytes (corrupt result buffer?)");
  Feature f;
  f.x = static_cast<int>(get(r, kFeatureRecordXOffset, 2));
  f.y = static_cast<int>(get(r, kFeatureRecordYOffset, 2));
  f.level = static_cast<int>(get(r, kFeatureRecordLevelOffset, 1));
  f.orientation = static_cast<int>(get(r, kFeatureRecordOrientationOffset, 1));
  f.score = static_cast<int32_t>(static_cast<uint32_t>(get(r, kFeatureRecordScoreOffset, 4)));
  f.strong = (r[kFeatureRecordFlagsOffset] & 1) != 0;
  if (f.level >= kPyramidLevels || f.orientation >= kRsbriefBins)
    throw std::runtime_error("feature record has level " + std::to_string(f.level) +
                             " / orientation " + std::to_string(f.orientation) +
                             " out of range (corrupt result buffer?)");
  for (int i = 0; i < 32; ++i) f.descriptor[i] = r[kFeatureRecordDescriptorOffset + i];
  return f;
}

MatchRecord pack_match(const MatchResult& m) {
  using namespace tables;
  MatchRecord r{};
  put(r, kMatchRecordBestIndexOffset, m.best_index, 4);
  put(r, kMatchRecordBestDistanceOffset, m.best_distance, 2);
  put(r, kMatchRecordSecondDistanceOffset, m.second_distance, 2);
  return r;
}

GuidedEntryRecord pack_guided_entry(const GuidedEntry& e) {
  using namespace tables;
  GuidedEntryRecord r{};
  std::copy(e.descriptor.begin(), e.descriptor.end(), r.begin() + kGuidedEntryDescriptorOffset);
  put(r, kGuidedEntryUOffset, e.u, 2);
  put(r, kGuidedEntryVOffset, e.v, 2);
  put(r, kGuidedEntryLevelLoOffset, e.level_lo, 1);
  put(r, kGuidedEntryLevelHiOffset, e.level_hi, 1);
  return r;
}

MatchResult unpack_match(const MatchRecord& r) {
  using namespace tables;
  MatchResult m;
  m.best_index = static_cast<uint32_t>(get(r, kMatchRecordBestIndexOffset, 4));
  m.best_distance = static_cast<uint16_t>(get(r, kMatchRecordBestDistanceOffset, 2));
  m.second_distance = static_cast<uint16_t>(get(r, kMatchRecordSecondDistanceOffset, 2));
  return m;
}

}  // namespace eslam
