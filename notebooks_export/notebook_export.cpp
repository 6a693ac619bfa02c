#include "notebooks_export/notebook_export.h"

#include <filesystem>
#include <sstream>

#include "core/error.h"
#include "core/file_util.h"
#include "core/json_reader.h"
#include "notebooks_export/report_notebooks.h"

namespace campelo {
namespace {

namespace fs = std::filesystem;
using nlohmann::json;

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
  const std::string path = (dir / "provenance.json").string();
  const json root = ReadJsonFile(path);
  JsonReader p(root, path);
  std::string version = "?", command;
  p.Read("campelo_version", &version);
  p.Read("command_line", &command);
  md << "- campelo " << version << "\n- command: `" << command << "`\n- inputs:\n";
  for (JsonReader& input : p.Objects("inputs", /*required=*/true))
    md << "  - `" << input.String("path") << "` (SHA-256 `" << input.String("sha256") << "`)\n";
  return md.str();
}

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
  throw FileError(dir_path,
                  "is not a campelo report folder (survey report --report, calibrate --report or "
                  "evaluate --report)");
}

json BuildNotebook(const std::string& dir_path, const std::string& notebook_dir,
                   const std::string& figures_dir) {
  const fs::path dir(dir_path);
  const ReportKind kind = DetectReportKind(dir_path);
  std::string relative =
      fs::relative(fs::absolute(dir), fs::absolute(notebook_dir)).generic_string();
  if (relative.empty()) relative = ".";
  const std::string setup = notebook::Snippet(
      "setup",
      {{"REPORT", json(relative + "/").dump()}, {"FIGURES", json(figures_dir + "/").dump()}});
  const std::string provenance = ProvenanceMarkdown(dir);
  notebook::Builder nb(dir);
  switch (kind) {
    case ReportKind::kSurvey:
      notebook::BuildSurveyNotebook(&nb, setup, provenance);
      break;
    case ReportKind::kCalibration:
      notebook::BuildCalibrationNotebook(&nb, setup, provenance);
      break;
    case ReportKind::kEvaluation:
      notebook::BuildEvaluationNotebook(&nb, setup, provenance);
      break;
  }
  return nb.Document();
}

void ExportNotebook(const std::string& dir, const std::string& out_path) {
  if (LowerExtension(out_path) != ".ipynb")
    throw FileError(out_path, "the notebook must be a .ipynb file");
  const fs::path out(out_path);
  const std::string notebook_dir = out.has_parent_path() ? out.parent_path().string() : ".";
  const json notebook = BuildNotebook(dir, notebook_dir, out.stem().string() + "_figures");
  WriteTextAtomically(out_path, notebook.dump(1) + "\n");
}

}  // namespace campelo
