#include "survey/survey_report.h"

#include <algorithm>
#include <cmath>
#include <tuple>

#include "core/error.h"
#include "core/stats.h"

namespace campelo {

std::string Classify(double mean, double low, double high) {
  if (mean > high) return "H";
  if (mean < low) return "L";
  return "M";
}

std::pair<double, double> DefaultThresholds(const VoteScale& scale) {
  const double range = scale.hi - scale.lo;
  return {scale.lo + 0.45 * range, scale.lo + 0.6 * range};
}

bool SurveyOptions::IsValid(std::string* why, bool need_paths) const {
  if (need_paths && votes_path.empty()) {
    *why = "survey.votes_path is needed";
    return false;
  }
  const VoteScale& s = read.scale;
  if (!(s.lo < s.hi)) {
    *why = "--scale must be LO..HI with LO < HI";
    return false;
  }
  if (!(low < high) || low < s.lo || high > s.hi) {
    *why = "--thresholds must be LOW,HIGH with " + std::to_string(s.lo) +
           " <= LOW < HIGH <= " + std::to_string(s.hi) + " (the vote scale)";
    return false;
  }
  if (control_pair && control_pair->first == control_pair->second) {
    *why = "--control: a control pair is two different questions, not Q" +
           std::to_string(control_pair->first) + " twice";
    return false;
  }
  if (bootstrap_resamples < 100) {
    *why = "survey.bootstrap_resamples must be at least 100";
    return false;
  }
  return true;
}

namespace {

int QuestionIndex(const VoteTable& v, int question) {
  for (size_t j = 0; j < v.questions.size(); ++j)
    if (v.questions[j] == question) return int(j);
  return -1;
}

void AnalyzeQuestions(const SurveyOptions& o, const std::vector<QuestionInfo>& info,
                      const RuleTable& rules, SurveyReport* report) {
  const VoteTable& v = report->votes;
  for (size_t j = 0; j < v.questions.size(); ++j) {
    QuestionResult q;
    q.question = v.questions[j];
    std::vector<double> answers;
    for (const auto& row : v.votes)
      if (row[j]) answers.push_back(*row[j]);
    q.n = answers.size();
    q.expected = info[j].expected;
    q.characteristic = info[j].characteristic;
    q.scope = info[j].scope;
    if (answers.empty()) {
      q.mean = q.sd = q.ci95_low = q.ci95_high = q.boot_low = q.boot_high = std::nan("");
      q.cls = "";
      q.undetermined = true;
      q.code = "";
      report->questions.push_back(q);
      continue;
    }
    q.mean = stats::Mean(answers);
    q.sd = stats::SampleSd(answers);
    const stats::Interval t = stats::TInterval(answers, 0.95);
    const stats::Interval b = stats::BootstrapMeanInterval(answers, 0.95, o.bootstrap_resamples,
                                                           o.seed + uint64_t(q.question));
    q.ci95_low = t.low, q.ci95_high = t.high, q.boot_low = b.low, q.boot_high = b.high;
    q.cls = Classify(q.mean, o.low, o.high);
    // Straddling: the interval holds values of two classes (boundaries as Table 6 states them).
    q.undetermined = answers.size() < 2 || (q.ci95_low < o.low && q.ci95_high >= o.low) ||
                     (q.ci95_low <= o.high && q.ci95_high > o.high);
    if (!q.expected.empty()) {  // no expected level: statistics only, no classification code
      q.code = rules.Code(q.expected, q.cls);
      ++report->counts[q.code];
    }
    report->questions.push_back(q);
  }
}

void AnalyzeSubjects(const SurveyOptions& o, SurveyReport* report) {
  const VoteTable& v = report->votes;
  const int c1 = o.control_pair ? QuestionIndex(v, o.control_pair->first) : -1,
            c2 = o.control_pair ? QuestionIndex(v, o.control_pair->second) : -1;
  const double inconsistent_at = 0.3 * (v.scale.hi - v.scale.lo);
  if (!o.control_pair) {
    report->reliability.control_note = "no control pair (--control none)";
  } else if (c1 < 0 || c2 < 0) {
    report->reliability.control_note =
        "control pair Q" + std::to_string(o.control_pair->first) + " vs Q" +
        std::to_string(o.control_pair->second) + " left out: Q" +
        std::to_string(c1 < 0 ? o.control_pair->first : o.control_pair->second) +
        " is not in this survey (set the pair with --control A,B)";
  }
  std::vector<double> means;
  for (size_t i = 0; i < v.subjects.size(); ++i) {
    SubjectResult s;
    s.subject = v.subjects[i];
    std::vector<double> answers, own, others;
    std::map<int, int> value_counts;
    for (size_t j = 0; j < v.questions.size(); ++j) {
      if (!v.votes[i][j]) continue;
      answers.push_back(*v.votes[i][j]);
      ++value_counts[*v.votes[i][j]];
      double sum = 0;
      int count = 0;
      for (size_t r = 0; r < v.subjects.size(); ++r)
        if (r != i && v.votes[r][j]) sum += *v.votes[r][j], ++count;
      if (count > 0) {
        own.push_back(*v.votes[i][j]);
        others.push_back(sum / count);
      }
    }
    s.n = answers.size();
    s.mean = answers.empty() ? std::nan("") : stats::Mean(answers);
    s.sd = stats::SampleSd(answers);
    s.agreement = own.size() >= 3 ? stats::Correlation(own, others) : 0.0;
    int mode_count = 0;
    for (const auto& [value, count] : value_counts) mode_count = std::max(mode_count, count);
    s.straight_lining = s.n >= 5 && double(mode_count) >= 0.8 * double(s.n);
    if (c1 >= 0 && c2 >= 0 && v.votes[i][c1] && v.votes[i][c2]) {
      s.control_difference = double(*v.votes[i][c1] - *v.votes[i][c2]);
      s.inconsistent = std::abs(*s.control_difference) >= inconsistent_at;
    }
    if (!answers.empty()) means.push_back(s.mean);
    report->subjects.push_back(s);
  }
  // Robust z of each subject's mean against all subjects' means (median / MAD).
  if (means.size() >= 3) {
    const double median = stats::Quantile(means, 0.5);
    std::vector<double> deviations;
    for (double m : means) deviations.push_back(std::abs(m - median));
    const double mad = 1.4826 * stats::Quantile(deviations, 0.5);
    for (SubjectResult& s : report->subjects) {
      const bool far = mad > 0 && std::abs(s.mean - median) / mad > 3.5;
      s.outlier = s.n > 0 && (far || (s.n >= 3 && s.agreement < 0.0));
    }
  }
}

void AnalyzeReliability(SurveyReport* report) {
  const VoteTable& v = report->votes;
  ReliabilityResult& r = report->reliability;
  Matrix by_subject;  // rows: complete subjects, columns: questions
  for (size_t i = 0; i < v.subjects.size(); ++i) {
    if (std::all_of(v.votes[i].begin(), v.votes[i].end(),
                    [](const auto& x) { return x.has_value(); })) {
      std::vector<double> row;
      for (const auto& x : v.votes[i]) row.push_back(*x);
      by_subject.push_back(row);
      r.complete_subject_names.push_back(v.subjects[i]);
    }
  }
  r.complete_subjects = by_subject.size();
  // Questions as targets (rows), subjects as raters (columns).
  Matrix by_question(v.questions.size(), std::vector<double>(by_subject.size()));
  for (size_t i = 0; i < by_subject.size(); ++i)
    for (size_t j = 0; j < v.questions.size(); ++j) by_question[j][i] = by_subject[i][j];
  r.cronbach_alpha = by_subject.size() >= 2 ? CronbachAlpha(by_question) : std::nan("");
  if (by_subject.size() >= 2) r.icc = IntraclassCorrelations(by_question);
  if (!by_subject.empty()) r.friedman = FriedmanTest(by_subject);
  std::vector<double> diffs;
  for (const SubjectResult& s : report->subjects) {
    if (!s.control_difference) continue;
    diffs.push_back(*s.control_difference);
    r.control_inconsistent += s.inconsistent;
  }
  r.control_pairs = diffs.size();
  if (diffs.size() >= 2) {
    r.control_mean_difference = stats::Mean(diffs);
    const double se = stats::SampleSd(diffs) / std::sqrt(double(diffs.size()));
    r.control_t = se > 0 ? r.control_mean_difference / se : 0.0;
    const double df = double(diffs.size() - 1);
    r.control_p = se > 0 ? 2.0 * (1.0 - stats::StudentTCdf(std::abs(r.control_t), df)) : 1.0;
  }
}

nlohmann::json AuditPublished(const SurveyOptions& o, const std::vector<PublishedRow>& published,
                              const std::map<std::string, double>& subject_means,
                              const RuleTable& rules, SurveyReport* report) {
  using nlohmann::json;
  json audit;
  json mean_differences = json::array(), code_departures = json::array(),
       expected_disagreements = json::array(), class_mismatches = json::array(),
       table4_vs_table6 = json::array();
  std::map<std::string, int> table_counts;
  int reproduced = 0;
  for (const PublishedRow& p : published) {
    auto it = std::find_if(report->questions.begin(), report->questions.end(),
                           [&](const QuestionResult& q) { return q.question == p.question; });
    if (it == report->questions.end()) continue;
    QuestionResult& q = *it;
    q.published_mean = p.average_table4;
    q.published_class = Classify(p.average_table6, o.low, o.high);
    q.published_table_class = p.classification_table6;
    q.published_expected = p.expected_table6;
    q.published_code = p.target_reached_table6;
    ++table_counts[p.target_reached_table6];
    if (q.published_class == p.classification_table6)
      ++reproduced;
    else
      class_mismatches.push_back({{"question", p.question},
                                  {"computed", q.published_class},
                                  {"table6", p.classification_table6}});
    if (std::abs(p.average_table4 - p.average_table6) > 1e-9) {
      table4_vs_table6.push_back(
          {{"question", p.question}, {"table4", p.average_table4}, {"table6", p.average_table6}});
    }
    if (!std::isnan(q.mean) && std::abs(q.mean - p.average_table4) > 0.005) {
      // The paper may have divided by all 20 subjects, blanks counting as 0.
      double sum = 0;
      for (const auto& row : report->votes.votes) {
        const int j = QuestionIndex(report->votes, q.question);
        if (row[j]) sum += *row[j];
      }
      mean_differences.push_back(
          {{"question", p.question},
           {"recomputed", q.mean},
           {"published", p.average_table4},
           {"difference", q.mean - p.average_table4},
           {"n", q.n},
           {"sum_over_all_subjects", sum / double(report->votes.subjects.size())}});
    }
    const std::string rule_code = rules.Code(p.expected_table6, p.classification_table6);
    if (rule_code != p.target_reached_table6) {
      code_departures.push_back({{"question", p.question},
                                 {"class", p.classification_table6},
                                 {"expected", p.expected_table6},
                                 {"published_code", p.target_reached_table6},
                                 {"rule_code", rule_code}});
    }
    if (p.expected_table6 != q.expected || p.expected_tables1_2 != q.expected) {
      expected_disagreements.push_back({{"question", p.question},
                                        {"table6", p.expected_table6},
                                        {"tables1_2", p.expected_tables1_2},
                                        {"questions_file", q.expected}});
    }
  }
  const std::map<std::string, int> text_counts = {{"x", 19}, {"x-", 5}, {"xx", 3}, {"n", 1}};
  audit["published_class_reproduced"] = reproduced;
  audit["published_questions"] = published.size();
  audit["class_mismatches"] = class_mismatches;
  audit["table4_vs_table6_average"] = table4_vs_table6;
  audit["mean_differences"] = mean_differences;
  audit["code_departures_from_rule"] = code_departures;
  audit["expected_row_disagreements"] = expected_disagreements;
  audit["text_counts"] = text_counts;
  audit["table_counts"] = table_counts;
  audit["text_counts_match_table"] =
      text_counts == std::map<std::string, int>(table_counts.begin(), table_counts.end());
  json subject_differences = json::array();
  for (SubjectResult& s : report->subjects) {
    auto it = subject_means.find(s.subject);
    if (it == subject_means.end()) continue;
    s.published_mean = it->second;
    if (std::abs(s.mean - it->second) > 0.005) {
      subject_differences.push_back(
          {{"subject", s.subject}, {"recomputed", s.mean}, {"published", it->second}, {"n", s.n}});
    }
  }
  if (!subject_means.empty()) audit["subject_mean_differences"] = subject_differences;
  return audit;
}

}  // namespace

SurveyReport AnalyzeSurvey(const SurveyInputs& in, const SurveyOptions& o) {
  std::string why;
  if (!o.IsValid(&why, /*need_paths=*/false)) throw InputError(why);
  // In-memory inputs are checked as files are: a ragged table is refused, not read past.
  const VoteTable& v = in.votes;
  if (v.votes.size() != v.subjects.size())
    throw InputError("survey: " + std::to_string(v.votes.size()) + " rows of votes for " +
                     std::to_string(v.subjects.size()) + " subjects");
  for (size_t i = 0; i < v.votes.size(); ++i)
    if (v.votes[i].size() != v.questions.size())
      throw InputError("survey: subject '" + v.subjects[i] + "' has " +
                       std::to_string(v.votes[i].size()) + " votes for " +
                       std::to_string(v.questions.size()) + " questions");
  if (!in.questions.empty() && in.questions.size() != v.questions.size())
    throw InputError("survey: " + std::to_string(in.questions.size()) +
                     " question descriptions for " + std::to_string(v.questions.size()) +
                     " questions (give one per question, or none)");
  std::vector<QuestionInfo> questions = in.questions;
  if (questions.empty())  // numbers only: no expected levels
    for (int q : v.questions) questions.emplace_back().question = q;
  SurveyReport report;
  report.options = o;
  report.votes = in.votes;
  report.rules_csv = in.rules.ToCsv();
  for (const char* code : {"x", "x-", "xx", "n"}) report.counts[code] = 0;
  AnalyzeQuestions(o, questions, in.rules, &report);
  AnalyzeSubjects(o, &report);
  AnalyzeReliability(&report);
  if (!in.published.empty())
    report.audit = AuditPublished(o, in.published, in.published_subject_means, in.rules, &report);
  return report;
}

SurveyReport AnalyzeSurvey(const SurveyOptions& given) {
  std::string why;
  if (!given.IsValid(&why)) throw InputError(why);
  SurveyInputs in;
  const std::map<int, QuestionInfo> table = given.questions_path.empty()
                                                ? std::map<int, QuestionInfo>{}
                                                : LoadQuestionTable(given.questions_path);
  // What the study knows and the command line did not say: its scale (and the thresholds at
  // the same fractions of it) and its control.
  SurveyOptions o = given;
  for (const auto& [number, q] : table) {
    if (q.scale && o.read.scale_assumed) {
      o.read.scale = *q.scale, o.read.scale_assumed = false;
      if (!o.thresholds_given) std::tie(o.low, o.high) = DefaultThresholds(*q.scale);
    }
    if (q.repeats && !o.control_given) o.control_pair = std::pair{q.repeats, number};
  }
  VoteReadOptions read = o.read;
  for (const auto& [q, info] : table) read.question_texts[q] = info.text;
  in.votes = LoadVotes(o.votes_path, read);
  in.questions = QuestionsFor(table, o.questions_path, in.votes);
  in.rules = o.rules_path.empty() ? RuleTable::Default() : RuleTable::Load(o.rules_path);
  if (!o.published_path.empty()) {
    in.published = LoadPublished(o.published_path);
    if (!o.published_subjects_path.empty())
      in.published_subject_means = LoadPublishedSubjectMeans(o.published_subjects_path);
  }
  return AnalyzeSurvey(in, o);
}

}  // namespace campelo
