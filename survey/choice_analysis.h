// Forced-choice questions (two-alternative forced choice, the standard of perceptual studies of
// non-photorealistic rendering: "which of these two is closer to the drawing?", "which one is a
// real drawing?"): per question the share choosing A with its Wilson score interval (Wilson
// 1927) and an exact two-sided binomial test against chance; across questions a Bradley–Terry
// ranking of the conditions compared (Bradley & Terry 1952), fitted by the MM algorithm of
// Hunter ("MM algorithms for generalized Bradley–Terry models", Ann. Statist. 2004).
#pragma once

#include <cstddef>
#include <nlohmann/json.hpp>
#include <string>
#include <utility>
#include <vector>

namespace campelo {

// One question: the conditions shown as A and B (a preset, a style, "by example", "drawing").
struct ChoiceQuestion {
  int question = 0;
  std::string a, b;
};

struct ChoiceVote {
  std::string subject;
  int question = 0;
  bool chose_a = false;
};

struct ChoiceQuestionResult {
  int question = 0;
  std::string a, b;
  size_t n = 0, chose_a = 0;
  double share_a = 0;                      // chose_a / n
  double wilson_low = 0, wilson_high = 0;  // 95%
  double p_binomial = 1;                   // exact, two-sided, against 0.5
};

struct ConditionStrength {
  std::string condition;
  double strength = 0;  // Bradley–Terry worth, geometric mean 1 over the conditions
  size_t wins = 0, comparisons = 0;
  // Pooled over every question it was in: the share of its comparisons it won, with the Wilson
  // 95% interval and the exact binomial test against chance (each choice taken as independent;
  // a subject's choices are not, so read it beside the per-question tests).
  double share = 0, wilson_low = 0, wilson_high = 1, p_binomial = 1;
};

struct ForcedChoiceReport {
  std::vector<ChoiceQuestionResult> questions;
  std::vector<ConditionStrength> ranking;  // strongest first
  // The maximum-likelihood worths are finite only when no condition wins or loses every
  // comparison it is in; otherwise each compared pair gets half a win each way (smoothed).
  bool smoothed = false;
  int iterations = 0;
  bool converged = false;
};

// The exact two-sided binomial test of k successes in n trials against p = 1/2:
// 2·min(P(X ≤ k), P(X ≥ k)), at most 1 (scipy.stats.binomtest's value for p = 1/2).
double BinomialTwoSidedP(size_t k, size_t n);
// The Wilson score interval for k of n at the normal quantile z (1.96: 95%).
std::pair<double, double> WilsonInterval(size_t k, size_t n, double z = 1.959963984540054);

// wins[i][j]: how often condition i was chosen over j. Worths with geometric mean 1; MM
// iterations until the largest relative change is under 1e-10 (or 10,000 rounds).
std::vector<double> BradleyTerry(const std::vector<std::vector<double>>& wins, int* iterations,
                                 bool* converged);

// InputError when a vote names a question that is not a choice question.
ForcedChoiceReport AnalyzeForcedChoice(const std::vector<ChoiceQuestion>& questions,
                                       const std::vector<ChoiceVote>& votes);

// The files: questions CSV with question, condition_a, condition_b (other columns ignored);
// votes CSV with subject, question, choice ("a", "b", or the chosen condition's name, any case).
// InputError naming the file, line and column otherwise.
std::vector<ChoiceQuestion> LoadChoiceQuestions(const std::string& path);
std::vector<ChoiceVote> LoadChoiceVotes(const std::string& path,
                                        const std::vector<ChoiceQuestion>& questions);

// As `campelo survey choice` prints them.
nlohmann::json ForcedChoiceToJson(const ForcedChoiceReport& report);
std::string ForcedChoiceToMarkdown(const ForcedChoiceReport& report);

}  // namespace campelo
