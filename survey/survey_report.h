// `campelo survey report` (paper §4, Tables 4–6 and beyond): per-question and per-subject
// statistics, classification against expectations, reliability, and an audit of the published
// tables. AnalyzeSurvey is a pure function of its inputs (the bootstrap is seeded).
#pragma once

#include <cstdint>
#include <map>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <vector>

#include "core/plot_canvas.h"
#include "survey/reliability.h"
#include "survey/survey_data.h"

namespace campelo {

struct SurveyOptions {
  std::string votes_path;
  std::string questions_path;           // optional: without it, statistics only (no expected)
  VoteReadOptions read;                 // layout, column mapping, vote scale
  std::string published_path;           // optional: the paper's Tables 4 and 6
  std::string published_subjects_path;  // optional: the paper's Table 5
  std::string rules_path;               // optional: expected,class,code
  // L: mean < low; H: mean > high; M otherwise (Table 6, on the 0..10 scale). For another
  // scale, DefaultThresholds places them at the same fractions of it.
  double low = 4.5, high = 6.0;
  // False: low and high are the defaults, moved to the scale the questions file declares.
  bool thresholds_given = true;
  int bootstrap_resamples = 10000;
  uint64_t seed = 2011;
  // The paper's control questions (one pair asked twice); none: no control pair. A pair whose
  // questions are not in the survey is left out of the report, with a note.
  std::optional<std::pair<int, int>> control_pair = std::pair{5, 11};
  // False: a control the questions file declares (its repeats column, as `study build` writes
  // it) replaces control_pair.
  bool control_given = true;
  // need_paths: the votes file must be named (false for in-memory inputs).
  bool IsValid(std::string* why, bool need_paths = true) const;
};

// The paper's thresholds 4.5 and 6 on 0..10, as the same fractions of another scale.
std::pair<double, double> DefaultThresholds(const VoteScale& scale);

struct QuestionResult {
  int question = 0;
  size_t n = 0;
  double mean = 0, sd = 0, ci95_low = 0, ci95_high = 0, boot_low = 0, boot_high = 0;
  std::string cls;            // H, M or L
  bool undetermined = false;  // the 95% t interval straddles a class boundary
  std::string expected, code;
  std::string characteristic, scope;
  // With --published:
  std::optional<double> published_mean;
  std::string published_class, published_table_class, published_expected, published_code;
};

struct SubjectResult {
  std::string subject;
  size_t n = 0;
  double mean = 0, sd = 0;
  double agreement = 0;          // correlation with the mean of the other subjects
  bool straight_lining = false;  // ≥ 80% of the answers share one value
  bool outlier = false;          // agreement < 0, or mean more than 3.5 robust z from the others
  std::optional<double> control_difference;  // vote(control.first) - vote(control.second)
  bool inconsistent = false;  // |control difference| ≥ 3 on 0..10 (30% of another scale)
  std::optional<double> published_mean;
};

struct ReliabilityResult {
  size_t complete_subjects = 0;
  std::vector<std::string> complete_subject_names;
  double cronbach_alpha = 0;
  std::map<std::string, IccResult> icc;
  FriedmanResult friedman;
  double control_mean_difference = 0, control_t = 0, control_p = 0;
  size_t control_pairs = 0, control_inconsistent = 0;
  std::string control_note;  // non-empty: why there is no control-pair result
};

struct SurveyReport {
  SurveyOptions options;
  std::vector<QuestionResult> questions;
  std::vector<SubjectResult> subjects;
  ReliabilityResult reliability;
  std::map<std::string, int> counts;  // code → number of questions
  nlohmann::json audit;               // only with --published
  std::string rules_csv;
  VoteTable votes;
};

// The votes and tables a report is computed from, in memory.
struct SurveyInputs {
  VoteTable votes;
  std::vector<QuestionInfo> questions;  // one per vote column, in order
  RuleTable rules = RuleTable::Default();
  std::vector<PublishedRow> published;  // optional: the paper's Tables 4 and 6, for the audit
  std::map<std::string, double> published_subject_means;  // optional: Table 5
};

// The library's entry point: a pure function of its inputs (options' paths are not read).
SurveyReport AnalyzeSurvey(const SurveyInputs& inputs, const SurveyOptions& options);
// The same from the files the options name.
SurveyReport AnalyzeSurvey(const SurveyOptions& options);

nlohmann::json ReportToJson(const SurveyReport& report);
std::string ReportToMarkdown(const SurveyReport& report);
std::string ReportToLatex(const SurveyReport& report);
std::string QuestionsCsv(const SurveyReport& report);
std::string SubjectsCsv(const SurveyReport& report);

// Writes every table as CSV and Markdown, the JSON, and the plots (PNG and SVG), atomically
// each, into dir (created if missing).
void WriteSurveyReportDir(const SurveyReport& report, const std::string& dir);
// The report's figures: per-question means with intervals and the class thresholds, and the
// votes as a subjects × questions heatmap with its legend; each sized to its content.
PlotCanvas QuestionMeansPlot(const SurveyReport& report);
PlotCanvas VotesHeatmap(const SurveyReport& report);

std::string Classify(double mean, double low, double high);

}  // namespace campelo
