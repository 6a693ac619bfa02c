#include "notebooks_export/notebook_export.h"

#include <filesystem>
#include <sstream>

#include "render/csv.h"
#include "render/error.h"
#include "render/file_util.h"

namespace campelo {
namespace {

namespace fs = std::filesystem;
using nlohmann::json;

std::string Base64(const std::string& bytes) {
  static const char* kTable = "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";
  std::string out;
  size_t i = 0;
  for (; i + 2 < bytes.size(); i += 3) {
    const uint32_t v =
        (uint8_t(bytes[i]) << 16) | (uint8_t(bytes[i + 1]) << 8) | uint8_t(bytes[i + 2]);
    out += kTable[v >> 18], out += kTable[(v >> 12) & 63], out += kTable[(v >> 6) & 63],
        out += kTable[v & 63];
  }
  if (i + 1 == bytes.size()) {
    const uint32_t v = uint8_t(bytes[i]) << 16;
    out += kTable[v >> 18], out += kTable[(v >> 12) & 63], out += "==";
  } else if (i + 2 == bytes.size()) {
    const uint32_t v = (uint8_t(bytes[i]) << 16) | (uint8_t(bytes[i + 1]) << 8);
    out += kTable[v >> 18], out += kTable[(v >> 12) & 63], out += kTable[(v >> 6) & 63], out += '=';
  }
  return out;
}

// nbformat stores sources as lists of lines, each but the last ending in "\n".
json Lines(const std::string& text) {
  json lines = json::array();
  std::istringstream in(text);
  std::string line;
  std::vector<std::string> all;
  while (std::getline(in, line)) all.push_back(line);
  for (size_t i = 0; i < all.size(); ++i)
    lines.push_back(all[i] + (i + 1 < all.size() ? "\n" : ""));
  return lines;
}

json Markdown(const std::string& text) {
  return json{{"cell_type", "markdown"}, {"metadata", json::object()}, {"source", Lines(text)}};
}

json Code(const std::string& source, const json& outputs, int count) {
  return json{{"cell_type", "code"},
              {"execution_count", count},
              {"metadata", json::object()},
              {"outputs", outputs},
              {"source", Lines(source)}};
}

std::string HtmlEscape(const std::string& s) {
  std::string out;
  for (char c : s)
    out += c == '<' ? "&lt;" : c == '>' ? "&gt;" : c == '&' ? "&amp;" : std::string(1, c);
  return out;
}

// A CSV as a pre-filled pandas-like result: plain text and an HTML table.
json TableOutput(const std::string& csv_path, int count, size_t max_rows = 40) {
  const CsvTable t = ReadCsv(csv_path);
  std::ostringstream text, html;
  html << "<table border=\"1\" class=\"dataframe\"><thead><tr>";
  for (const std::string& h : t.header)
    html << "<th>" << HtmlEscape(h) << "</th>", text << h << "  ";
  html << "</tr></thead><tbody>";
  text << "\n";
  for (size_t r = 0; r < t.rows.size() && r < max_rows; ++r) {
    html << "<tr>";
    for (const std::string& v : t.rows[r])
      html << "<td>" << HtmlEscape(v) << "</td>", text << v << "  ";
    html << "</tr>";
    text << "\n";
  }
  if (t.rows.size() > max_rows) text << "... (" << t.rows.size() << " rows)\n";
  html << "</tbody></table>";
  return json::array(
      {{{"output_type", "execute_result"},
        {"execution_count", count},
        {"metadata", json::object()},
        {"data", {{"text/plain", Lines(text.str())}, {"text/html", Lines(html.str())}}}}});
}

// A code cell that loads a CSV and shows it, with the table pre-filled as its output.
json TableCell(const std::string& source, const std::string& csv_path, int* count) {
  const int n = (*count)++;
  return Code(source, TableOutput(csv_path, n), n);
}

json ImageOutput(const std::string& png_path) {
  return json::array({{{"output_type", "display_data"},
                       {"metadata", json::object()},
                       {"data",
                        {{"image/png", Base64(ReadWholeFile(png_path))},
                         {"text/plain", json::array({"<Figure>"})}}}}});
}

json TextOutput(const std::string& text) {
  return json::array({{{"output_type", "stream"}, {"name", "stdout"}, {"text", Lines(text)}}});
}

bool Has(const fs::path& dir, const char* name) { return fs::exists(dir / name); }

void Require(const fs::path& dir, const std::vector<const char*>& names, const char* kind) {
  for (const char* n : names) {
    if (!Has(dir, n))
      throw FileError(dir.string(), std::string("looks like a ") + kind + " report but has no " +
                                        n + " (incomplete)");
  }
}

std::string ProvenanceMarkdown(const fs::path& dir) {
  std::ostringstream md;
  md << "## What was analysed\n\n";
  if (!Has(dir, "provenance.json")) return md.str() + "(no provenance.json in the report folder)\n";
  const json p = json::parse(ReadWholeFile((dir / "provenance.json").string()));
  md << "- campelo " << p.value("campelo_version", "?") << "\n- command: `"
     << p.value("command_line", "") << "`\n- inputs:\n";
  for (const json& f : p["inputs"])
    md << "  - `" << f["path"].get<std::string>() << "` (SHA-256 `"
       << f["sha256"].get<std::string>() << "`)\n";
  return md.str();
}

const char* kSetup =
    "import json\nimport pandas as pd\nimport matplotlib\nmatplotlib.use('Agg')\nimport "
    "matplotlib.pyplot as plt\n"
    "from IPython.display import Image, display\nREPORT = {REPORT}";

}  // namespace

ReportKind DetectReportKind(const std::string& dir_path) {
  const fs::path dir(dir_path);
  if (!fs::is_directory(dir)) throw FileError(dir_path, "is not a folder");
  if (Has(dir, "report.json") && Has(dir, "questions.csv")) {
    Require(dir,
            {"subjects.csv", "votes.csv", "question_means.png", "votes_heatmap.png", "report.md"},
            "survey");
    return ReportKind::kSurvey;
  }
  if (Has(dir, "results.json") && Has(dir, "scores.csv")) {
    Require(dir, {"contact_sheet.png", "scores.md"}, "evaluation");
    return ReportKind::kEvaluation;
  }
  if (Has(dir, "result.json") && Has(dir, "summary.md")) return ReportKind::kCalibration;
  throw FileError(
      dir_path,
      "is not a campelo report folder (survey report --out, calibrate --report or evaluate --out)");
}

json BuildNotebook(const std::string& dir_path, const std::string& notebook_dir) {
  const fs::path dir(dir_path);
  const ReportKind kind = DetectReportKind(dir_path);
  std::string relative =
      fs::relative(fs::absolute(dir), fs::absolute(notebook_dir)).generic_string();
  if (relative.empty()) relative = ".";
  std::string setup = kSetup;
  setup.replace(setup.find("{REPORT}"), 8, json(relative + "/").dump());
  json cells = json::array();
  int count = 1;
  auto path = [&](const char* name) { return (dir / name).string(); };
  if (kind == ReportKind::kSurvey) {
    const json report = json::parse(ReadWholeFile(path("report.json")));
    cells.push_back(Markdown(
        "# Questionnaire analysis (paper §4)\n\nThe votes of the paper's Table 3 analysed by "
        "`campelo survey report`: per question (Table 4), per subject (Table 5), against "
        "expectations (Table 6), reliability, and an audit of the published tables."));
    cells.push_back(Markdown(ProvenanceMarkdown(dir)));
    cells.push_back(Code(setup, json::array(), count++));
    cells.push_back(
        Markdown("## Per question (Tables 4 and 6)\n\n`mean` and `sd` over the subjects who "
                 "answered, a 95% t "
                 "interval (`ci95_low`, `ci95_high`) and a seeded bootstrap interval, the class (H "
                 "above the "
                 "upper threshold, L below the lower, M otherwise), `undetermined` when the "
                 "interval straddles "
                 "a threshold, the expected class and the code (x reached, x- below, xx exceeded, "
                 "n not reached)."));
    cells.push_back(TableCell("questions = pd.read_csv(REPORT + 'questions.csv')\nquestions",
                              path("questions.csv"), &count));
    cells.push_back(Markdown(
        "The means with their intervals against the class thresholds (dashed). A point whose bar "
        "crosses a dashed line is undetermined."));
    cells.push_back(Code(
        "lo, hi = " + std::to_string(report["thresholds"]["low"].get<double>()) + ", " +
            std::to_string(report["thresholds"]["high"].get<double>()) +
            "\nfig, ax = plt.subplots(figsize=(11, 4))\n"
            "ax.errorbar(questions['question'], questions['mean'], yerr=[questions['mean'] - "
            "questions['ci95_low'], "
            "questions['ci95_high'] - questions['mean']], fmt='o', capsize=3)\n"
            "ax.axhline(hi, ls='--', color='tab:blue'); ax.axhline(lo, ls='--', color='tab:red')\n"
            "ax.set_xlabel('question'); ax.set_ylabel('mean vote'); ax.set_ylim(0, 10)\n"
            "fig.savefig('figure_question_means.png', dpi=100); "
            "display(Image('figure_question_means.png'))",
        ImageOutput(path("question_means.png")), count++));
    cells.push_back(
        Markdown("## Per subject (Table 5)\n\n`agreement` is the correlation with the other "
                 "subjects' mean; the "
                 "flags mark straight-lining, outliers and inconsistent answers on the control "
                 "pair (Q5 vs Q11)."));
    cells.push_back(TableCell("subjects = pd.read_csv(REPORT + 'subjects.csv')\nsubjects",
                              path("subjects.csv"), &count));
    cells.push_back(Markdown("The votes themselves (Table 3); blank cells were not answered."));
    cells.push_back(Code(
        "votes = pd.read_csv(REPORT + 'votes.csv', index_col='subject')\n"
        "fig, ax = plt.subplots(figsize=(11, 6))\nim = ax.imshow(votes.values, cmap='BrBG', "
        "vmin=0, vmax=10, aspect='auto')\n"
        "ax.set_xticks(range(votes.shape[1])); ax.set_xticklabels([c[1:] for c in votes.columns])\n"
        "ax.set_yticks(range(votes.shape[0])); ax.set_yticklabels(votes.index)\nfig.colorbar(im)\n"
        "fig.savefig('figure_votes_heatmap.png', dpi=100); "
        "display(Image('figure_votes_heatmap.png'))",
        ImageOutput(path("votes_heatmap.png")), count++));
    std::ostringstream found;
    const json& rel = report["reliability"];
    found << "## What was found\n\nCodes: ";
    for (auto it = report["counts"].begin(); it != report["counts"].end(); ++it)
      found << it.key() << " " << it.value() << ", ";
    found << "\n\nReliability over the " << rel["complete_subjects"]
          << " subjects who answered every question: Cronbach's alpha " << rel["cronbach_alpha"]
          << "; ICC1 " << rel["icc"]["ICC1"] << ", ICC3k " << rel["icc"]["ICC3k"]
          << "; Friedman chi-squared " << rel["friedman"]["statistic"] << " (p "
          << rel["friedman"]["p"] << ").\n";
    if (report.contains("audit")) {
      const json& a = report["audit"];
      found
          << "\nAudit: Table 6's classification recomputed from the published averages agrees for "
          << a["published_class_reproduced"] << " of " << a["published_questions"] << " questions; "
          << a["mean_differences"].size() << " recomputed means differ from Table 4; "
          << a["code_departures_from_rule"].size() << " published codes depart from the rule; "
          << a["expected_row_disagreements"].size()
          << " entries of Table 6's expected row disagree with Tables 1–2.\n";
    }
    cells.push_back(Markdown(found.str()));
    cells.push_back(
        Code("report = json.load(open(REPORT + "
             "'report.json'))\nprint(json.dumps(report.get('audit', {}), indent=1)[:3000])",
             TextOutput(report.contains("audit") ? report["audit"].dump(1).substr(0, 3000) : "{}"),
             count++));
  } else if (kind == ReportKind::kCalibration) {
    const json result = json::parse(ReadWholeFile(path("result.json")));
    cells.push_back(
        Markdown("# Style calibration (paper §3.3.1, §3.4.1, §3.5.1)\n\nWhat `campelo calibrate` "
                 "fitted from the "
                 "drawing: line tones and widths, the light from guide lines, the tones of paper, "
                 "shadow and light."));
    cells.push_back(Markdown(ProvenanceMarkdown(dir)));
    cells.push_back(Code(setup, json::array(), count++));
    cells.push_back(
        Code("result = json.load(open(REPORT + 'result.json'))\nprint(json.dumps({k: v for k, v in "
             "result.items() if k != 'style'}, indent=1))",
             TextOutput([&] {
               json r = result;
               r.erase("style");
               return r.dump(1);
             }()),
             count++));
    if (Has(dir, "line_histogram.csv")) {
      cells.push_back(
          Markdown("## Lines\n\nThe brightness histogram of the line pixels (the paper's Fig. 9): "
                   "stroke cores dark, "
                   "the anti-aliased fringe grey (left out of the fit); dashed, the fitted range "
                   "(p5–p95 of the cores)."));
      const json& l = result.contains("lines") ? result["lines"] : result;
      cells.push_back(
          Code("h = pd.read_csv(REPORT + 'line_histogram.csv')\nfig, ax = plt.subplots(figsize=(8, "
               "3.5))\n"
               "ax.bar(h['bin_low'], h['core'], width=0.02, align='edge', color='#5a4030', "
               "label='cores')\n"
               "ax.bar(h['bin_low'], h['fringe'], width=0.02, align='edge', bottom=h['core'], "
               "color='#bbbbbb', label='fringe')\n"
               "for v in (" +
                   std::to_string(l.value("brightness_low", 0.0)) + ", " +
                   std::to_string(l.value("brightness_high", 1.0)) +
                   "):\n    ax.axvline(v, ls='--')\nax.set_xlabel('brightness'); ax.legend()\n"
                   "fig.savefig('figure_line_histogram.png', dpi=100); "
                   "display(Image('figure_line_histogram.png'))",
               ImageOutput(path("line_histogram.png")), count++));
      cells.push_back(Code(
          "w = pd.read_csv(REPORT + 'line_widths.csv')\nw['width_px'].describe()",
          TextOutput("stroke widths along the skeleton, pixels (see line_widths.csv)"), count++));
    }
    if (Has(dir, "guides.csv")) {
      cells.push_back(
          Markdown("## Light\n\nEach guide from its shadow point to the object point, coloured by "
                   "its residual from "
                   "the fitted direction (outliers in magenta)."));
      cells.push_back(
          Code("g = pd.read_csv(REPORT + 'guides.csv')\nfig, ax = plt.subplots(figsize=(5, 6))\n"
               "for _, r in g.iterrows():\n    c = 'magenta' if str(r['outlier']).lower() == "
               "'true' else plt.cm.RdYlGn_r(min(abs(r['residual_deg']) / 4, 1))\n"
               "    ax.annotate('', xy=(r['object_x'], r['object_y']), xytext=(r['shadow_x'], "
               "r['shadow_y']), arrowprops=dict(color=c, width=1.5, headwidth=7, headlength=7))\n"
               "ax.set_xlim(g[['shadow_x', 'object_x']].values.min() - 50, g[['shadow_x', "
               "'object_x']].values.max() + 50)\n"
               "ax.set_ylim(g[['shadow_y', 'object_y']].values.max() + 50, g[['shadow_y', "
               "'object_y']].values.min() - 50)\n"
               "ax.set_aspect('equal'); fig.savefig('figure_guides.png', dpi=100); "
               "display(Image('figure_guides.png'))",
               ImageOutput(path("guides.png")), count++));
      cells.push_back(TableCell("g", path("guides.csv"), &count));
    }
    if (Has(dir, "tones.csv")) {
      cells.push_back(
          Markdown("## Tones\n\nPaper colour, darkest tone, lit range and highlights, and the "
                   "shading parameters "
                   "they map to."));
      cells.push_back(TableCell("pd.read_csv(REPORT + 'tones.csv')", path("tones.csv"), &count));
    }
    if (Has(dir, "preview.png")) {
      cells.push_back(Markdown(
          "## Preview\n\nThe built-in scene rendered in the fitted style (`style.json`)."));
      cells.push_back(Code("display(Image(REPORT + 'preview.png'))",
                           ImageOutput(path("preview.png")), count++));
    }
  } else {
    cells.push_back(
        Markdown("# Renders scored against drawings (paper §3.2, §3.6)\n\nCrops of the same "
                 "topology compared "
                 "characteristic by characteristic by `campelo evaluate`; 10 = indistinguishable "
                 "by these measures."));
    cells.push_back(Markdown(ProvenanceMarkdown(dir)));
    cells.push_back(Code(setup, json::array(), count++));
    cells.push_back(Markdown(
        "## Scores\n\n`lines_score` and `illumination_score` are 10 × the mean of exp(−d/τ) over "
        "their "
        "distances (the other columns); `overall_score` averages what each pair asked for."));
    cells.push_back(TableCell("scores = pd.read_csv(REPORT + 'scores.csv')\nscores",
                              path("scores.csv"), &count));
    cells.push_back(
        Code("fig, ax = plt.subplots(figsize=(8, 3.5))\nscores.set_index('name')[['lines_score', "
             "'illumination_score', 'overall_score']]"
             ".plot.barh(ax=ax)\nax.set_xlim(0, 10); fig.tight_layout()\n"
             "fig.savefig('figure_scores.png', dpi=100); display(Image('figure_scores.png'))",
             ImageOutput(path("contact_sheet.png")), count++));
    cells.push_back(Markdown(
        "## Contact sheet\n\nEach pair: render crop, drawing crop, their line masks, their tone "
        "histograms relative to paper, the scores (the manner of the paper's Fig. 16)."));
    cells.push_back(Code("display(Image(REPORT + 'contact_sheet.png'))",
                         ImageOutput(path("contact_sheet.png")), count++));
  }
  return json{
      {"nbformat", 4},
      {"nbformat_minor", 4},
      {"metadata",
       {{"kernelspec", {{"name", "python3"}, {"display_name", "Python 3"}, {"language", "python"}}},
        {"language_info", {{"name", "python"}}}}},
      {"cells", cells}};
}

void ExportNotebook(const std::string& dir, const std::string& out_path) {
  if (LowerExtension(out_path) != ".ipynb")
    throw FileError(out_path, "the notebook must be a .ipynb file");
  const fs::path out(out_path);
  const std::string notebook_dir = out.has_parent_path() ? out.parent_path().string() : ".";
  const json notebook = BuildNotebook(dir, notebook_dir);
  WriteTextAtomically(out_path, notebook.dump(1) + "\n");
}

}  // namespace campelo
