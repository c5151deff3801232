// NMS (feature/nms.h): 3x3 non-maximum suppression on the key (strong, score),
// ties broken in favour of the first corner in raster order.
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdint>
#include <cstdlib>
#include <limits>
#include <random>
#include <tuple>
#include <utility>
#include <vector>

#include "feature/nms.h"

namespace {

using eslam::Corner;

constexpr int32_t kMin = std::numeric_limits<int32_t>::min();
constexpr int32_t kMax = std::numeric_limits<int32_t>::max();

bool raster_less(const Corner& a, const Corner& b) { return a.y != b.y ? a.y < b.y : a.x < b.x; }

// Runs NMS on the corners put into raster order; returns the survivors' positions.
std::vector<std::pair<int, int>> survivors(std::vector<Corner> corners, int w = 32, int h = 32, int margin = 0) {
  std::sort(corners.begin(), corners.end(), raster_less);
  std::vector<std::pair<int, int>> out;
  for (const Corner& c : eslam::suppress_non_maxima(corners, w, h, margin)) out.emplace_back(c.x, c.y);
  return out;
}

using Pos = std::vector<std::pair<int, int>>;

// Naive reference straight from the rule: p survives when for every other corner
// q with |dx|, |dy| <= 1, (strong, score)(p) > that of q if q is before p in
// raster order, >= if after; and p is at least `margin` from every edge.
std::vector<Corner> ref_nms(const std::vector<Corner>& corners, int w, int h, int margin) {
  std::vector<Corner> out;
  for (const Corner& p : corners) {
    if (p.x < margin || p.y < margin || p.x > w - 1 - margin || p.y > h - 1 - margin) continue;
    bool keep = true;
    for (const Corner& q : corners) {
      if (&q == &p) continue;
      if (std::abs(q.x - p.x) > 1 || std::abs(q.y - p.y) > 1) continue;
      const auto kp = std::make_tuple(p.strong, p.score);
      const auto kq = std::make_tuple(q.strong, q.score);
      const bool before = q.y < p.y || (q.y == p.y && q.x < p.x);
      if (before ? !(kp > kq) : !(kp >= kq)) keep = false;
    }
    if (keep) out.push_back(p);
  }
  return out;
}

const std::pair<int, int> kDirs[8] = {{-1, -1}, {0, -1}, {1, -1}, {-1, 0}, {1, 0}, {-1, 1}, {0, 1}, {1, 1}};

TEST(Nms, IsolatedCornerSurvives) {
  EXPECT_EQ(survivors({{10, 10, 5, false}}), (Pos{{10, 10}}));
  // Whatever its score: the empty neighbourhood does not count as score 0.
  EXPECT_EQ(survivors({{10, 10, -5, false}}), (Pos{{10, 10}}));
  EXPECT_EQ(survivors({{10, 10, kMin, false}}), (Pos{{10, 10}}));
  EXPECT_EQ(survivors({{10, 10, kMin, true}}), (Pos{{10, 10}}));
  EXPECT_TRUE(eslam::suppress_non_maxima({}, 32, 32, 0).empty());
}

TEST(Nms, HigherScoreWinsInEveryDirection) {
  for (const auto& [dx, dy] : kDirs) {
    SCOPED_TRACE(::testing::Message() << "neighbour at " << dx << "," << dy);
    const int qx = 10 + dx, qy = 10 + dy;
    EXPECT_EQ(survivors({{10, 10, 9, false}, {qx, qy, 5, false}}), (Pos{{10, 10}}));
    EXPECT_EQ(survivors({{10, 10, 5, false}, {qx, qy, 9, false}}), (Pos{{qx, qy}}));
    EXPECT_EQ(survivors({{10, 10, 9, true}, {qx, qy, 5, true}}), (Pos{{10, 10}}));
    EXPECT_EQ(survivors({{10, 10, 5, true}, {qx, qy, 9, true}}), (Pos{{qx, qy}}));
    // Negative scores order the same way: -5 > -9.
    EXPECT_EQ(survivors({{10, 10, -9, false}, {qx, qy, -5, false}}), (Pos{{qx, qy}}));
    // A difference of one at the ends of the int32 range.
    EXPECT_EQ(survivors({{10, 10, kMax, false}, {qx, qy, kMax - 1, false}}), (Pos{{10, 10}}));
    EXPECT_EQ(survivors({{10, 10, kMin, true}, {qx, qy, kMin + 1, true}}), (Pos{{qx, qy}}));
  }
}

TEST(Nms, TieHorizontalFirstWins) {
  // (11, 10) has (10, 10) before it (left neighbour): it needs a strictly greater
  // key and is suppressed; (10, 10) needs only >= against the later (11, 10).
  EXPECT_EQ(survivors({{10, 10, 7, false}, {11, 10, 7, false}}), (Pos{{10, 10}}));
  EXPECT_EQ(survivors({{10, 10, 7, true}, {11, 10, 7, true}}), (Pos{{10, 10}}));
}

TEST(Nms, TieVerticalFirstWins) {
  // (10, 10) is in the row above (10, 11): the upper one wins.
  EXPECT_EQ(survivors({{10, 10, 7, false}, {10, 11, 7, false}}), (Pos{{10, 10}}));
}

TEST(Nms, TieDiagonalFirstWins) {
  // (10, 10) is up-left of (11, 11): first in raster order, it wins.
  EXPECT_EQ(survivors({{10, 10, 7, false}, {11, 11, 7, false}}), (Pos{{10, 10}}));
}

TEST(Nms, TieAntiDiagonalUpperRightWins) {
  // (11, 10) and (10, 11): (11, 10) is in the upper row, so it comes first in raster
  // order although its x is larger. For (10, 11), (11, 10) is "the row above"
  // (before): it needs key > and is suppressed. For (11, 10), (10, 11) is after:
  // key >= suffices and it survives. The up-right corner wins.
  EXPECT_EQ(survivors({{10, 11, 7, false}, {11, 10, 7, false}}), (Pos{{11, 10}}));
  EXPECT_EQ(survivors({{10, 11, 7, true}, {11, 10, 7, true}}), (Pos{{11, 10}}));
}

TEST(Nms, TieInEveryDirectionKeepsTheFirstInRasterOrder) {
  for (const auto& [dx, dy] : kDirs) {
    const Corner a{10, 10, 3, false}, b{10 + dx, 10 + dy, 3, false};
    const Corner& first = raster_less(a, b) ? a : b;
    EXPECT_EQ(survivors({a, b}), (Pos{{first.x, first.y}})) << dx << "," << dy;
  }
}

TEST(Nms, StrongIsNeverSuppressedByWeak) {
  for (const auto& [dx, dy] : kDirs) {
    SCOPED_TRACE(::testing::Message() << "weak at " << dx << "," << dy);
    const int qx = 10 + dx, qy = 10 + dy;
    // Far higher weak score, even the extremes of int32: the strong corner survives
    // and the weak one, next to a strong corner, is suppressed.
    EXPECT_EQ(survivors({{10, 10, -1000000, true}, {qx, qy, 1000000, false}}), (Pos{{10, 10}}));
    EXPECT_EQ(survivors({{10, 10, kMin, true}, {qx, qy, kMax, false}}), (Pos{{10, 10}}));
    // Equal scores: strong beats weak whichever comes first.
    EXPECT_EQ(survivors({{10, 10, 50, true}, {qx, qy, 50, false}}), (Pos{{10, 10}}));
    EXPECT_EQ(survivors({{10, 10, 50, false}, {qx, qy, 50, true}}), (Pos{{qx, qy}}));
  }
}

TEST(Nms, WeakNextToStrongerStrongIsSuppressed) {
  // Weak 40 beside strong 90: weak suppressed.
  EXPECT_EQ(survivors({{10, 10, 40, false}, {11, 10, 90, true}}), (Pos{{11, 10}}));
  // A strong corner in a ring of weak ones with higher scores: only the strong survives.
  std::vector<Corner> ring;
  for (const auto& [dx, dy] : kDirs) ring.push_back({10 + dx, 10 + dy, 1000 + dx + 3 * dy, false});
  ring.push_back({10, 10, 1, true});
  EXPECT_EQ(survivors(ring), (Pos{{10, 10}}));
  // The strong survivors are exactly those of the strong corners alone.
  std::vector<Corner> strong_only;
  for (const Corner& c : ring)
    if (c.strong) strong_only.push_back(c);
  EXPECT_EQ(survivors(ring), survivors(strong_only));
}

TEST(Nms, NonNeighboursDoNotCount) {
  // Corners two pixels apart are not neighbours: all survive whatever the scores.
  EXPECT_EQ(survivors({{10, 10, 1, false}, {12, 10, 100, false}, {14, 10, 1000, true}}),
            (Pos{{10, 10}, {12, 10}, {14, 10}}));
  EXPECT_EQ(survivors({{10, 10, 1, false}, {10, 12, 100, true}, {12, 12, 1000, true}}),
            (Pos{{10, 10}, {10, 12}, {12, 12}}));
  // Same x or same y on another row far away.
  EXPECT_EQ(survivors({{10, 10, 1, false}, {10, 20, 100, false}}), (Pos{{10, 10}, {10, 20}}));
}

TEST(Nms, SuppressedCornersStillSuppress) {
  // 5, 10, 15 in a row: 10 suppresses 5 although 10 itself is suppressed by 15.
  EXPECT_EQ(survivors({{10, 10, 5, false}, {11, 10, 10, false}, {12, 10, 15, false}}), (Pos{{12, 10}}));
  // 15, 10, 5: 15 survives, 10 suppressed, 5 suppressed by 10.
  EXPECT_EQ(survivors({{10, 10, 15, false}, {11, 10, 10, false}, {12, 10, 5, false}}), (Pos{{10, 10}}));
  // 15, 5, 15: both ends survive (they are not neighbours), the middle is suppressed.
  EXPECT_EQ(survivors({{10, 10, 15, false}, {11, 10, 5, false}, {12, 10, 15, false}}),
            (Pos{{10, 10}, {12, 10}}));
}

TEST(Nms, MarginFiltersOutputButNotSuppression) {
  const int w = 32, h = 24, m = 4;
  // Kept when m <= x <= w - 1 - m = 27 and m <= y <= h - 1 - m = 19.
  EXPECT_EQ(survivors({{4, 10, 1, false}}, w, h, m), (Pos{{4, 10}}));
  EXPECT_EQ(survivors({{27, 10, 1, false}}, w, h, m), (Pos{{27, 10}}));
  EXPECT_EQ(survivors({{10, 4, 1, false}}, w, h, m), (Pos{{10, 4}}));
  EXPECT_EQ(survivors({{10, 19, 1, false}}, w, h, m), (Pos{{10, 19}}));
  EXPECT_TRUE(survivors({{3, 10, 1, false}}, w, h, m).empty());
  EXPECT_TRUE(survivors({{28, 10, 1, false}}, w, h, m).empty());
  EXPECT_TRUE(survivors({{10, 3, 1, false}}, w, h, m).empty());
  EXPECT_TRUE(survivors({{10, 20, 1, false}}, w, h, m).empty());
  // A corner outside the margin is not returned but still suppresses its neighbour
  // inside: (3, 10) = 100 beats (4, 10) = 50; (28, 10) beats (27, 11); (10, 20) beats (11, 19).
  EXPECT_TRUE(survivors({{3, 10, 100, false}, {4, 10, 50, false}}, w, h, m).empty());
  EXPECT_TRUE(survivors({{28, 10, 100, false}, {27, 11, 50, false}}, w, h, m).empty());
  EXPECT_TRUE(survivors({{10, 3, 100, true}, {10, 4, 50, true}}, w, h, m).empty());
  EXPECT_TRUE(survivors({{10, 20, 100, false}, {11, 19, 50, false}}, w, h, m).empty());
  // ... and a weaker one outside the margin does not.
  EXPECT_EQ(survivors({{3, 10, 10, false}, {4, 10, 50, false}}, w, h, m), (Pos{{4, 10}}));
}

TEST(Nms, CornersOnTheImageEdgeWithZeroMargin) {
  // The four image corners and edge midpoints: neighbours outside the image are
  // simply absent.
  const int w = 20, h = 16;
  const std::vector<Corner> c = {{0, 0, 1, false},   {19, 0, 1, false}, {0, 15, 1, false},
                                 {19, 15, 1, false}, {10, 0, 1, false}, {0, 8, 1, true}};
  EXPECT_EQ(survivors(c, w, h, 0), (Pos{{0, 0}, {10, 0}, {19, 0}, {0, 8}, {0, 15}, {19, 15}}));
  EXPECT_TRUE(survivors(c, w, h, 1).empty());
  // Suppression across the edge rows works too.
  EXPECT_EQ(survivors({{0, 0, 9, false}, {1, 1, 3, false}, {19, 15, 2, false}, {18, 14, 8, false}}, w, h, 0),
            (Pos{{0, 0}, {18, 14}}));
}

TEST(Nms, OutputIsRasterOrderAndKeepsFields) {
  std::vector<Corner> c;
  for (int y = 0; y < 30; y += 3)
    for (int x = 0; x < 30; x += 2) c.push_back({x, y, x * 31 - y * 7, (x + y) % 3 == 0});
  const std::vector<Corner> out = eslam::suppress_non_maxima(c, 30, 30, 0);
  // Every corner here is 2 or more from the next: all survive, unchanged, in order.
  ASSERT_EQ(out.size(), c.size());
  for (size_t i = 0; i < c.size(); ++i) {
    EXPECT_EQ(out[i].x, c[i].x);
    EXPECT_EQ(out[i].y, c[i].y);
    EXPECT_EQ(out[i].score, c[i].score);
    EXPECT_EQ(out[i].strong, c[i].strong);
  }
}

TEST(Nms, PlateauKeepsExactlyTheTopLeft) {
  // A 3x3 plateau of equal keys: every cell but the top-left has a plateau cell
  // before it (above, or to the left on the top row) with an equal key, so only
  // the top-left survives.
  for (bool strong : {false, true}) {
    std::vector<Corner> c;
    for (int y = 5; y < 8; ++y)
      for (int x = 5; x < 8; ++x) c.push_back({x, y, 42, strong});
    EXPECT_EQ(survivors(c), (Pos{{5, 5}}));
  }
  // A 5x5 plateau: still exactly one.
  std::vector<Corner> big;
  for (int y = 5; y < 10; ++y)
    for (int x = 5; x < 10; ++x) big.push_back({x, y, -3, false});
  EXPECT_EQ(survivors(big), (Pos{{5, 5}}));
  // A strong 3x3 plateau inside a ring of weak corners with higher scores: the
  // ring cells all touch the plateau and are suppressed; one plateau cell survives.
  std::vector<Corner> ringed;
  for (int y = 4; y < 9; ++y)
    for (int x = 4; x < 9; ++x) {
      const bool inner = x >= 5 && x <= 7 && y >= 5 && y <= 7;
      ringed.push_back({x, y, inner ? 10 : 1000, inner});
    }
  EXPECT_EQ(survivors(ringed), (Pos{{5, 5}}));
  // A plateau with one higher cell in the middle: only the middle survives.
  std::vector<Corner> peak;
  for (int y = 5; y < 8; ++y)
    for (int x = 5; x < 8; ++x) peak.push_back({x, y, (x == 6 && y == 6) ? 43 : 42, false});
  EXPECT_EQ(survivors(peak), (Pos{{6, 6}}));
}

TEST(Nms, RandomAgainstNaiveReference) {
  std::mt19937 rng(20240531);
  size_t total_in = 0, total_out = 0, strong_out = 0;
  for (int trial = 0; trial < 400; ++trial) {
    const int w = std::uniform_int_distribution<int>(3, 32)(rng);
    const int h = std::uniform_int_distribution<int>(3, 32)(rng);
    const int margin = std::uniform_int_distribution<int>(0, 4)(rng);
    const double density = std::uniform_real_distribution<double>(0.05, 0.9)(rng);
    const int range = trial % 4 == 0 ? 0 : trial % 4 == 1 ? 3 : trial % 4 == 2 ? 1000 : -1;
    std::vector<Corner> corners;
    for (int y = 0; y < h; ++y)
      for (int x = 0; x < w; ++x) {
        if (std::uniform_real_distribution<double>(0, 1)(rng) >= density) continue;
        int32_t score;
        if (range < 0) {
          score = static_cast<int32_t>(std::uniform_int_distribution<int64_t>(kMin, kMax)(rng));
        } else {
          score = std::uniform_int_distribution<int32_t>(-range, range)(rng);
        }
        corners.push_back({x, y, score, std::uniform_int_distribution<int>(0, 2)(rng) == 0});
      }
    const std::vector<Corner> got = eslam::suppress_non_maxima(corners, w, h, margin);
    const std::vector<Corner> want = ref_nms(corners, w, h, margin);
    ASSERT_EQ(got.size(), want.size()) << "trial " << trial;
    for (size_t i = 0; i < got.size(); ++i) {
      ASSERT_EQ(got[i].x, want[i].x) << "trial " << trial << " #" << i;
      ASSERT_EQ(got[i].y, want[i].y) << "trial " << trial << " #" << i;
      ASSERT_EQ(got[i].score, want[i].score);
      ASSERT_EQ(got[i].strong, want[i].strong);
      if (i > 0) {
        ASSERT_TRUE(raster_less(got[i - 1], got[i]));
      }
      strong_out += got[i].strong;
    }
    total_in += corners.size();
    total_out += got.size();
  }
  // Non-trivial: many corners in, a good share suppressed, both kinds out.
  EXPECT_GT(total_in, 20000u);
  EXPECT_LT(total_out, total_in / 2);
  EXPECT_GT(total_out, 1000u);
  EXPECT_GT(strong_out, 100u);
  EXPECT_LT(strong_out, total_out);
}

}  // namespace
