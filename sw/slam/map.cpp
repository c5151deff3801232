#include "slam/map.h"

#include <stdexcept>
#include <string>

namespace eslam::slam {

void Map::add_point(MapPoint p) {
  p.id = next_id_++;
  points_.push_back(p);
  ++version_;
}

void Map::set_local_points(std::vector<int> indices) {
  for (size_t i = 0; i < indices.size(); ++i)
    if (indices[i] < 0 || static_cast<size_t>(indices[i]) >= points_.size() ||
        (i > 0 && indices[i] <= indices[i - 1]))
      throw std::runtime_error("Map::set_local_points: index " + std::to_string(indices[i]) +
                               " is out of range or out of order (" +
                               std::to_string(points_.size()) + " points)");
  local_points_ = std::move(indices);
  local_version_ = version_;
  has_local_ = true;
}

void Map::clear() {
  points_.clear();
  keyframes_.clear();
  local_points_.clear();
  has_local_ = false;
  ++version_;
}

}  // namespace eslam::slam
