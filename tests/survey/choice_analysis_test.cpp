// Forced choice (survey/choice_analysis.h): the exact binomial test and the Wilson interval
// against values worked independently (Python's math.comb over 2^n, and the interval's formula),
// Bradley–Terry recovering known worths from simulated choices, and a simulated study of 12
// subjects who prefer one condition 75% of the time.
#include "survey/choice_analysis.h"

#include <gtest/gtest.h>

#include <random>

#include "core/error.h"
#include "tests/test_util.h"

namespace campelo {
namespace {
using testing::TempDir;
using testing::WriteFile;

TEST(ForcedChoice, BinomialTestAndWilsonIntervalKnownValues) {
  EXPECT_NEAR(BinomialTwoSidedP(9, 12), 0.14599609375, 1e-12);  // 2·299/4096
  EXPECT_NEAR(BinomialTwoSidedP(3, 20), 0.0025768280029296875, 1e-12);
  EXPECT_DOUBLE_EQ(BinomialTwoSidedP(6, 12), 1.0);
  EXPECT_DOUBLE_EQ(BinomialTwoSidedP(0, 0), 1.0);
  const auto [lo, hi] = WilsonInterval(9, 12);
  EXPECT_NEAR(lo, 0.46769466506643426, 1e-12);
  EXPECT_NEAR(hi, 0.9110583316059453, 1e-12);
  const auto [zlo, zhi] = WilsonInterval(0, 10);
  EXPECT_DOUBLE_EQ(zlo, 0.0);
  EXPECT_GT(zhi, 0.25);  // no successes still leaves room above
}

TEST(ForcedChoice, BradleyTerryRecoversKnownWorths) {
  const std::vector<double> truth = {1, 2, 4};  // worth ratios 1 : 2 : 4
  std::mt19937 rng(5);
  std::vector<std::vector<double>> wins(3, std::vector<double>(3, 0.0));
  for (int t = 0; t < 30000; ++t) {
    const int i = t % 3, j = (t + 1 + (t / 3) % 2) % 3;
    if (i == j) continue;
    const bool i_wins =
        std::uniform_real_distribution<double>()(rng) < truth[i] / (truth[i] + truth[j]);
    wins[i_wins ? i : j][i_wins ? j : i] += 1;
  }
  int iterations = 0;
  bool converged = false;
  const std::vector<double> w = BradleyTerry(wins, &iterations, &converged);
  EXPECT_TRUE(converged);
  EXPECT_NEAR(w[1] / w[0], 2.0, 0.15);
  EXPECT_NEAR(w[2] / w[0], 4.0, 0.3);
  EXPECT_NEAR(w[0] * w[1] * w[2], 1.0, 1e-6);  // geometric mean 1
}

// 12 subjects, 8 questions each comparing "by example" (A) with "procedural" (B), choosing A
// with probability 0.75: the pooled test rejects chance, each question's interval is reported,
// the Wilson interval covers 0.75 in 95% of such studies, and the ranking puts by example first.
TEST(ForcedChoice, ASimulatedStudyRecoversAKnownPreference) {
  std::vector<ChoiceQuestion> questions;
  for (int q = 1; q <= 8; ++q) questions.push_back({q, "by example", "procedural"});
  std::mt19937 rng(75);
  std::vector<ChoiceVote> votes;
  size_t chose = 0;
  for (int s = 0; s < 12; ++s)
    for (int q = 1; q <= 8; ++q) {
      const bool a = std::uniform_real_distribution<double>()(rng) < 0.75;
      votes.push_back({"s" + std::to_string(s), q, a});
      chose += a;
    }
  const ForcedChoiceReport r = AnalyzeForcedChoice(questions, votes);
  ASSERT_EQ(r.questions.size(), 8u);
  for (const ChoiceQuestionResult& q : r.questions) {
    EXPECT_EQ(q.n, 12u);
    EXPECT_LE(q.wilson_low, q.share_a);
    EXPECT_GE(q.wilson_high, q.share_a);
  }
  EXPECT_LT(BinomialTwoSidedP(chose, votes.size()), 1e-4);
  // The pooled 95% interval covers the true 0.75 in about 95% of such studies (one study's may
  // miss it, as this seed's 81 of 96 does: 0.758–0.903).
  int covered = 0;
  for (int study = 0; study < 2000; ++study) {
    size_t k = 0;
    for (int t = 0; t < 96; ++t) k += std::uniform_real_distribution<double>()(rng) < 0.75;
    const auto [lo, hi] = WilsonInterval(k, 96);
    covered += lo <= 0.75 && 0.75 <= hi;
  }
  EXPECT_GE(covered, 1860);  // 93%
  EXPECT_LE(covered, 1940);  // 97%
  ASSERT_EQ(r.ranking.size(), 2u);
  EXPECT_EQ(r.ranking[0].condition, "by example");
  EXPECT_FALSE(r.smoothed);
  // The worth ratio estimates the odds of the preference, 0.75 / 0.25 = 3.
  EXPECT_NEAR(r.ranking[0].strength / r.ranking[1].strength,
              double(chose) / double(votes.size() - chose), 1e-6);
}

TEST(ForcedChoice, AConditionThatAlwaysWinsIsSmoothedAndBadVotesRefused) {
  const std::vector<ChoiceQuestion> questions = {{1, "drawing", "render"}};
  std::vector<ChoiceVote> votes;
  for (int s = 0; s < 5; ++s) votes.push_back({"s" + std::to_string(s), 1, true});
  const ForcedChoiceReport r = AnalyzeForcedChoice(questions, votes);
  EXPECT_TRUE(r.smoothed);
  EXPECT_EQ(r.ranking[0].condition, "drawing");
  EXPECT_TRUE(std::isfinite(r.ranking[0].strength));
  EXPECT_THROW(AnalyzeForcedChoice(questions, {{"x", 2, true}}), InputError);
  EXPECT_THROW(AnalyzeForcedChoice({{1, "a", "a"}}, {}), InputError);
}

// A study's own files: questions.csv mixing ratings and choices, and the long export whose
// rating rows `survey choice` leaves to `survey report`. The pooled share of a condition is its
// wins over its comparisons, with the Wilson interval of that count.
TEST(ForcedChoice, AMixedStudysFilesGiveItsChoicesOnly) {
  const TempDir temp;
  WriteFile(temp.File("questions.csv"),
            "question,characteristic,kind,condition_a,condition_b\n"
            "1,lines,rating,,\n2,,choice,drawing,render\n3,,choice,render,drawing\n");
  WriteFile(temp.File("long.csv"),
            "subject,question,kind,vote,choice\ns1,1,rating,7,\ns1,2,choice,,a\n"
            "s1,3,choice,,b\ns2,1,rating,3,\ns2,2,choice,,b\ns2,3,choice,,b\n");
  const std::vector<ChoiceQuestion> questions = LoadChoiceQuestions(temp.File("questions.csv"));
  ASSERT_EQ(questions.size(), 2u);
  EXPECT_EQ(questions[0].question, 2);
  const ForcedChoiceReport r =
      AnalyzeForcedChoice(questions, LoadChoiceVotes(temp.File("long.csv"), questions));
  ASSERT_EQ(r.ranking.size(), 2u);
  EXPECT_EQ(r.ranking[0].condition, "drawing");
  EXPECT_EQ(r.ranking[0].wins, 3u);
  EXPECT_EQ(r.ranking[0].comparisons, 4u);
  EXPECT_DOUBLE_EQ(r.ranking[0].share, 0.75);
  const auto [lo, hi] = WilsonInterval(3, 4);
  EXPECT_DOUBLE_EQ(r.ranking[0].wilson_low, lo);
  EXPECT_DOUBLE_EQ(r.ranking[0].wilson_high, hi);
  EXPECT_DOUBLE_EQ(r.ranking[0].p_binomial, BinomialTwoSidedP(3, 4));
  // A questions file whose kind column names no choice says so.
  WriteFile(temp.File("ratings.csv"), "question,kind,condition_a,condition_b\n1,rating,,\n");
  try {
    LoadChoiceQuestions(temp.File("ratings.csv"));
    ADD_FAILURE() << "no choice question was accepted";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("no choice questions"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace campelo
