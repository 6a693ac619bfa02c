// `campelo export notebook DIR -o OUT.ipynb`: a report folder (survey report, calibrate and
// evaluate --report) as a Jupyter notebook (nbformat 4) a person can open, read and
// re-run: Markdown on what was analysed and found and how to read it; Python code cells (pandas,
// matplotlib) that load the folder's CSVs and redraw every figure, their outputs pre-filled.
#pragma once

#include <nlohmann/json.hpp>
#include <string>

namespace campelo {

enum class ReportKind { kSurvey, kCalibration, kEvaluation };

// Recognises a report folder by its files; throws InputError naming the folder and what is
// missing when it is none of the three or is incomplete.
ReportKind DetectReportKind(const std::string& dir);

// notebook_dir: where the notebook will live (its code loads the CSVs relative to it);
// figures_dir: where, relative to it, the re-run notebook saves its figures (its own folder:
// ExportNotebook uses "NAME_figures/" beside NAME.ipynb).
nlohmann::json BuildNotebook(const std::string& dir, const std::string& notebook_dir,
                             const std::string& figures_dir);

// Builds and writes the notebook atomically.
void ExportNotebook(const std::string& dir, const std::string& out_path);

}  // namespace campelo
