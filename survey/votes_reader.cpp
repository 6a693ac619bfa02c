// Reading a questionnaire's votes (paper §4, Table 3) in the layouts people export them in: the
// paper's wide table (one row per subject), a form tool's export (a Timestamp column, the
// question texts as headers), and long format (one row per vote).
#include <algorithm>
#include <cctype>
#include <charconv>
#include <limits>
#include <set>

#include "core/csv.h"
#include "core/error.h"
#include "core/parse.h"
#include "survey/survey_data.h"

namespace campelo {
namespace {

// "q7", "Q7", "7", "Question 7", and a form's "Q7. How well…" / "7) …": the number in front.
std::optional<int> QuestionNumberIn(const std::string& header) {
  std::string h = Lowercase(Trimmed(header));
  if (h.rfind("question", 0) == 0)
    h = Trimmed(h.substr(8));
  else if (!h.empty() && h[0] == 'q')
    h = h.substr(1);
  int q = 0;
  const auto [ptr, ec] = std::from_chars(h.data(), h.data() + h.size(), q);
  if (ec != std::errc() || ptr == h.data() || q <= 0) return std::nullopt;
  const std::string rest(ptr, static_cast<const char*>(h.data() + h.size()));
  // "5.9" and "q5.2" are decimals, not question 5 followed by a full stop.
  if (rest.size() > 1 && rest[0] == '.' && std::isdigit(static_cast<unsigned char>(rest[1])))
    return std::nullopt;
  if (rest.empty() || rest[0] == '.' || rest[0] == ')' || rest[0] == ':' || rest[0] == ' ')
    return q;
  return std::nullopt;  // "q7b", "2nd": not a question number
}

struct QuestionMatcher {
  std::map<std::string, int> by_text;  // lower-cased, trimmed text → question
  std::map<std::string, int> mapped;   // header → question, from --columns qN=HEADER

