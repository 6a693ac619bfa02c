// A subject's order of questions in a browser study (paper §4: one control question shows an
// earlier pair again to measure consistency): uniformly random among the orders that keep each
// control at least `min_gap` other questions away from its original, so that a subject does not
// see one pair twice in a row and answer from memory.
#pragma once

#include <random>
#include <utility>
#include <vector>

namespace campelo {

// `questions` in a random order; `pairs` are (original, control) question numbers. Rejection
// sampling keeps the accepted orders uniform over the valid ones. When no order can keep every
// pair that far apart (too few questions), the gap is lowered one question at a time until one
// can, so every pair is still as far apart as the study allows.
std::vector<int> ConstrainedOrder(const std::vector<int>& questions,
                                  const std::vector<std::pair<int, int>>& pairs, int min_gap,
                                  std::mt19937& rng);

// Which pairs subject number `subject` (0 for the first to start) sees the other way round,
// one flag per question of `questions` (a question number's flag does not depend on where it
// stands in the subject's order). Subjects 2k and 2k+1 get complementary sides, drawn afresh for
// every such couple from a hash of (k, question): every image is on the left for exactly half
// of any even number of subjects, so a preference for one side cannot pass for a preference
// for a condition, and no subject can tell the rule from the pattern.
std::vector<bool> CounterbalancedSides(const std::vector<int>& questions, int subject);

// The fewest questions between the two of any pair in `order` (the order's size when none).
int SmallestControlGap(const std::vector<int>& order,
                       const std::vector<std::pair<int, int>>& pairs);

}  // namespace campelo
