// The questionnaire's inputs (paper §4): Table 3's votes, the questions' metadata (Tables 1–2),
// the published Tables 4–6, and the rule table that turns (expected, class) into Table 6's code.
#pragma once

#include <map>
#include <optional>
#include <string>
#include <vector>

namespace campelo {

struct VoteTable {
  std::string path;
  std::vector<std::string> subjects;  // one per row, unique
  std::vector<int> questions;         // question numbers, from "q1"/"1" headers
  std::vector<std::vector<std::optional<int>>>
      votes;  // [subject][question], 0..10; nullopt = blank
};

// Errors name the file, the row (line) and the column: a vote out of 0..10 or not an integer,
// a duplicate subject, a header that is not a question.
VoteTable LoadVotes(const std::string& path);

struct QuestionInfo {
  int question = 0;
  std::string characteristic, scope, render, drawing;
  std::string expected;  // H, MH, M, ML or L (Tables 1–2)
};

// Every voted question must be described; an unknown expected class is an error.
std::vector<QuestionInfo> LoadQuestions(const std::string& path, const VoteTable& votes);

struct PublishedRow {
  int question = 0;
  double average_table4 = 0, average_table6 = 0;
  std::string classification_table6, expected_table6, target_reached_table6, expected_tables1_2;
};
std::vector<PublishedRow> LoadPublished(const std::string& path);
std::map<std::string, double> LoadPublishedSubjectMeans(const std::string& path);

// (expected class, obtained class) → code: x reached, x- reached below, xx exceeded, n not reached.
class RuleTable {
 public:
  // The default: each expected class spans obtained classes (H: H; MH: M–H; M: M; ML: L–M; L: L);
  // inside the span is x, above it xx, one class below x-, two classes below n.
  static RuleTable Default();
  static RuleTable Load(const std::string& path);  // columns expected,class,code
  std::string Code(const std::string& expected, const std::string& obtained) const;
  std::string ToCsv() const;

 private:
  std::map<std::pair<std::string, std::string>, std::string> codes_;
};

bool IsExpectedClass(const std::string& s);

}  // namespace campelo
