#include "slam/map.h"

namespace eslam::slam {

void Map::add_point(MapPoint p) {
  p.id = next_id_++;
  points_.push_back(p);
  ++version_;
}

void Map::clear() {
  points_.clear();
  keyframes_.clear();
  ++version_;
}

}  // namespace eslam::slam
