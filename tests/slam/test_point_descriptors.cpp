// A point's descriptor becomes its most typical look (the medoid by median
// Hamming distance) over the key frames that observe it.
#include <gtest/gtest.h>

#include "slam/point_descriptors.h"
#include "support/matching.h"

namespace eslam::slam {
namespace {

using eslam::test::bits;

Descriptor flip(const Descriptor& d, int first, int count) {
  return eslam::test::flip_range(d, first, count);
}

// A centre look and four others, each 4 bits from it on bits of its own (8
// from each other): the centre has median distance 4, the others 8.
std::vector<Descriptor> looks_around(const Descriptor& c) {
  return {flip(c, 100, 4), flip(c, 96, 4), c, flip(c, 200, 4), flip(c, 0, 4)};
}

TEST(PointDescriptors, TheMedoidByMedianDistance) {
  const Descriptor c = bits(0, 100);
  EXPECT_EQ(distinctive_descriptor(looks_around(c)), c);
  // Ties go to the earlier look.
  EXPECT_EQ(distinctive_descriptor({bits(0, 100), bits(0, 104), bits(0, 108)}), bits(0, 100));
  EXPECT_EQ(distinctive_descriptor({bits(0, 3)}), bits(0, 3));
  EXPECT_THROW(distinctive_descriptor({}), std::runtime_error);
}

TEST(PointDescriptors, PointsTakeTheirKeyFramesLooks) {
  Map map;
  MapPoint p;
  p.descriptor = bits(128, 100);  // as created: its outlying look
  map.add_point(p);
  map.add_point(p);
  for (const Descriptor& look : looks_around(bits(0, 100))) {
    KeyFrame kf;
    Observation o;
    o.point_id = map.points()[0].id;
    o.descriptor = look;
    kf.observations.push_back(o);
    map.add_keyframe(kf);
  }
  EXPECT_EQ(update_descriptors(map, {map.points()[0].id, map.points()[1].id}), 1);
  EXPECT_EQ(map.points()[0].descriptor, bits(0, 100));
  EXPECT_EQ(map.points()[1].descriptor, bits(128, 100));  // no key frame sees it
}

}  // namespace
}  // namespace eslam::slam
