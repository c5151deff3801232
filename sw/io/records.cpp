#include "io/records.h"

#include <algorithm>
#include <stdexcept>
#include <string>
#include <type_traits>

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

// A record's integer fields as (member, offset, bytes), one list that pack
// (visit = putter) and unpack (visit = getter) both walk.
template <class F, class Visit>  // F: Feature or const Feature
void feature_fields(F& f, Visit visit) {
  using namespace tables;
  visit(f.x, kFeatureRecordXOffset, 2);
  visit(f.y, kFeatureRecordYOffset, 2);
  visit(f.level, kFeatureRecordLevelOffset, 1);
  visit(f.orientation, kFeatureRecordOrientationOffset, 1);
  visit(f.score, kFeatureRecordScoreOffset, 4);
}

template <class M, class Visit>  // M: MatchResult or const MatchResult
void match_fields(M& m, Visit visit) {
  using namespace tables;
  visit(m.best_index, kMatchRecordBestIndexOffset, 4);
  visit(m.best_distance, kMatchRecordBestDistanceOffset, 2);
  visit(m.second_distance, kMatchRecordSecondDistanceOffset, 2);
}

// A field's low `bytes` bytes into r; a field from r (two's complement for
// the signed ones).
template <size_t N>
auto putter(std::array<uint8_t, N>& r) {
  return [&r](auto v, int offset, int bytes) { put(r, offset, static_cast<uint64_t>(v), bytes); };
}

template <size_t N>
auto getter(const std::array<uint8_t, N>& r) {
  return [&r](auto& v, int offset, int bytes) {
    using T = std::remove_reference_t<decltype(v)>;
    v = static_cast<T>(static_cast<std::make_unsigned_t<T>>(get(r, offset, bytes)));
  };
}

}  // namespace

FeatureRecord pack_feature(const Feature& f) {
  using namespace tables;
  FeatureRecord r{};
  feature_fields(f, putter(r));
  put(r, kFeatureRecordFlagsOffset, f.strong ? 1u : 0u, 1);
  for (int i = 0; i < 32; ++i) r[kFeatureRecordDescriptorOffset + i] = f.descriptor[i];
  return r;
}

Feature unpack_feature(const FeatureRecord& r) {
  using namespace tables;
  if (get(r, kFeatureRecordReserved0Offset, 1) != 0 || get(r, kFeatureRecordReserved1Offset, 4) != 0 ||
      (r[kFeatureRecordFlagsOffset] & 0xFE) != 0)
    throw std::runtime_error("feature record has non-zero reserved bytes (corrupt result buffer?)");
  Feature f;
  feature_fields(f, getter(r));
  f.strong = (r[kFeatureRecordFlagsOffset] & 1) != 0;
  if (f.level >= kPyramidLevels || f.orientation >= kRsbriefBins)
    throw std::runtime_error("feature record has level " + std::to_string(f.level) +
                             " / orientation " + std::to_string(f.orientation) +
                             " out of range (corrupt result buffer?)");
  for (int i = 0; i < 32; ++i) f.descriptor[i] = r[kFeatureRecordDescriptorOffset + i];
  return f;
}

MatchRecord pack_match(const MatchResult& m) {
  MatchRecord r{};
  match_fields(m, putter(r));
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
  MatchResult m;
  match_fields(m, getter(r));
  return m;
}

}  // namespace eslam
