// `campelo survey report VOTES.csv --questions Q.csv [...]`.
#include <cmath>
#include <iostream>
#include <memory>
#include <tuple>

#include "app/cli_parse.h"
#include "app/commands.h"
#include "core/error.h"
#include "core/file_util.h"
#include "core/limits.h"
#include "core/parse.h"
#include "core/provenance.h"
#include "survey/choice_analysis.h"
#include "survey/survey_report.h"

namespace campelo::cli {

Action AddSurveyCommand(CLI::App& app, CommandLine command_line) {
  struct Flags {
    SurveyOptions options;
    std::string thresholds = "4.5,6", format = "md", out_dir, output, control = "5,11",
                layout = "auto", scale;
    std::vector<std::string> columns;
  };
  auto f = std::make_shared<Flags>();
  CLI::App* survey = app.add_subcommand("survey", "Questionnaire analysis (paper §4)");
  survey->require_subcommand(1);
  CLI::App* sub =
      survey->add_subcommand("report", "Tables 4–6 recomputed, intervals, reliability, audit");
  sub->add_option("VOTES", f->options.votes_path,
                  "votes CSV: wide (subject,q1..qN, one row per subject; blank = not answered; a "
                  "form export's Timestamp column is ignored) or long (subject,question,vote)")
      ->required();
  sub->add_option("--questions", f->options.questions_path,
                  "questions CSV: question,characteristic,scope,render,drawing,expected,text (all "
                  "but question optional; without it or its expected levels: statistics only)");
  sub->add_option("--layout", f->layout, "votes layout: auto | wide | long")
      ->check(CLI::IsMember({"auto", "wide", "long"}))
      ->capture_default_str();
  sub->add_option("--columns", f->columns,
                  "ROLE=HEADER, repeatable: the column that holds the subject, question or vote "
                  "(long), or question N (qN=HEADER, wide); HEADER may be #K, the K-th column")
      ->expected(1)
      ->multi_option_policy(CLI::MultiOptionPolicy::TakeAll);
  sub->add_option("--scale", f->scale,
                  "the vote scale LO..HI (integers, e.g. 1..7); without it the scale the "
                  "questions file declares (a study's), else the paper's 0..10 only if the votes "
                  "reach 10 (otherwise refused with their range)");
  sub->add_option("--published", f->options.published_path,
                  "the paper's Tables 4 and 6 (CSV), for the audit");
  sub->add_option("--published-subjects", f->options.published_subjects_path,
                  "the paper's Table 5 (CSV)");
  sub->add_option("--rules", f->options.rules_path, "rule table CSV: expected,class,code");
  CLI::Option* thresholds =
      sub->add_option("--thresholds", f->thresholds,
                      "LOW,HIGH class thresholds (default 4.5,6 on 0..10, the same fractions of "
                      "another --scale)");
  CLI::Option* control =
      sub->add_option("--control", f->control,
                      "the control question pair A,B (asked twice), or none; default: the one "
                      "the questions file declares (repeats column), else the paper's 5,11")
          ->capture_default_str();
  sub->add_option("--bootstrap", f->options.bootstrap_resamples, "bootstrap resamples")
      ->check(CLI::Range(0, CurrentLimits().max_bootstrap))
      ->capture_default_str();
  sub->add_option("--seed", f->options.seed, "bootstrap seed")
      ->check(SeedRange(UINT64_MAX))
      ->capture_default_str();
  CLI::Option* format = sub->add_option("--format", f->format, "output format")
                            ->check(CLI::IsMember({"md", "csv", "json", "latex"}))
                            ->capture_default_str();
  sub->add_option("-o,--output", f->output,
                  "write the report to this file instead of printing it (format: --format, else "
                  "the extension: .md .csv .json .tex)");
  AddReportOption(sub, &f->out_dir, "every table (CSV, Markdown), the JSON and the plots");

  struct ChoiceFlags {
    std::string votes, questions, format = "md", output;
  };
  auto c = std::make_shared<ChoiceFlags>();
  CLI::App* choice = survey->add_subcommand(
      "choice",
      "Forced-choice questions: shares with Wilson intervals, binomial tests, and a "
      "Bradley–Terry ranking of the conditions");
  choice->add_option("VOTES", c->votes, "votes CSV: subject,question,choice (a, b or a condition)")
      ->required();
  choice->add_option("--questions", c->questions, "questions CSV: question,condition_a,condition_b")
      ->required();
  CLI::Option* choice_format = choice->add_option("--format", c->format, "output format")
                                   ->check(CLI::IsMember({"md", "json"}))
                                   ->capture_default_str();
  choice->add_option("-o,--output", c->output, "write the result to this file (.md or .json)");

  const Action study = AddStudyCommands(survey);
  return [f, c, command_line, format, thresholds, control, sub, choice, choice_format, study]() {
    if (choice->parsed()) {
      std::string fmt = c->format;
      if (!c->output.empty()) {
        CheckMainOutputFile(c->output);
        if (!choice_format->count() && LowerExtension(c->output) == ".json") fmt = "json";
      }
      const std::vector<ChoiceQuestion> questions = LoadChoiceQuestions(c->questions);
      const ForcedChoiceReport report =
          AnalyzeForcedChoice(questions, LoadChoiceVotes(c->votes, questions));
      const std::string text = fmt == "json" ? ForcedChoiceToJson(report).dump(2) + "\n"
                                             : ForcedChoiceToMarkdown(report);
      PrintOrWrite(c->output, text, fmt);
      return 0;
    }
    if (!sub->parsed()) return study();  // serve or export
    SurveyOptions o = f->options;
    o.read.layout = ParseVoteLayout(f->layout);
    for (const std::string& c : f->columns) o.read.columns.insert(ParseColumnMapping(c));
    if (f->scale.empty()) {
      o.read.scale_assumed = true;
    } else {
      const std::optional<VoteScale> scale = ParseVoteScale(f->scale);
      if (!scale)
        throw InputError("--scale: '" + f->scale + "' is not LO..HI (integers, e.g. 1..7)");
      o.read.scale = *scale;  // LO < HI: SurveyOptions::IsValid
    }
    if (thresholds->count()) {
      const std::vector<double> t = ParseNumberList("--thresholds", f->thresholds, 2);
      o.low = t[0], o.high = t[1];
    } else {
      std::tie(o.low, o.high) = DefaultThresholds(o.read.scale);
      o.thresholds_given = false;
    }
    o.control_given = control->count() > 0;
    if (f->control == "none") {
      o.control_pair.reset();
    } else {
      const std::vector<double> control = ParseNumberList("--control", f->control, 2);
      for (double q : control)
        if (q != std::floor(q) || q < 1 || q > 100000)
          throw InputError("--control: '" + f->control + "' is not two question numbers A,B");
      o.control_pair = std::pair{int(control[0]), int(control[1])};
    }
    if (!f->out_dir.empty())
      CheckOutputDir(f->out_dir), CheckReplaceableReportDir(f->out_dir, "survey report");
    std::string fmt = f->format;
    if (!f->output.empty()) {
      CheckMainOutputFile(f->output);
      const std::string ext = LowerExtension(f->output);
      if (!format->count())
        fmt = ext == ".json" ? "json" : ext == ".csv" ? "csv" : ext == ".tex" ? "latex" : "md";
    }
    const SurveyReport report = AnalyzeSurvey(o);
    if (!f->out_dir.empty()) {
      WriteFolderAtomically(f->out_dir, "survey report", [&](const std::string& dir) {
        WriteSurveyReportDir(report, dir);
        WriteProvenance(dir, "survey report", *command_line,
                        {o.votes_path, o.questions_path, o.published_path,
                         o.published_subjects_path, o.rules_path});
      });
    }
    const std::string text = fmt == "json"    ? ReportToJson(report).dump(2) + "\n"
                             : fmt == "csv"   ? QuestionsCsv(report)
                             : fmt == "latex" ? ReportToLatex(report)
                                              : ReportToMarkdown(report);
    PrintOrWrite(f->output, text, fmt);
    return 0;
  };
}

}  // namespace campelo::cli
