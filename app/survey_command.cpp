// `campelo survey report VOTES.csv --questions Q.csv [...]`.
#include <cmath>
#include <iostream>
#include <memory>

#include "app/commands.h"
#include "core/error.h"
#include "core/file_util.h"
#include "core/limits.h"
#include "core/parse.h"
#include "core/provenance.h"
#include "survey/survey_report.h"

namespace campelo::cli {

Action AddSurveyCommand(CLI::App& app, CommandLine command_line) {
  struct Flags {
    SurveyOptions options;
    std::string thresholds = "4.5,6", format = "md", out_dir, control = "5,11";
  };
  auto f = std::make_shared<Flags>();
  CLI::App* survey = app.add_subcommand("survey", "Questionnaire analysis (paper §4)");
  survey->require_subcommand(1);
  CLI::App* sub =
      survey->add_subcommand("report", "Tables 4–6 recomputed, intervals, reliability, audit");
  sub->add_option("VOTES", f->options.votes_path, "votes CSV: subject,q1..qN; blank = not answered")
      ->required();
  sub->add_option("--questions", f->options.questions_path, "questions CSV (question,...,expected)")
      ->required();
  sub->add_option("--published", f->options.published_path,
                  "the paper's Tables 4 and 6 (CSV), for the audit");
  sub->add_option("--published-subjects", f->options.published_subjects_path,
                  "the paper's Table 5 (CSV)");
  sub->add_option("--rules", f->options.rules_path, "rule table CSV: expected,class,code");
  sub->add_option("--thresholds", f->thresholds, "LOW,HIGH class thresholds")
      ->capture_default_str();
  sub->add_option("--control", f->control, "control question pair A,B")->capture_default_str();
  sub->add_option("--bootstrap", f->options.bootstrap_resamples, "bootstrap resamples")
      ->check(CLI::Range(0, CurrentLimits().max_bootstrap))
      ->capture_default_str();
  sub->add_option("--seed", f->options.seed, "bootstrap seed")->capture_default_str();
  sub->add_option("--format", f->format, "stdout format")
      ->check(CLI::IsMember({"md", "csv", "json", "latex"}))
      ->capture_default_str();
  sub->add_option("--out", f->out_dir,
                  "folder for every table (CSV, Markdown), the JSON and the plots");
  return [f, command_line]() {
    SurveyOptions o = f->options;
    const std::vector<double> thresholds = ParseNumberList("--thresholds", f->thresholds, 2);
    o.low = thresholds[0], o.high = thresholds[1];
    const std::vector<double> control = ParseNumberList("--control", f->control, 2);
    for (double q : control)
      if (q != std::floor(q) || q < 1 || q > 100000)
        throw InputError("--control: '" + f->control + "' is not two question numbers A,B");
    o.control_pair = {int(control[0]), int(control[1])};
    if (!f->out_dir.empty()) CheckOutputDir(f->out_dir);
    const SurveyReport report = AnalyzeSurvey(o);
    if (!f->out_dir.empty()) {
      WriteSurveyReportDir(report, f->out_dir);
      WriteProvenance(f->out_dir, *command_line,
                      {o.votes_path, o.questions_path, o.published_path, o.published_subjects_path,
                       o.rules_path});
    }
    if (f->format == "json")
      std::cout << ReportToJson(report).dump(2) << "\n";
    else if (f->format == "csv")
      std::cout << QuestionsCsv(report);
    else if (f->format == "latex")
      std::cout << ReportToLatex(report);
    else
      std::cout << ReportToMarkdown(report);
    return 0;
  };
}

}  // namespace campelo::cli
