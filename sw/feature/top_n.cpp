#include "feature/top_n.h"

#include <algorithm>

namespace eslam {

bool ranks_before(const Candidate& a, const Candidate& b) {
  if (a.strong != b.strong) return a.strong;
  if (a.score != b.score) return a.score > b.score;
  if (a.level != b.level) return a.level < b.level;
  if (a.y != b.y) return a.y < b.y;
  return a.x < b.x;
}

std::vector<Candidate> select_top_n(std::vector<Candidate> candidates, int n) {
  if (n < 0) n = 0;
  // A lambda rather than the function pointer, so that the comparison is inlined.
  auto before = [](const Candidate& a, const Candidate& b) { return ranks_before(a, b); };
  if (static_cast<size_t>(n) < candidates.size()) {
    std::nth_element(candidates.begin(), candidates.begin() + n, candidates.end(), before);
    candidates.resize(n);
  }
  std::sort(candidates.begin(), candidates.end(), before);
  return candidates;
}

}  // namespace eslam
