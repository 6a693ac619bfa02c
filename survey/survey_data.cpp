#include "survey/survey_data.h"

#include <charconv>
#include <cmath>
#include <set>

#include "core/csv.h"
#include "core/error.h"

namespace campelo {
namespace {

std::string Where(const CsvTable& t, size_t row, const std::string& column) {
  return "line " + std::to_string(t.lines[row]) + " (row " + std::to_string(row + 1) +
         "), column '" + column + "'";
}

std::optional<int> ParseQuestionHeader(const std::string& h) {
  std::string digits = (!h.empty() && (h[0] == 'q' || h[0] == 'Q')) ? h.substr(1) : h;
  int q = 0;
  auto [ptr, ec] = std::from_chars(digits.data(), digits.data() + digits.size(), q);
  if (ec != std::errc() || ptr != digits.data() + digits.size() || q <= 0 || digits.empty())
    return std::nullopt;
  return q;
}

double ParseNumber(const CsvTable& t, size_t row, int col) {
  const std::string& s = t.rows[row][col];
  std::string normalised = s;
  for (char& c : normalised)
    if (c == ',') c = '.';  // the paper prints decimals with commas
  double v = 0;
  auto [ptr, ec] = std::from_chars(normalised.data(), normalised.data() + normalised.size(), v);
  if (ec != std::errc() || ptr != normalised.data() + normalised.size() || !std::isfinite(v)) {
    throw FileError(t.path, Where(t, row, t.header[col]) + ": '" + s + "' is not a number");
  }
  return v;
}

int Level(const std::string& obtained) { return obtained == "L" ? 0 : obtained == "M" ? 1 : 2; }

}  // namespace

bool IsExpectedClass(const std::string& s) {
  return s == "H" || s == "MH" || s == "M" || s == "ML" || s == "L";
}

VoteTable LoadVotes(const std::string& path) {
  const CsvTable t = ReadCsv(path);
  VoteTable v;
  v.path = path;
  if (t.header.empty() || t.header[0] != "subject") {
    throw FileError(path, "the first column must be 'subject'");
  }
  std::set<int> seen_questions;
  for (size_t c = 1; c < t.header.size(); ++c) {
    const auto q = ParseQuestionHeader(t.header[c]);
    if (!q)
      throw FileError(path, "column " + std::to_string(c + 1) + " ('" + t.header[c] +
                                "') is not a question (q1, q2, …)");
    if (!seen_questions.insert(*q).second)
      throw FileError(path, "question " + std::to_string(*q) + " appears twice in the header");
    v.questions.push_back(*q);
  }
  std::set<std::string> seen_subjects;
  for (size_t r = 0; r < t.rows.size(); ++r) {
    const std::string& subject = t.rows[r][0];
    if (subject.empty()) throw FileError(path, Where(t, r, "subject") + ": empty subject");
    if (!seen_subjects.insert(subject).second) {
      throw FileError(path, Where(t, r, "subject") + ": duplicate subject '" + subject + "'");
    }
    v.subjects.push_back(subject);
    std::vector<std::optional<int>> row;
    for (size_t c = 1; c < t.header.size(); ++c) {
      std::string s = t.rows[r][c];
      while (!s.empty() && s.back() == ' ') s.pop_back();
      while (!s.empty() && s.front() == ' ') s.erase(s.begin());
      if (s.empty()) {
        row.push_back(std::nullopt);
        continue;
      }
      int vote = 0;
      auto [ptr, ec] = std::from_chars(s.data(), s.data() + s.size(), vote);
      if (ec != std::errc() || ptr != s.data() + s.size()) {
        throw FileError(path,
                        Where(t, r, t.header[c]) + ": vote '" + s + "' is not an integer 0..10");
      }
      if (vote < 0 || vote > 10) {
        throw FileError(path, Where(t, r, t.header[c]) + ": vote " + s + " is outside 0..10");
      }
      row.push_back(vote);
    }
    v.votes.push_back(std::move(row));
  }
  if (v.subjects.empty()) throw FileError(path, "has no subjects");
  return v;
}

std::vector<QuestionInfo> LoadQuestions(const std::string& path, const VoteTable& votes) {
  const CsvTable t = ReadCsv(path);
  const int cq = t.RequireColumn("question"), ce = t.RequireColumn("expected");
  const int cc = t.Column("characteristic"), cs = t.Column("scope"), cr = t.Column("render"),
            cd = t.Column("drawing");
  std::map<int, QuestionInfo> by_number;
  for (size_t r = 0; r < t.rows.size(); ++r) {
    QuestionInfo q;
    const double number = ParseNumber(t, r, cq);
    q.question = int(number);
    q.expected = t.rows[r][ce];
    if (!IsExpectedClass(q.expected)) {
      throw FileError(
          path, Where(t, r, "expected") + ": '" + q.expected + "' is not one of H, MH, M, ML, L");
    }
    if (cc >= 0) q.characteristic = t.rows[r][cc];
    if (cs >= 0) q.scope = t.rows[r][cs];
    if (cr >= 0) q.render = t.rows[r][cr];
    if (cd >= 0) q.drawing = t.rows[r][cd];
    if (!by_number.emplace(q.question, q).second) {
      throw FileError(path, Where(t, r, "question") + ": question " + std::to_string(q.question) +
                                " is described twice");
    }
  }
  std::vector<QuestionInfo> out;
  for (int q : votes.questions) {
    auto it = by_number.find(q);
    if (it == by_number.end()) {
      throw FileError(votes.path, "column 'q" + std::to_string(q) + "': unknown question (not in " +
                                      path + ")");
    }
    out.push_back(it->second);
  }
  return out;
}

std::vector<PublishedRow> LoadPublished(const std::string& path) {
  const CsvTable t = ReadCsv(path);
  const int cq = t.RequireColumn("question"), c4 = t.RequireColumn("average_table4"),
            c6 = t.RequireColumn("average_table6"), cc = t.RequireColumn("classification_table6"),
            ce = t.RequireColumn("expected_table6"), ct = t.RequireColumn("target_reached_table6"),
            c12 = t.RequireColumn("expected_tables1_2");
  std::vector<PublishedRow> rows;
  for (size_t r = 0; r < t.rows.size(); ++r) {
    PublishedRow p;
    p.question = int(ParseNumber(t, r, cq));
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
  for (size_t r = 0; r < t.rows.size(); ++r) means[t.rows[r][cs]] = ParseNumber(t, r, cm);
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
      throw FileError(path, Where(t, r, "expected") + ": '" + e + "' is not H, MH, M, ML or L");
    if (c != "H" && c != "M" && c != "L")
      throw FileError(path, Where(t, r, "class") + ": '" + c + "' is not H, M or L");
    if (code != "x" && code != "x-" && code != "xx" && code != "n") {
      throw FileError(path, Where(t, r, "code") + ": '" + code + "' is not x, x-, xx or n");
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
