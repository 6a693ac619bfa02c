#include <map>
#include <sstream>

#include "core/format.h"
#include "core/json_reader.h"
#include "notebooks_export/report_notebooks.h"

namespace campelo::notebook {
namespace {

// A report number to the precision it carries: `digits` decimals, "n/a" when absent or null.
std::string Figure(const nlohmann::json& value, int digits) {
  return value.is_number() ? FormatFixed(value.get<double>(), digits) : std::string("n/a");
}

// A p value as a report prints one: four decimals, "< 0.0001" below that.
std::string PValue(const nlohmann::json& value) {
  if (!value.is_number()) return "n/a";
  const double p = value.get<double>();
  return p < 1e-4 ? std::string("< 0.0001") : FormatFixed(p, 4);
}

}  // namespace

void BuildSurveyNotebook(Builder* nb, const std::string& setup, const std::string& provenance) {
  const std::string path = nb->Path("report.json");
  const nlohmann::json root = ReadJsonFile(path);
  // The report's own output: only the keys the notebook uses are checked (types and presence).
  JsonReader report(root, path);
  JsonReader thresholds = report.Object("thresholds");
  const double low = thresholds.Number("low", -1000, 1000),
               high = thresholds.Number("high", -1000, 1000);
  // The vote scale (reports before it was configurable were 0..10).
  double scale_lo = 0, scale_hi = 10;
  if (report.Has("scale")) {
    const std::vector<double> scale = report.Numbers("scale", 2);
    scale_lo = scale[0], scale_hi = scale[1];
  }
  const std::map<std::string, std::string> scale_values = {{"SCALE_LO", ShortestDecimal(scale_lo)},
                                                           {"SCALE_HI", ShortestDecimal(scale_hi)}};
  // The paper's own data only when the report audited the paper's published tables.
  const bool audited = root.contains("audit") && root.at("audit").is_object();
  nb->Markdown(std::string("# Questionnaire analysis (paper §4)\n\n") +
               (audited ? "The votes of the paper's Table 3" : "The votes of this study") +
               " (scale " + ShortestDecimal(scale_lo) + ".." + ShortestDecimal(scale_hi) +
               ") analysed by `campelo survey report`: per question (as the paper's Table 4), "
               "per subject (Table 5), against expectations (Table 6) and reliability" +
               (audited ? ", and an audit of the published tables." : "."));
  nb->Markdown(provenance);
  nb->Code(setup);
  nb->Markdown(
      "## Per question (Tables 4 and 6)\n\n`mean` and `sd` over the subjects who answered, a 95% "
      "t interval (`ci95_low`, `ci95_high`) and a seeded bootstrap interval, the class (H above "
      "the upper threshold, L below the lower, M otherwise), `undetermined` when the interval "
      "straddles a threshold, the expected class and the code (x reached, x- below, xx exceeded, "
      "n not reached).");
  nb->Table("questions = pd.read_csv(REPORT + 'questions.csv')\nquestions", "questions.csv");
  nb->Markdown(
      "The means with their intervals against the class thresholds (dashed). A point whose bar "
      "crosses a dashed line is undetermined.");
  std::map<std::string, std::string> means_values = scale_values;
  means_values["LOW"] = ShortestDecimal(low), means_values["HIGH"] = ShortestDecimal(high);
  nb->Figure(Snippet("survey_question_means", means_values), "question_means.png");
  nb->Markdown(
      "## Per subject (Table 5)\n\n`agreement` is the correlation with the other subjects' mean; "
      "the flags mark straight-lining, outliers and inconsistent answers on the control pair.");
  nb->Table("subjects = pd.read_csv(REPORT + 'subjects.csv')\nsubjects", "subjects.csv");
  nb->Markdown(
      "The same table recomputed from the votes with campelo's Python module, where the kernel "
      "can import it.");
  nb->Code(Snippet("survey_recompute"));
  nb->Markdown("The votes themselves; blank cells were not answered.");
  nb->Figure(Snippet("survey_votes_heatmap", scale_values), "votes_heatmap.png");

  std::ostringstream found;
  found << "## What was found\n\nCodes: ";
  if (!root.contains("counts") || !root.at("counts").is_object())
    report.Fail("counts", "must be an object");
  const nlohmann::json& counts = root.at("counts");
  std::string listed;
  int coded = 0;
  for (auto it = counts.begin(); it != counts.end(); ++it) {
    listed += (listed.empty() ? "" : ", ") + it.key() + " " + it.value().dump();
    coded += it.value().is_number_integer() ? it.value().get<int>() : 0;
  }
  found << (coded ? listed + "." : std::string("none (no question has an expected level)."));
  if (!root.contains("reliability") || !root.at("reliability").is_object())
    report.Fail("reliability", "must be an object");
  JsonReader rel = report.Object("reliability");
  const nlohmann::json& r = root.at("reliability");
  if (!r.contains("icc") || !r.at("icc").is_object() || !r.contains("friedman") ||
      !r.at("friedman").is_object())
    rel.FailHere("needs \"icc\" and \"friedman\" objects");
  auto icc = [&](const char* kind) {
    const nlohmann::json& v = r.at("icc").value(kind, nlohmann::json());
    return Figure(v.is_object() ? v.value("icc", nlohmann::json()) : v, 3);
  };
  found << "\n\nReliability over the " << r.value("complete_subjects", nlohmann::json())
        << " subjects who answered every question: Cronbach's alpha "
        << Figure(r.value("cronbach_alpha", nlohmann::json()), 3) << "; ICC1 " << icc("ICC1")
        << ", ICC3k " << icc("ICC3k") << "; Friedman chi-squared "
        << Figure(r.at("friedman").value("statistic", nlohmann::json()), 2) << " (p "
        << PValue(r.at("friedman").value("p", nlohmann::json())) << ").\n";
  if (audited) {
    const nlohmann::json& a = root.at("audit");
    auto size = [&](const char* key) { return a.contains(key) ? a.at(key).size() : 0; };
    found << "\nAudit: Table 6's classification recomputed from the published averages agrees "
             "for "
          << a.value("published_class_reproduced", nlohmann::json()) << " of "
          << a.value("published_questions", nlohmann::json()) << " questions; "
          << size("mean_differences") << " recomputed means differ from Table 4; "
          << size("code_departures_from_rule") << " published codes depart from the rule; "
          << size("expected_row_disagreements")
          << " entries of Table 6's expected row disagree with Tables 1–2.\n";
  }
  nb->Markdown(found.str());
  nb->Text(Snippet("survey_audit"), audited ? root.at("audit").dump(1).substr(0, 3000) : "{}");
}

}  // namespace campelo::notebook
