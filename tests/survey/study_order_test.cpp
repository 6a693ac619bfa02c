// The order of questions a study subject sees (survey/study_order.h): over 1,000 orders a
// control is never within k questions of the pair it repeats, every order is a permutation,
// every question leads some orders (the constraint does not pin the order down), and each
// image is on the left for half the subjects.
#include "survey/study_order.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <map>
#include <set>

namespace campelo {
namespace {

TEST(StudyOrder, AControlIsNeverWithinKQuestionsOfItsOriginal) {
  const std::vector<int> questions = {1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11, 12};
  const std::vector<std::pair<int, int>> pairs = {{5, 11}, {2, 12}};
  std::mt19937 rng(2011);
  std::map<int, int> first;
  for (int i = 0; i < 1000; ++i) {
    const std::vector<int> order = ConstrainedOrder(questions, pairs, 3, rng);
    std::vector<int> sorted = order;
    std::sort(sorted.begin(), sorted.end());
    ASSERT_EQ(sorted, questions);
    ASSERT_GE(SmallestControlGap(order, pairs), 3);
    ++first[order.front()];
  }
  EXPECT_EQ(first.size(), questions.size());  // each question leads some orders
  for (const auto& [q, n] : first) EXPECT_GT(n, 30) << "question " << q << " first " << n;
  // Unconstrained shuffles put the pair side by side often: the test can see a violation.
  int adjacent = 0;
  std::vector<int> plain = questions;
  for (int i = 0; i < 1000; ++i) {
    std::shuffle(plain.begin(), plain.end(), rng);
    adjacent += SmallestControlGap(plain, pairs) < 3;
  }
  EXPECT_GT(adjacent, 300);
}

TEST(StudyOrder, ATooSmallStudyKeepsItsPairsAsFarApartAsItCan) {
  std::mt19937 rng(7);
  for (int i = 0; i < 100; ++i) {
    const std::vector<int> order = ConstrainedOrder({1, 2, 3}, {{1, 3}}, 5, rng);
    EXPECT_EQ(SmallestControlGap(order, {{1, 3}}), 1);  // at the two ends
  }
}

TEST(StudyOrder, EachImageIsOnTheLeftForHalfTheSubjects) {
  const std::vector<int> questions = {1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11, 12};
  std::mt19937 rng(2011);
  std::map<int, int> swapped_count;
  int within_subject_extreme = 0, patterns_seen = 0;
  std::set<std::vector<bool>> patterns;
  for (int subject = 0; subject < 1000; ++subject) {
    // The sides follow the question, wherever the subject's order puts it.
    const std::vector<int> order = ConstrainedOrder(questions, {{5, 11}}, 3, rng);
    const std::vector<bool> sides = CounterbalancedSides(order, subject);
    ASSERT_EQ(sides.size(), order.size());
    std::vector<bool> by_question(13);
    int swapped = 0;
    for (size_t i = 0; i < order.size(); ++i) {
      swapped_count[order[i]] += sides[i];
      by_question[size_t(order[i])] = sides[i];
      swapped += sides[i];
    }
    EXPECT_EQ(CounterbalancedSides({7, 3}, subject),
              (std::vector<bool>{by_question[7], by_question[3]}));
    within_subject_extreme += swapped == 0 || swapped == 12;
    patterns.insert(by_question);
  }
  patterns_seen = int(patterns.size());
  for (const auto& [q, n] : swapped_count)
    EXPECT_NEAR(n / 1000.0, 0.5, 0.05) << "question " << q << " swapped for " << n << " of 1000";
  // Complementary couples: exactly half at any even count.
  for (int q : questions) EXPECT_EQ(swapped_count[q], 500) << q;
  // Not one pattern for everyone: the couples draw theirs afresh.
  EXPECT_GT(patterns_seen, 900);
  EXPECT_LT(within_subject_extreme, 5);
}

}  // namespace
}  // namespace campelo
