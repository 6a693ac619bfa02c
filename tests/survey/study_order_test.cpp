// The order of questions a study subject sees (survey/study_order.h): over 1,000 orders a
// control is never within k questions of the pair it repeats, every order is a permutation, and
// every question leads some orders (the constraint does not pin the order down).
#include "survey/study_order.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <map>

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

}  // namespace
}  // namespace campelo
