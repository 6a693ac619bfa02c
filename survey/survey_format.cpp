// Text forms of the survey report: JSON, Markdown, LaTeX and CSV tables.
#include <cmath>
#include <cstdio>
#include <sstream>

#include "core/csv.h"
#include "core/format.h"
#include "survey/survey_report.h"

namespace campelo {
namespace {

using nlohmann::json;

json Number(double v) { return std::isfinite(v) ? json(v) : json(nullptr); }

// Tables leave a non-finite statistic blank.
std::string Fixed(double v, int digits = 2) {
  return std::isfinite(v) ? FormatFixed(v, digits) : "";
}

}  // namespace

json ReportToJson(const SurveyReport& r) {
  json questions = json::array();
  for (const QuestionResult& q : r.questions) {
    json j{{"question", q.question},
           {"n", q.n},
           {"mean", Number(q.mean)},
           {"sd", Number(q.sd)},
           {"ci95_low", Number(q.ci95_low)},
           {"ci95_high", Number(q.ci95_high)},
           {"bootstrap_low", Number(q.boot_low)},
           {"bootstrap_high", Number(q.boot_high)},
           {"class", q.cls},
           {"undetermined", q.undetermined},
           {"expected", q.expected},
           {"code", q.code},
           {"characteristic", q.characteristic},
           {"scope", q.scope}};
    if (q.published_mean) {
      j["published_mean"] = *q.published_mean;
      j["published_class"] = q.published_class;
      j["published_table6_class"] = q.published_table_class;
      j["published_table6_expected"] = q.published_expected;
      j["published_code"] = q.published_code;
    }
    questions.push_back(j);
  }
  json subjects = json::array();
  for (const SubjectResult& s : r.subjects) {
    json j{{"subject", s.subject},
           {"n", s.n},
           {"mean", Number(s.mean)},
           {"sd", Number(s.sd)},
           {"agreement", Number(s.agreement)},
           {"straight_lining", s.straight_lining},
           {"outlier", s.outlier},
           {"inconsistent_control", s.inconsistent}};
    j["control_difference"] = s.control_difference ? json(*s.control_difference) : json(nullptr);
    if (s.published_mean) j["published_mean"] = *s.published_mean;
    subjects.push_back(j);
  }
  const ReliabilityResult& rel = r.reliability;
  json icc = json::object(), icc_tests = json::object();
  for (const auto& [name, v] : rel.icc) {
    icc[name] = Number(v.value);
    icc_tests[name] = {{"F", Number(v.f)}, {"df1", v.df1}, {"df2", v.df2}, {"p", Number(v.p)}};
  }
  json out{
      {"questions", questions},
      {"subjects", subjects},
      {"reliability",
       {{"complete_subjects", rel.complete_subjects},
        {"complete_subject_names", rel.complete_subject_names},
        {"cronbach_alpha", Number(rel.cronbach_alpha)},
        {"icc", icc},
        {"icc_tests", icc_tests},
        {"friedman",
         {{"statistic", Number(rel.friedman.statistic)},
          {"df", Number(rel.friedman.df)},
          {"p", Number(rel.friedman.p)}}},
        {"control_pair",
         rel.control_note.empty()
             ? json{{"questions", {r.options.control_pair->first, r.options.control_pair->second}},
                    {"pairs", rel.control_pairs},
                    {"mean_difference", Number(rel.control_mean_difference)},
                    {"t", Number(rel.control_t)},
                    {"p", Number(rel.control_p)},
                    {"inconsistent_subjects", rel.control_inconsistent}}
             : json{{"note", rel.control_note}}}}},
      {"counts", r.counts},
      {"scale", {r.votes.scale.lo, r.votes.scale.hi}},
      {"thresholds", {{"low", r.options.low}, {"high", r.options.high}}}};
  if (!r.votes.ignored_columns.empty()) out["ignored_columns"] = r.votes.ignored_columns;
  if (!r.audit.is_null()) out["audit"] = r.audit;
  return out;
}

std::string QuestionsCsv(const SurveyReport& r) {
  std::ostringstream out;
  out << "question,n,mean,sd,ci95_low,ci95_high,bootstrap_low,bootstrap_high,class,undetermined,"
         "expected,code,"
         "published_mean,published_class,published_code\n";
  for (const QuestionResult& q : r.questions) {
    out << q.question << "," << q.n << "," << Fixed(q.mean, 4) << "," << Fixed(q.sd, 4) << ","
        << Fixed(q.ci95_low, 4) << "," << Fixed(q.ci95_high, 4) << "," << Fixed(q.boot_low, 4)
        << "," << Fixed(q.boot_high, 4) << "," << q.cls << ","
        << (q.undetermined ? "true" : "false") << "," << q.expected << "," << CsvField(q.code)
        << "," << (q.published_mean ? Fixed(*q.published_mean, 2) : "") << "," << q.published_class
        << "," << CsvField(q.published_code) << "\n";
  }
  return out.str();
}

std::string SubjectsCsv(const SurveyReport& r) {
  std::ostringstream out;
  out << "subject,n,mean,sd,agreement,straight_lining,outlier,control_difference,inconsistent_"
         "control,published_mean\n";
  for (const SubjectResult& s : r.subjects) {
    out << CsvTextField(s.subject) << "," << s.n << "," << Fixed(s.mean, 4) << "," << Fixed(s.sd, 4)
        << "," << Fixed(s.agreement, 4) << "," << (s.straight_lining ? "true" : "false") << ","
        << (s.outlier ? "true" : "false") << ","
        << (s.control_difference ? Fixed(*s.control_difference, 0) : "") << ","
        << (s.inconsistent ? "true" : "false") << ","
        << (s.published_mean ? Fixed(*s.published_mean, 2) : "") << "\n";
  }
  return out.str();
}

std::string ReportToMarkdown(const SurveyReport& r) {
  std::ostringstream md;
  md << "# Questionnaire report\n\n";
  md << "Votes " << r.votes.scale.Text() << ". Classes: H mean > " << Fixed(r.options.high, 2)
     << ", L mean < " << Fixed(r.options.low, 2)
     << ", M otherwise; *undetermined* when the 95% t interval straddles a boundary. A question "
        "with no expected level gets a class but no code.\n\n";
  md << "## Per question (Table 4, Table 6)\n\n";
  md << "| question | n | mean | sd | 95% t interval | bootstrap 95% | class | expected | code |";
  const bool published = !r.audit.is_null();
  if (published) md << " published mean | published class | published code |";
  md << "\n|---|---|---|---|---|---|---|---|---|" << (published ? "---|---|---|" : "") << "\n";
  for (const QuestionResult& q : r.questions) {
    md << "| " << q.question << " | " << q.n << " | " << Fixed(q.mean) << " | " << Fixed(q.sd)
       << " | " << Fixed(q.ci95_low) << "–" << Fixed(q.ci95_high) << " | " << Fixed(q.boot_low)
       << "–" << Fixed(q.boot_high) << " | " << q.cls << (q.undetermined ? " (undetermined)" : "")
       << " | " << q.expected << " | " << q.code << " |";
    if (published) {
      md << " " << (q.published_mean ? Fixed(*q.published_mean) : "") << " | " << q.published_class
         << " | " << q.published_code << " |";
    }
    md << "\n";
  }
  md << "\nCodes: ";
  for (const auto& [code, n] : r.counts) md << code << " " << n << "; ";
  md << "\n\n## Per subject (Table 5)\n\n| subject | n | mean | sd | agreement | flags "
        "|\n|---|---|---|---|---|---|\n";
  for (const SubjectResult& s : r.subjects) {
    std::string flags;
    if (s.straight_lining) flags += "straight-lining ";
    if (s.outlier) flags += "outlier ";
    if (s.inconsistent) flags += "inconsistent-control ";
    md << "| " << MarkdownCell(s.subject) << " | " << s.n << " | " << Fixed(s.mean) << " | "
       << Fixed(s.sd) << " | " << Fixed(s.agreement) << " | " << flags << "|\n";
  }
  const ReliabilityResult& rel = r.reliability;
  md << "\n## Reliability\n\nOver the " << rel.complete_subjects
     << " subjects who answered every question (questions as targets, subjects as raters):\n\n";
  md << "- Cronbach's alpha " << Fixed(rel.cronbach_alpha, 3) << "\n";
  for (const auto& [name, v] : rel.icc) {
    md << "- " << name << " " << Fixed(v.value, 3) << " (F " << Fixed(v.f, 2) << ", df " << v.df1
       << "/" << v.df2 << ", p " << Fixed(v.p, 4) << ")\n";
  }
  if (std::isfinite(rel.friedman.p))
    md << "- Friedman chi-squared " << Fixed(rel.friedman.statistic, 2) << ", df "
       << rel.friedman.df << ", p " << Fixed(rel.friedman.p, 5) << "\n";
  else
    md << "- Friedman: not computable (it needs a subject who answered every question, and "
          "votes not all tied within each subject)\n";
  if (!rel.control_note.empty()) {
    md << "- " << rel.control_note << "\n";
  } else {
    md << "- Control pair Q" << r.options.control_pair->first << " vs Q"
       << r.options.control_pair->second << ": " << rel.control_pairs
       << " subjects, mean difference " << Fixed(rel.control_mean_difference);
    if (rel.control_pairs >= 2)
      md << " (paired t " << Fixed(rel.control_t, 2) << ", p " << Fixed(rel.control_p, 4) << ")";
    else
      md << " (too few subjects answered both for a test)";
    md << ", " << rel.control_inconsistent << " differ by "
       << Fixed(0.3 * (r.votes.scale.hi - r.votes.scale.lo), 1) << " or more\n";
  }
  if (published) {
    const json& a = r.audit;
    md << "\n## Audit of the published tables\n\n";
    md << "- Table 6's classification row recomputed from the published averages: "
       << a["published_class_reproduced"].get<int>() << " of "
       << a["published_questions"].get<size_t>() << "\n";
    md << "- Recomputed means that differ from Table 4 (> 0.005): " << a["mean_differences"].size()
       << "\n";
    for (const json& d : a["mean_differences"]) {
      md << "  - Q" << d["question"].get<int>() << ": " << Fixed(d["recomputed"].get<double>())
         << " from n = " << d["n"].get<size_t>() << " vs " << Fixed(d["published"].get<double>())
         << " published\n";
    }
    md << "- Published codes that depart from the rule (on Table 6's own class and expected rows): "
       << a["code_departures_from_rule"].size() << "\n";
    for (const json& d : a["code_departures_from_rule"]) {
      md << "  - Q" << d["question"].get<int>() << ": " << d["class"].get<std::string>()
         << " vs expected " << d["expected"].get<std::string>() << " printed "
         << d["published_code"].get<std::string>() << ", rule " << d["rule_code"].get<std::string>()
         << "\n";
    }
    md << "- Questions where Table 6's expected row disagrees with Tables 1–2: ";
    for (const json& d : a["expected_row_disagreements"])
      md << "Q" << d["question"].get<int>() << " ";
    md << "(" << a["expected_row_disagreements"].size() << ")\n";
    md << "- The text's counts (x 19, x- 5, xx 3, n 1) vs the table's own: ";
    for (const auto& [code, n] : a["table_counts"].items())
      md << code << " " << n.get<int>() << ", ";
    md << (a["text_counts_match_table"].get<bool>() ? "they agree" : "they differ") << "\n";
    if (a.contains("subject_mean_differences")) {
      md << "- Subject means that differ from Table 5 (> 0.005): "
         << a["subject_mean_differences"].size() << "\n";
    }
  }
  return md.str();
}

std::string ReportToLatex(const SurveyReport& r) {
  std::ostringstream tex;
  tex << "\\begin{tabular}{rrrrllll}\n\\hline\nQ & n & mean & sd & 95\\% CI & class & expected & "
         "code \\\\\n\\hline\n";
  for (const QuestionResult& q : r.questions) {
    std::string code = q.code;
    if (code == "x-") code = "x$-$";
    tex << q.question << " & " << q.n << " & " << Fixed(q.mean) << " & " << Fixed(q.sd) << " & "
        << Fixed(q.ci95_low) << "--" << Fixed(q.ci95_high) << " & " << q.cls
        << (q.undetermined ? "?" : "") << " & " << q.expected << " & " << code << " \\\\\n";
  }
  tex << "\\hline\n\\end{tabular}\n";
  return tex.str();
}

}  // namespace campelo
