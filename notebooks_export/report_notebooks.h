// One notebook builder per report kind, each filling a Builder from its report folder:
// questionnaire (survey report --out, paper §4), calibration (calibrate --report, §3.3.1,
// §3.4.1) and evaluation (evaluate --out, §3.2, §3.6). `setup` is the first code cell (imports
// and the folder's path relative to the notebook); `provenance` the "what was analysed" text.
#pragma once

#include <string>

#include "notebooks_export/notebook_cells.h"

namespace campelo::notebook {

void BuildSurveyNotebook(Builder* nb, const std::string& setup, const std::string& provenance);
void BuildCalibrationNotebook(Builder* nb, const std::string& setup, const std::string& provenance);
void BuildEvaluationNotebook(Builder* nb, const std::string& setup, const std::string& provenance);

}  // namespace campelo::notebook
