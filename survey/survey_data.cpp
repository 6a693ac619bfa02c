#include "survey/survey_data.h"

#include <charconv>
#include <cmath>
#include <set>

#include "core/csv.h"
#include "core/error.h"
#include "core/parse.h"

namespace campelo {
namespace {

double ParseNumber(const CsvTable& t, size_t row, int col) {
  const std::string& s = t.rows[row][col];
  std::string normalised = s;
  for (char& c : normalised)
    if (c == ',') c = '.';  // the paper prints decimals with commas
  double v = 0;
  auto [ptr, ec] = std::from_chars(normalised.data(), normalised.data() + normalised.size(), v);
  if (ec != std::errc() || ptr != normalised.data() + normalised.size() || !std::isfinite(v)) {
    throw FileError(t.path, t.Where(row, t.header[col]) + ": '" + s + "' is not a number");
  }
  return v;
}

// A question number: a whole number from 1 to 10^6 (a larger one is no question, and would not
// fit an int).
int ParseQuestionNumber(const CsvTable& t, size_t row, int col) {
  const double number = ParseNumber(t, row, col);
  if (number != std::floor(number) || number < 1 || number > 1e6)
    throw FileError(t.path, t.Where(row, t.header[col]) + ": '" + t.rows[row][col] +
                                "' is not a question number (1, 2, …)");
  return int(number);
}

int Level(const std::string& obtained) { return obtained == "L" ? 0 : obtained == "M" ? 1 : 2; }

}  // namespace

std::optional<VoteScale> ParseVoteScale(const std::string& text) {
  const size_t dots = text.find("..");
  if (dots == std::string::npos) return std::nullopt;
  auto whole = [](const char* begin, const char* end, int* v) {
    const auto [ptr, ec] = std::from_chars(begin, end, *v);
    return ec == std::errc() && ptr == end && begin != end && *v >= -1000 && *v <= 1000;
  };
  VoteScale s;
  if (!whole(text.data(), text.data() + dots, &s.lo) ||
      !whole(text.data() + dots + 2, text.data() + text.size(), &s.hi))
    return std::nullopt;
  return s;
}

bool IsExpectedClass(const std::string& s) {
  return s == "H" || s == "MH" || s == "M" || s == "ML" || s == "L";
}

std::map<int, QuestionInfo> LoadQuestionTable(const std::string& path) {
  const CsvTable t = ReadCsv(path);
  const int cq = t.RequireColumn("question"), ce = t.Column("expected");
  const int cc = t.Column("characteristic"), cs = t.Column("scope"), cr = t.Column("render"),
            cd = t.Column("drawing"), ct = t.Column("text");
  const int crep = t.Column("repeats"), csc = t.Column("scale"), cl = t.Column("low_label"),
            ch = t.Column("high_label");
  const int ck = t.Column("kind"), ca = t.Column("condition_a"), cb = t.Column("condition_b");
  std::map<int, QuestionInfo> by_number;
  for (size_t r = 0; r < t.rows.size(); ++r) {
    QuestionInfo q;
    q.question = ParseQuestionNumber(t, r, cq);
    if (ce >= 0) q.expected = t.rows[r][ce];
    if (!q.expected.empty() && !IsExpectedClass(q.expected)) {
      throw FileError(path, t.Where(r, "expected") + ": '" + q.expected +
                                "' is not one of H, MH, M, ML, L (or blank: no expected level)");
    }
    if (cc >= 0) q.characteristic = t.rows[r][cc];
    if (cs >= 0) q.scope = t.rows[r][cs];
    if (cr >= 0) q.render = t.rows[r][cr];
    if (cd >= 0) q.drawing = t.rows[r][cd];
    if (ct >= 0) q.text = t.rows[r][ct];
    if (crep >= 0 && !Trimmed(t.rows[r][crep]).empty()) q.repeats = ParseQuestionNumber(t, r, crep);
    if (csc >= 0 && !Trimmed(t.rows[r][csc]).empty()) {
      const std::string text = Trimmed(t.rows[r][csc]);
      q.scale = ParseVoteScale(text);
      if (!q.scale || q.scale->lo >= q.scale->hi)
        throw FileError(path, t.Where(r, "scale") + ": '" + text +
                                  "' is not LO..HI with LO < HI (integers, e.g. 1..7)");
    }
    if (cl >= 0) q.low_label = t.rows[r][cl];
    if (ch >= 0) q.high_label = t.rows[r][ch];
    if (ck >= 0 && !Trimmed(t.rows[r][ck]).empty()) q.kind = Lowercase(Trimmed(t.rows[r][ck]));
    if (q.kind != "rating" && q.kind != "choice")
      throw FileError(
          path, t.Where(r, "kind") + ": '" + t.rows[r][ck] + "' is neither rating nor choice");
    if (ca >= 0) q.condition_a = Trimmed(t.rows[r][ca]);
    if (cb >= 0) q.condition_b = Trimmed(t.rows[r][cb]);
    if (q.kind == "choice" && (q.condition_a.empty() || q.condition_b.empty()))
      throw FileError(
          path, t.Where(r, "condition_a") + ": a choice question names the conditions of A and B");
    if (!by_number.emplace(q.question, q).second) {
      throw FileError(path, t.Where(r, "question") + ": question " + std::to_string(q.question) +
                                " is described twice");
    }
  }
  // A study is asked on one scale, and a control repeats a question the study has.
  std::optional<VoteScale> scale;
  for (const auto& [number, q] : by_number) {
    if (q.repeats &&
        (q.repeats == number || !by_number.count(q.repeats) || by_number.at(q.repeats).repeats))
      throw FileError(path, "question " + std::to_string(number) + " repeats question " +
                                std::to_string(q.repeats) +
                                ", which is not an original question of this file");
    if (q.scale && scale && !(*q.scale == *scale))
      throw FileError(path, "question " + std::to_string(number) + " is on the scale " +
                                q.scale->Text() + ", another question on " + scale->Text() +
                                ": a study has one scale");
    if (q.scale) scale = q.scale;
  }
  return by_number;
}

std::vector<QuestionInfo> QuestionsFor(const std::map<int, QuestionInfo>& table,
                                       const std::string& questions_path, const VoteTable& votes) {
  std::vector<QuestionInfo> out;
  for (int q : votes.questions) {
    if (questions_path.empty()) {  // no questions file: numbers only, no expected levels
      QuestionInfo info;
      info.question = q;
      out.push_back(info);
      continue;
    }
    auto it = table.find(q);
    if (it == table.end()) {
      throw FileError(votes.path, "question " + std::to_string(q) + ": unknown question (not in " +
                                      questions_path + ")");
    }
    out.push_back(it->second);
  }
  return out;
}

std::vector<QuestionInfo> LoadQuestions(const std::string& path, const VoteTable& votes) {
  return QuestionsFor(LoadQuestionTable(path), path, votes);
}

std::vector<PublishedRow> LoadPublished(const std::string& path) {
  const CsvTable t = ReadCsv(path);
  const int cq = t.RequireColumn("question"), c4 = t.RequireColumn("average_table4"),
            c6 = t.RequireColumn("average_table6"), cc = t.RequireColumn("classification_table6"),
            ce = t.RequireColumn("expected_table6"), ct = t.RequireColumn("target_reached_table6"),
            c12 = t.RequireColumn("expected_tables1_2");
  std::vector<PublishedRow> rows;
  std::set<int> seen;
  for (size_t r = 0; r < t.rows.size(); ++r) {
    PublishedRow p;
    p.question = ParseQuestionNumber(t, r, cq);
    if (!seen.insert(p.question).second)
      throw FileError(path, t.Where(r, "question") + ": question " + std::to_string(p.question) +
                                " appears twice");
    p.average_table4 = ParseNumber(t, r, c4);
    p.average_table6 = ParseNumber(t, r, c6);
    p.classification_table6 = t.rows[r][cc];
    p.expected_table6 = t.rows[r][ce];
    p.target_reached_table6 = t.rows[r][ct];
    p.expected_tables1_2 = t.rows[r][c12];
    rows.push_back(p);
  }
  return rows;
}

std::map<std::string, double> LoadPublishedSubjectMeans(const std::string& path) {
  const CsvTable t = ReadCsv(path);
  const int cs = t.RequireColumn("subject");
  const int cm =
      t.Column("average_table5") >= 0 ? t.Column("average_table5") : t.RequireColumn("mean");
  std::map<std::string, double> means;
  for (size_t r = 0; r < t.rows.size(); ++r)
    if (!means.emplace(t.rows[r][cs], ParseNumber(t, r, cm)).second)
      throw FileError(path,
                      t.Where(r, "subject") + ": subject '" + t.rows[r][cs] + "' appears twice");
  return means;
}

RuleTable RuleTable::Default() {
  RuleTable rules;
  const std::map<std::string, std::pair<int, int>> spans = {
      {"H", {2, 2}}, {"MH", {1, 2}}, {"M", {1, 1}}, {"ML", {0, 1}}, {"L", {0, 0}}};
  for (const auto& [expected, span] : spans) {
    for (const char* obtained : {"L", "M", "H"}) {
      const int level = Level(obtained);
      std::string code = "x";
      if (level > span.second)
        code = "xx";
      else if (level == span.first - 1)
        code = "x-";
      else if (level < span.first - 1)
        code = "n";
      rules.codes_[{expected, obtained}] = code;
    }
  }
  return rules;
}

RuleTable RuleTable::Load(const std::string& path) {
  const CsvTable t = ReadCsv(path);
  const int ce = t.RequireColumn("expected"), cc = t.RequireColumn("class"),
            cd = t.RequireColumn("code");
  RuleTable rules;
  for (size_t r = 0; r < t.rows.size(); ++r) {
    const std::string& e = t.rows[r][ce];
    const std::string& c = t.rows[r][cc];
    const std::string& code = t.rows[r][cd];
    if (!IsExpectedClass(e))
      throw FileError(path, t.Where(r, "expected") + ": '" + e + "' is not H, MH, M, ML or L");
    if (c != "H" && c != "M" && c != "L")
      throw FileError(path, t.Where(r, "class") + ": '" + c + "' is not H, M or L");
    if (code != "x" && code != "x-" && code != "xx" && code != "n") {
      throw FileError(path, t.Where(r, "code") + ": '" + code + "' is not x, x-, xx or n");
    }
    rules.codes_[{e, c}] = code;
  }
  for (const char* e : {"H", "MH", "M", "ML", "L"})
    for (const char* c : {"L", "M", "H"})
      if (!rules.codes_.count({e, c})) {
        throw FileError(path, std::string("no rule for expected ") + e + " and class " + c);
      }
  return rules;
}

std::string RuleTable::Code(const std::string& expected, const std::string& obtained) const {
  auto it = codes_.find({expected, obtained});
  return it == codes_.end() ? "?" : it->second;
}

std::string RuleTable::ToCsv() const {
  std::string out = "expected,class,code\n";
  for (const auto& [key, code] : codes_) out += key.first + "," + key.second + "," + code + "\n";
  return out;
}

}  // namespace campelo
