// A map point's descriptor from all its looks (ORB-SLAM's
// ComputeDistinctiveDescriptors): of the descriptors its key frames observed
// it with (Observation::descriptor), the one with the smallest median Hamming
// distance to the others. Run in MU on the points the new key frame observes,
// so FM compares a feature with the point's most typical look, not only with
// the one it was created with.
#pragma once

#include <cstdint>
#include <vector>

#include "feature/feature.h"
#include "slam/map.h"

namespace eslam::slam {

// The medoid by median distance (ties: the earlier); `looks` must not be empty.
Descriptor distinctive_descriptor(const std::vector<Descriptor>& looks);

// Sets the descriptor of every point whose id is in `ids` (ascending) that key
// frames observe. Returns the number changed.
int update_descriptors(Map& map, const std::vector<uint64_t>& ids);

}  // namespace eslam::slam
