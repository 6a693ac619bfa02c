#include "survey/study_order.h"

#include <algorithm>
#include <cstdint>
#include <cstdlib>
#include <map>

namespace campelo {

int SmallestControlGap(const std::vector<int>& order,
                       const std::vector<std::pair<int, int>>& pairs) {
  std::map<int, int> at;
  for (size_t i = 0; i < order.size(); ++i) at[order[i]] = int(i);
  int smallest = int(order.size());
  for (const auto& [a, b] : pairs)
    if (at.count(a) && at.count(b)) smallest = std::min(smallest, std::abs(at[a] - at[b]) - 1);
  return smallest;
}

std::vector<bool> CounterbalancedSides(const std::vector<int>& questions, int subject) {
  std::vector<bool> swapped;
  for (int q : questions) {
    // SplitMix64's finaliser over (couple, question): well-mixed bits from consecutive inputs.
    uint64_t z = (uint64_t(subject / 2) << 32) ^ uint32_t(q);
    z += 0x9e3779b97f4a7c15ull;
    z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ull;
    z = (z ^ (z >> 27)) * 0x94d049bb133111ebull;
    z ^= z >> 31;
    swapped.push_back(bool(z & 1) != bool(subject & 1));
  }
  return swapped;
}

std::vector<int> ConstrainedOrder(const std::vector<int>& questions,
                                  const std::vector<std::pair<int, int>>& pairs, int min_gap,
                                  std::mt19937& rng) {
  std::vector<int> order = questions;
  // Each try is a fresh uniform shuffle, so the first to pass is uniform over the valid orders;
  // 2000 tries fail only when valid orders are under about 0.2% of all, and then the gap asked
  // cannot be the study's intent.
  for (int gap = std::max(0, min_gap); gap >= 0; --gap)
    for (int attempt = 0; attempt < 2000; ++attempt) {
      std::shuffle(order.begin(), order.end(), rng);
      if (SmallestControlGap(order, pairs) >= gap) return order;
    }
  return order;
}

}  // namespace campelo
