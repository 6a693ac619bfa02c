#include "survey/choice_analysis.h"

#include <algorithm>
#include <cctype>
#include <charconv>
#include <cmath>
#include <map>
#include <tuple>

#include "core/csv.h"
#include "core/error.h"
#include "core/format.h"
#include "core/parse.h"

namespace campelo {

double BinomialTwoSidedP(size_t k, size_t n) {
  if (n == 0) return 1;
  // log C(n, i) / 2^n summed in the tail nearer to k, by lgamma for large n.
  auto pmf = [&](size_t i) {
    return std::exp(std::lgamma(double(n) + 1) - std::lgamma(double(i) + 1) -
                    std::lgamma(double(n - i) + 1) - double(n) * std::log(2.0));
  };
  double lower = 0, upper = 0;
  for (size_t i = 0; i <= k; ++i) lower += pmf(i);
  for (size_t i = k; i <= n; ++i) upper += pmf(i);
  return std::min(1.0, 2 * std::min(lower, upper));
}

std::pair<double, double> WilsonInterval(size_t k, size_t n, double z) {
  if (n == 0) return {0, 1};
  const double p = double(k) / n, z2 = z * z, d = 1 + z2 / n;
  const double centre = (p + z2 / (2 * n)) / d;
  const double half = z * std::sqrt(p * (1 - p) / n + z2 / (4.0 * n * n)) / d;
  return {std::max(0.0, centre - half), std::min(1.0, centre + half)};
}

std::vector<double> BradleyTerry(const std::vector<std::vector<double>>& wins, int* iterations,
                                 bool* converged) {
  const size_t m = wins.size();
  std::vector<double> worth(m, 1.0);
  *iterations = 0, *converged = false;
  for (int it = 1; it <= 10000; ++it) {
    std::vector<double> next(m, 0.0);
    for (size_t i = 0; i < m; ++i) {
      double won = 0, denominator = 0;
      for (size_t j = 0; j < m; ++j) {
        if (i == j) continue;
        const double n = wins[i][j] + wins[j][i];
        won += wins[i][j];
        if (n > 0) denominator += n / (worth[i] + worth[j]);
      }
      next[i] = denominator > 0 ? won / denominator : worth[i];
    }
    // Geometric mean 1 (the model fixes only ratios).
    double log_mean = 0;
    size_t positive = 0;
    for (double w : next)
      if (w > 0) log_mean += std::log(w), ++positive;
    const double scale = positive ? std::exp(-log_mean / positive) : 1;
    double change = 0;
    for (size_t i = 0; i < m; ++i) {
      next[i] *= scale;
      change = std::max(change, std::abs(next[i] - worth[i]) / std::max(worth[i], 1e-300));
    }
    worth = std::move(next);
    *iterations = it;
    if (change < 1e-10) {
      *converged = true;
      break;
    }
  }
  return worth;
}

ForcedChoiceReport AnalyzeForcedChoice(const std::vector<ChoiceQuestion>& questions,
                                       const std::vector<ChoiceVote>& votes) {
  ForcedChoiceReport report;
  std::map<int, size_t> index;
  std::map<std::string, size_t> condition_index;
  std::vector<std::string> conditions;
  auto condition = [&](const std::string& name) {
    const auto [it, added] = condition_index.emplace(name, conditions.size());
    if (added) conditions.push_back(name);
    return it->second;
  };
  for (const ChoiceQuestion& q : questions) {
    if (!index.emplace(q.question, report.questions.size()).second)
      throw InputError("forced choice: question " + std::to_string(q.question) +
                       " is listed twice");
    if (q.a == q.b)
      throw InputError("forced choice: question " + std::to_string(q.question) + " compares '" +
                       q.a + "' with itself");
    ChoiceQuestionResult r;
    r.question = q.question, r.a = q.a, r.b = q.b;
    report.questions.push_back(r);
    condition(q.a), condition(q.b);
  }
  const size_t m = conditions.size();
  std::vector<std::vector<double>> wins(m, std::vector<double>(m, 0.0));
  for (const ChoiceVote& v : votes) {
    const auto it = index.find(v.question);
    if (it == index.end())
      throw InputError("forced choice: subject " + v.subject + " answered question " +
                       std::to_string(v.question) + ", which is not a choice question");
    ChoiceQuestionResult& r = report.questions[it->second];
    ++r.n, r.chose_a += v.chose_a;
    const size_t a = condition_index.at(r.a), b = condition_index.at(r.b);
    wins[v.chose_a ? a : b][v.chose_a ? b : a] += 1;
  }
  for (ChoiceQuestionResult& r : report.questions) {
    r.share_a = r.n ? double(r.chose_a) / r.n : 0;
    std::tie(r.wilson_low, r.wilson_high) = WilsonInterval(r.chose_a, r.n);
    r.p_binomial = BinomialTwoSidedP(r.chose_a, r.n);
  }
  // Finite worths need every condition to have won and lost something.
  std::vector<double> won(m, 0), lost(m, 0);
  for (size_t i = 0; i < m; ++i)
    for (size_t j = 0; j < m; ++j) won[i] += wins[i][j], lost[i] += wins[j][i];
  for (size_t i = 0; i < m; ++i) report.smoothed = report.smoothed || won[i] == 0 || lost[i] == 0;
  std::vector<std::vector<double>> fitted = wins;
  if (report.smoothed)
    for (size_t i = 0; i < m; ++i)
      for (size_t j = 0; j < m; ++j)
        if (i != j && wins[i][j] + wins[j][i] > 0) fitted[i][j] += 0.5;
  const std::vector<double> worth = BradleyTerry(fitted, &report.iterations, &report.converged);
  for (size_t i = 0; i < m; ++i) {
    ConditionStrength c{conditions[i], worth[i], size_t(won[i]), size_t(won[i] + lost[i])};
    c.share = c.comparisons ? double(c.wins) / c.comparisons : 0;
    std::tie(c.wilson_low, c.wilson_high) = WilsonInterval(c.wins, c.comparisons);
    c.p_binomial = BinomialTwoSidedP(c.wins, c.comparisons);
    report.ranking.push_back(c);
  }
  std::stable_sort(report.ranking.begin(), report.ranking.end(),
                   [](const auto& x, const auto& y) { return x.strength > y.strength; });
  return report;
}

namespace {

int QuestionCell(const CsvTable& t, size_t r, int c) {
  const std::string s = Lowercase(Trimmed(t.rows[r][size_t(c)]));
  const std::string digits = s.size() > 1 && s[0] == 'q' ? s.substr(1) : s;
  int q = 0;
  const auto [ptr, ec] = std::from_chars(digits.data(), digits.data() + digits.size(), q);
  if (ec != std::errc() || ptr != digits.data() + digits.size() || digits.empty() || q < 1)
    throw FileError(t.path, t.Where(r, t.header[size_t(c)]) + ": '" + t.rows[r][size_t(c)] +
                                "' is not a question number");
  return q;
}

}  // namespace

std::vector<ChoiceQuestion> LoadChoiceQuestions(const std::string& path) {
  const CsvTable t = ReadCsv(path);
  const int cq = t.RequireColumn("question"), ca = t.RequireColumn("condition_a"),
            cb = t.RequireColumn("condition_b"), ck = t.Column("kind");
  std::vector<ChoiceQuestion> out;
  for (size_t r = 0; r < t.rows.size(); ++r) {
    // A study's questions.csv may mix kinds: its rating questions go to `survey report`.
    if (ck >= 0 && Lowercase(Trimmed(t.rows[r][size_t(ck)])) != "choice") continue;
    ChoiceQuestion q{QuestionCell(t, r, cq), t.rows[r][size_t(ca)], t.rows[r][size_t(cb)]};
    if (Trimmed(q.a).empty() || Trimmed(q.b).empty())
      throw FileError(path, t.Where(r, "condition_a") + ": both conditions must be named");
    if (Lowercase(Trimmed(q.a)) == Lowercase(Trimmed(q.b)))
      throw FileError(path, t.Where(r, "condition_b") + ": '" + q.b + "' is compared with itself");
    out.push_back(q);
  }
  if (out.empty())
    throw FileError(path, ck >= 0 ? "has no choice questions (kind column: none is 'choice')"
                                  : "has no questions");
  return out;
}

std::vector<ChoiceVote> LoadChoiceVotes(const std::string& path,
                                        const std::vector<ChoiceQuestion>& questions) {
  const CsvTable t = ReadCsv(path);
  const int cs = t.RequireColumn("subject"), cq = t.RequireColumn("question"),
            cc = t.RequireColumn("choice"), ck = t.Column("kind");
  std::map<int, const ChoiceQuestion*> by_number;
  for (const ChoiceQuestion& q : questions) by_number[q.question] = &q;
  std::vector<ChoiceVote> out;
  std::map<std::pair<std::string, int>, size_t> seen;
  for (size_t r = 0; r < t.rows.size(); ++r) {
    // The long export of a mixed study: its ratings are `survey report`'s.
    if (ck >= 0 && Lowercase(Trimmed(t.rows[r][size_t(ck)])) == "rating") continue;
    ChoiceVote v;
    v.subject = t.rows[r][size_t(cs)], v.question = QuestionCell(t, r, cq);
    const auto q = by_number.find(v.question);
    if (q == by_number.end())
      throw FileError(path, t.Where(r, "question") + ": question " + std::to_string(v.question) +
                                " is not a choice question of the questions file");
    const std::string choice = Lowercase(Trimmed(t.rows[r][size_t(cc)]));
    if (choice.empty()) continue;  // not answered
    if (choice == "a" || choice == Lowercase(Trimmed(q->second->a)))
      v.chose_a = true;
    else if (choice == "b" || choice == Lowercase(Trimmed(q->second->b)))
      v.chose_a = false;
    else
      throw FileError(path, t.Where(r, "choice") + ": '" + t.rows[r][size_t(cc)] +
                                "' is neither a, b, '" + q->second->a + "' nor '" + q->second->b +
                                "'");
    if (!seen.emplace(std::pair{v.subject, v.question}, r).second)
      throw FileError(path, t.Where(r, "question") + ": " + v.subject +
                                " already chose on question " + std::to_string(v.question));
    out.push_back(v);
  }
  return out;
}

nlohmann::json ForcedChoiceToJson(const ForcedChoiceReport& r) {
  nlohmann::json questions = nlohmann::json::array(), ranking = nlohmann::json::array();
  for (const ChoiceQuestionResult& q : r.questions)
    questions.push_back({{"question", q.question},
                         {"a", q.a},
                         {"b", q.b},
                         {"n", q.n},
                         {"chose_a", q.chose_a},
                         {"share_a", q.share_a},
                         {"wilson95", {q.wilson_low, q.wilson_high}},
                         {"p_binomial", q.p_binomial}});
  for (const ConditionStrength& c : r.ranking)
    ranking.push_back({{"condition", c.condition},
                       {"strength", c.strength},
                       {"wins", c.wins},
                       {"comparisons", c.comparisons},
                       {"share", c.share},
                       {"wilson95", {c.wilson_low, c.wilson_high}},
                       {"p_binomial", c.p_binomial}});
  return {{"questions", questions},
          {"bradley_terry",
           {{"ranking", ranking},
            {"smoothed", r.smoothed},
            {"iterations", r.iterations},
            {"converged", r.converged}}}};
}

std::string ForcedChoiceToMarkdown(const ForcedChoiceReport& r) {
  std::string md =
      "# Forced choice\n\n| question | A | B | n | chose A | share A | Wilson 95% | p "
      "(binomial) |\n|---|---|---|---|---|---|---|---|\n";
  auto p_text = [](double p) { return p < 1e-4 ? std::string("< 0.0001") : FormatFixed(p, 4); };
  for (const ChoiceQuestionResult& q : r.questions)
    md += "| " + std::to_string(q.question) + " | " + MarkdownCell(q.a) + " | " +
          MarkdownCell(q.b) + " | " + std::to_string(q.n) + " | " + std::to_string(q.chose_a) +
          " | " + FormatFixed(q.share_a, 3) + " | " + FormatFixed(q.wilson_low, 3) + "–" +
          FormatFixed(q.wilson_high, 3) + " | " + p_text(q.p_binomial) + " |\n";
  md +=
      "\n## Bradley–Terry ranking of the conditions\n\n| condition | worth | wins | "
      "comparisons | share won | Wilson 95% | p (binomial) |\n|---|---|---|---|---|---|---|\n";
  for (const ConditionStrength& c : r.ranking)
    md += "| " + MarkdownCell(c.condition) + " | " + FormatFixed(c.strength, 3) + " | " +
          std::to_string(c.wins) + " | " + std::to_string(c.comparisons) + " | " +
          FormatFixed(c.share, 3) + " | " + FormatFixed(c.wilson_low, 3) + "–" +
          FormatFixed(c.wilson_high, 3) + " | " + p_text(c.p_binomial) + " |\n";
  md += std::string("\nWorths have geometric mean 1; the odds that A is chosen over B are ") +
        "worth(A) / worth(B). The pooled shares take every choice as independent; a subject's "
        "are not, so read them beside the per-question tests." +
        (r.smoothed ? " A condition won or lost every comparison, so each compared pair got half "
                      "a win each way (the unsmoothed worths would be infinite)."
                    : "") +
        "\n";
  return md;
}

}  // namespace campelo
