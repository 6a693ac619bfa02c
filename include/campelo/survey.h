// campelo's public tier: a questionnaire's votes analysed as the paper's §4 does — per question
// mean, interval and class against the expected level (Tables 4 and 6), per subject agreement
// (Table 5), reliability (Cronbach's α, ICC, Friedman) and the repeated control pair.
#pragma once

#include <cstdint>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <utility>
#include <vector>

namespace campelo {

// The vote scale: integers lo..hi (the paper's 0..10).
struct VoteScale {
  int lo = 0, hi = 10;
  std::string Text() const { return std::to_string(lo) + ".." + std::to_string(hi); }
  bool operator==(const VoteScale&) const = default;
};

struct VoteTable {
  std::string path;
  std::vector<std::string> subjects;  // one per row, unique
  std::vector<int> questions;         // question numbers, ascending for long files
  std::vector<std::vector<std::optional<int>>>
      votes;  // [subject][question], in scale; nullopt = blank
  VoteScale scale;
  std::vector<std::string> ignored_columns;  // wide files: columns neither subject nor question
};

struct QuestionInfo {
  int question = 0;
  std::string characteristic, scope, render, drawing;
  std::string expected;   // H, MH, M, ML or L (Tables 1–2); empty: no expected level
  std::string text = "";  // the question as asked (matches a form export's header)
  // What a study built by `campelo study build` knows (questions.csv's repeats, scale,
  // low_label and high_label columns): the question this one repeats (a control; 0 none), and
  // the rating scale it was asked on with the words at its ends.
  int repeats = 0;
  std::optional<VoteScale> scale = std::nullopt;
  std::string low_label = "", high_label = "";
  // "rating" (a mark on the scale, the paper's kind) or "choice" (two-alternative forced
  // choice between the images of two conditions, analysed by `survey choice`).
  std::string kind = "rating";
  std::string condition_a = "", condition_b = "";  // choice questions: what A and B show
};

struct SurveyRequest {
  VoteTable votes;
  std::vector<QuestionInfo> questions;  // one per vote column, in order; empty: numbers only
  // The question asked twice (a control and its original); none: no control pair.
  std::optional<std::pair<int, int>> control_pair = std::pair{5, 11};
  // Class thresholds (L below low, H above high); none: the paper's 4.5 and 6 on 0..10, at the
  // same fractions of another scale.
  std::optional<double> low, high;
  int bootstrap_resamples = 10000;
  uint64_t seed = 2011;
};

// The votes file (wide or long CSV) and the questions file, read as `campelo survey report`
// reads them. `scale` none: the paper's 0..10 when the votes reach 10, else InputError giving the
// votes' range (a 1..7 export is never read on 0..10 unsaid). Throws InputError naming the file
// and the row.
SurveyRequest ReadSurvey(const std::string& votes_path, const std::string& questions_path = "",
                         const std::optional<VoteScale>& scale = std::nullopt);

// The report as `campelo survey report --format json` prints it: "questions", "subjects",
// "reliability", "counts", …
nlohmann::json AnalyzeSurvey(const SurveyRequest& request);

}  // namespace campelo
