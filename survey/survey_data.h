// The questionnaire's inputs (paper §4): Table 3's votes, the questions' metadata (Tables 1–2),
// the published Tables 4–6, and the rule table that turns (expected, class) into Table 6's code.
#pragma once

#include <campelo/survey.h>  // VoteScale, VoteTable, QuestionInfo

#include <map>
#include <optional>
#include <string>
#include <vector>

namespace campelo {

// How a votes file is laid out:
//  - wide: one row per subject, one column per question (q1, Q1, 1, "Q1. text…", a question's
//    text from the questions file, or mapped); other columns (a Forms export's Timestamp) are
//    ignored with a warning;
//  - long: one row per vote, columns subject, question (a number, qN or a question's text) and
//    vote;
//  - auto: long when the header has subject, question and vote columns, else wide.
enum class VoteLayout { kAuto, kWide, kLong };
VoteLayout ParseVoteLayout(const std::string& text);  // "auto" | "wide" | "long"

struct VoteReadOptions {
  VoteLayout layout = VoteLayout::kAuto;
  // Role → the header of the column that plays it: "subject", "question", "vote" (long) or
  // "q7" (wide: that column holds question 7). A header "#3" means the third column.
  std::map<std::string, std::string> columns;
  VoteScale scale;
  // No scale was said (`survey report` without --scale, Python without scale=): the votes are
  // read on the paper's 0..10 only if they reach its top, else refused with their range, so
  // that a 1..7 export is never analysed on 0..10 without a word.
  bool scale_assumed = false;
  std::map<int, std::string> question_texts;  // question → its text (the questions file's)
};

// "LO..HI", two integers within ±1000 (the order is the caller's to check); none otherwise.
std::optional<VoteScale> ParseVoteScale(const std::string& text);

// "ROLE=HEADER" → (role, header); InputError naming --columns otherwise.
std::pair<std::string, std::string> ParseColumnMapping(const std::string& text);

// Errors name the file, the row (line) and the column: a vote outside the scale or not an
// integer, a duplicate subject (or a duplicate vote in a long file), no question column.
VoteTable LoadVotes(const std::string& path, const VoteReadOptions& options = {});

// The questions file by question number. Columns: question (required), expected, characteristic,
// scope, render, drawing, text (each optional; a blank expected means none); as `study build`
// writes it also repeats, scale, low_label, high_label, kind (rating or choice) and
// condition_a, condition_b (a choice question's two conditions).
std::map<int, QuestionInfo> LoadQuestionTable(const std::string& path);
// One per voted question. Every voted question must be in the table, unless questions_path is
// empty (no questions file: numbers only).
std::vector<QuestionInfo> QuestionsFor(const std::map<int, QuestionInfo>& table,
                                       const std::string& questions_path, const VoteTable& votes);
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
