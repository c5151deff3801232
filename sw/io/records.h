// The byte images of the accelerator's result records (layout generated into
// common/tables.h and rtl/eslam_pkg.sv): what the AXI write master stores and
// what the driver reads back.
#pragma once

#include <array>
#include <cstdint>

#include "common/tables.h"
#include "feature/feature.h"
#include "match/brief_matcher.h"
#include "match/guided_matcher.h"

namespace eslam {

using FeatureRecord = std::array<uint8_t, tables::kFeatureRecordBytes>;
using MatchRecord = std::array<uint8_t, tables::kMatchRecordBytes>;
using GuidedEntryRecord = std::array<uint8_t, tables::kGuidedEntryBytes>;

FeatureRecord pack_feature(const Feature& f);
// Throws std::runtime_error when a reserved byte is not zero or a field is out
// of range (a corrupt result buffer).
Feature unpack_feature(const FeatureRecord& r);

MatchRecord pack_match(const MatchResult& m);
MatchResult unpack_match(const MatchRecord& r);

// A guided map entry (docs/spec.md 9.1), reserved bytes zero.
GuidedEntryRecord pack_guided_entry(const GuidedEntry& e);

}  // namespace eslam
