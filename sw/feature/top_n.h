// Heap (paper Fig. 4): keeps the N best candidates of the whole pyramid.
// The order is total, so the kept set is the same whatever order candidates
// arrive in (the RTL's streaming heap relies on that):
//   a before b  iff  (a.strong, a.score) > (b.strong, b.score), or they are
//                    equal and (a.level, a.y, a.x) < (b.level, b.y, b.x)
// (strong: passed the main FAST threshold; see nms.h).
// The N first in that order are kept, and returned in that order.
#pragma once

#include <cstdint>
#include <vector>

namespace eslam {

struct Candidate {
  int level, x, y;
  int32_t score;
  bool strong;
};

bool ranks_before(const Candidate& a, const Candidate& b);

std::vector<Candidate> select_top_n(std::vector<Candidate> candidates, int n);

}  // namespace eslam