  std::optional<int> Match(const std::string& header) const {
    if (auto it = mapped.find(header); it != mapped.end()) return it->second;
    if (auto q = QuestionNumberIn(header)) return q;
    if (auto it = by_text.find(Lowercase(Trimmed(header))); it != by_text.end()) return it->second;
    return std::nullopt;
  }
};

// The column a role maps to: --columns ROLE=HEADER (or #K), else a header named like the role.
int RoleColumn(const CsvTable& t, const VoteReadOptions& o, const std::string& role) {
  if (auto it = o.columns.find(role); it != o.columns.end()) {
    const std::string& h = it->second;
    if (h.size() > 1 && h[0] == '#') {
      int k = 0;
      const auto [ptr, ec] = std::from_chars(h.data() + 1, h.data() + h.size(), k);
      if (ec != std::errc() || ptr != h.data() + h.size() || k < 1 || k > int(t.header.size()))
        throw FileError(t.path, "--columns " + role + "=" + h + ": the file has columns #1..#" +
                                    std::to_string(t.header.size()));
      return k - 1;
    }
    for (size_t c = 0; c < t.header.size(); ++c)
      if (t.header[c] == h) return int(c);
    throw FileError(t.path, "--columns " + role + "=" + h + ": no column has that header");
  }
  for (size_t c = 0; c < t.header.size(); ++c)
    if (Lowercase(Trimmed(t.header[c])) == role) return int(c);
  return -1;
}

std::optional<int> ParseVote(const CsvTable& t, size_t r, int c, const VoteReadOptions& o) {
  const VoteScale& scale = o.scale;
  const std::string s = Trimmed(t.rows[r][size_t(c)]);
  if (s.empty()) return std::nullopt;
  int vote = 0;
  const auto [ptr, ec] = std::from_chars(s.data(), s.data() + s.size(), vote);
  if (ec != std::errc() || ptr != s.data() + s.size()) {
    throw FileError(t.path, t.Where(r, t.header[size_t(c)]) + ": vote '" + s +
                                "' is not an integer" +
                                (o.scale_assumed ? std::string() : " " + scale.Text()));
  }
  if (vote < scale.lo || vote > scale.hi) {
    throw FileError(t.path, t.Where(r, t.header[size_t(c)]) + ": vote " + s + " is outside " +
                                scale.Text() +
                                (o.scale_assumed ? " (no --scale was given and the paper's " +
                                                       scale.Text() + " was assumed; give --scale)"
                                                 : std::string()));
  }
  return vote;
}

QuestionMatcher MakeMatcher(const VoteReadOptions& o, const std::string& path) {
  QuestionMatcher m;
  for (const auto& [q, text] : o.question_texts)
    if (!Trimmed(text).empty()) m.by_text[Lowercase(Trimmed(text))] = q;
  for (const auto& [role, header] : o.columns) {
    if (role == "subject" || role == "question" || role == "vote") continue;
    const auto q = QuestionNumberIn(role);
    if (!q || role != "q" + std::to_string(*q))
      throw FileError(path, "--columns " + role +
                                "=…: the role must be subject, question, vote "
                                "or qN");
    m.mapped[header] = *q;
  }
  return m;
}

VoteTable ReadWide(const CsvTable& t, const VoteReadOptions& o) {
  VoteTable v;
  v.path = t.path;
  v.scale = o.scale;
  QuestionMatcher matcher = MakeMatcher(o, t.path);
  // --columns qN=HEADER (or #K) names a column of this file; one that is not there is an error,
  // not a question silently left out.
  {
    std::map<std::string, int> resolved;
    for (const auto& [header, q] : matcher.mapped) {
      const std::string role = "q" + std::to_string(q);
      if (header.size() > 1 && header[0] == '#') {
        int k = 0;
        const auto [ptr, ec] = std::from_chars(header.data() + 1, header.data() + header.size(), k);
        if (ec != std::errc() || ptr != header.data() + header.size() || k < 1 ||
            k > int(t.header.size()))
          throw FileError(t.path, "--columns " + role + "=" + header +
                                      ": the file has columns #1..#" +
                                      std::to_string(t.header.size()));
        resolved[t.header[size_t(k - 1)]] = q;
      } else if (std::find(t.header.begin(), t.header.end(), header) == t.header.end()) {
        throw FileError(t.path, "--columns " + role + "=" + header + ": no column has that header");
      } else {
        resolved[header] = q;
      }
    }
    matcher.mapped = std::move(resolved);
  }
  const int subject_column = RoleColumn(t, o, "subject");
  std::vector<int> question_columns;
  std::set<int> seen;
  for (size_t c = 0; c < t.header.size(); ++c) {
    if (int(c) == subject_column) continue;
    const auto q = matcher.Match(t.header[c]);
    if (!q) {
      v.ignored_columns.push_back(t.header[c]);
      continue;
    }
    if (!seen.insert(*q).second)
      throw FileError(t.path, "question " + std::to_string(*q) + " has two columns (the second: '" +
                                  t.header[c] + "')");
    v.questions.push_back(*q);
    question_columns.push_back(int(c));
  }
  if (v.questions.empty())
    throw FileError(t.path,
                    "no column is a question (headers q1, q2, … or a question's text from the "
                    "questions file; or map them with --columns q1=HEADER)");
  if (!v.ignored_columns.empty()) {
    std::string names;
    for (const std::string& n : v.ignored_columns) names += (names.empty() ? "'" : ", '") + n + "'";
    Warn(t.path + ": ignored column" + (v.ignored_columns.size() > 1 ? "s " : " ") + names +
         " (neither the subject nor a question; map one with --columns qN=HEADER)");
  }
  if (subject_column < 0)
    Warn(t.path +
         ": no 'subject' column; subjects are named by their row (map one with "
         "--columns subject=HEADER)");
  std::set<std::string> subjects;
  for (size_t r = 0; r < t.rows.size(); ++r) {
    const std::string subject = subject_column >= 0 ? Trimmed(t.rows[r][size_t(subject_column)])
                                                    : "row " + std::to_string(r + 1);
    if (subject.empty())
      throw FileError(t.path, t.Where(r, t.header[size_t(subject_column)]) + ": empty subject");
    if (!subjects.insert(subject).second)
      throw FileError(t.path, t.Where(r, t.header[size_t(subject_column)]) +
                                  ": duplicate subject '" + subject + "'");
    v.subjects.push_back(subject);
    std::vector<std::optional<int>> row;
    for (int c : question_columns) row.push_back(ParseVote(t, r, c, o));
    v.votes.push_back(std::move(row));
  }
  return v;
}

VoteTable ReadLong(const CsvTable& t, const VoteReadOptions& o) {
  VoteTable v;
  v.path = t.path;
  v.scale = o.scale;
  const QuestionMatcher matcher = MakeMatcher(o, t.path);
  const int cs = RoleColumn(t, o, "subject"), cq = RoleColumn(t, o, "question"),
            cv = RoleColumn(t, o, "vote");
  for (const auto& [role, c] : {std::pair{"subject", cs}, {"question", cq}, {"vote", cv}})
    if (c < 0)
      throw FileError(t.path, std::string("a long votes file needs a '") + role +
                                  "' column (or --columns " + role + "=HEADER)");
  std::map<std::string, size_t> subject_index;
  std::map<std::pair<std::string, int>, std::optional<int>> votes;
  std::set<int> questions;
  for (size_t r = 0; r < t.rows.size(); ++r) {
    const std::string subject = Trimmed(t.rows[r][size_t(cs)]);
    if (subject.empty())
      throw FileError(t.path, t.Where(r, t.header[size_t(cs)]) + ": empty subject");
    const std::string question_text = t.rows[r][size_t(cq)];
    const auto q = matcher.Match(question_text);
    if (!q)
      throw FileError(t.path, t.Where(r, t.header[size_t(cq)]) + ": '" + question_text +
                                  "' is not a question (a number, qN or a question's text)");
    if (votes.count({subject, *q}))
      throw FileError(t.path, t.Where(r, t.header[size_t(cq)]) + ": subject '" + subject +
                                  "' already voted on question " + std::to_string(*q));
    votes[{subject, *q}] = ParseVote(t, r, cv, o);
    questions.insert(*q);
    if (subject_index.emplace(subject, v.subjects.size()).second) v.subjects.push_back(subject);
  }
  v.questions.assign(questions.begin(), questions.end());
  for (const std::string& subject : v.subjects) {
    std::vector<std::optional<int>> row;
    for (int q : v.questions) {
      auto it = votes.find({subject, q});
      row.push_back(it == votes.end() ? std::nullopt : it->second);
    }
    v.votes.push_back(std::move(row));
  }
  return v;
}

}  // namespace

VoteLayout ParseVoteLayout(const std::string& text) {
  if (text == "auto") return VoteLayout::kAuto;
  if (text == "wide") return VoteLayout::kWide;
  if (text == "long") return VoteLayout::kLong;
  throw InputError("--layout: '" + text + "' is not auto, wide or long");
}

std::pair<std::string, std::string> ParseColumnMapping(const std::string& text) {
  const size_t eq = text.find('=');
  if (eq == std::string::npos || eq == 0 || eq + 1 == text.size())
    throw InputError("--columns: '" + text + "' is not ROLE=HEADER (subject, question, vote, qN)");
  return {Lowercase(Trimmed(text.substr(0, eq))), text.substr(eq + 1)};
}

VoteTable LoadVotes(const std::string& path, const VoteReadOptions& options) {
  if (!(options.scale.lo < options.scale.hi) || options.scale.lo < -1000000 ||
      options.scale.hi > 1000000)
    throw InputError("the vote scale must be LO..HI with LO < HI");
  const CsvTable t = ReadCsv(path);
  VoteLayout layout = options.layout;
  if (layout == VoteLayout::kAuto) {
    const bool has_long_columns = RoleColumn(t, options, "subject") >= 0 &&
                                  RoleColumn(t, options, "question") >= 0 &&
                                  RoleColumn(t, options, "vote") >= 0;
    layout = has_long_columns ? VoteLayout::kLong : VoteLayout::kWide;
  }
  VoteTable v = layout == VoteLayout::kLong ? ReadLong(t, options) : ReadWide(t, options);
  if (v.subjects.empty()) throw FileError(path, "has no subjects");
  if (options.scale_assumed) {
    // The paper's scale only when the votes reach its top (a Likert study's answers reach the
    // top of their own scale; the paper's votes lie in 2..10); ParseVote refused any outside it.
    int lo = std::numeric_limits<int>::max(), hi = std::numeric_limits<int>::min();
    for (const auto& row : v.votes)
      for (const std::optional<int>& vote : row)
        if (vote) lo = std::min(lo, *vote), hi = std::max(hi, *vote);
    const VoteScale& assumed = options.scale;
    if (lo <= hi && hi < assumed.hi) {
      const std::string range = std::to_string(lo) + ".." + std::to_string(hi);
      throw FileError(path, "the votes lie in " + range + " and no scale was given: give --scale " +
                                (lo < hi ? range : std::string("LO..HI")) +
                                ", or the scale the study asked (--scale " + assumed.Text() +
                                " if it was the paper's)");
    }
    v.scale = assumed;
  }
  return v;
}

}  // namespace campelo
