// What `campelo calibrate … --json / --report DIR` writes: JSON results, CSV data, PNG and SVG
// plots, and a Markdown summary of what was fitted and how well.
#pragma once

#include <nlohmann/json.hpp>
#include <optional>
#include <string>

#include "calibrate/guides.h"
#include "calibrate/light_fit.h"
#include "calibrate/line_calibration.h"
#include "calibrate/tone_calibration.h"

namespace campelo {

nlohmann::json LinesToJson(const LineCalibration& lines);
nlohmann::json LightToJson(const LightFit& fit);
nlohmann::json TonesToJson(const ToneCalibration& tones);

// Each writes its CSVs and plots into dir (created if missing) and returns Markdown for the
// summary. scan may be null (the guides are then drawn on a blank canvas).
std::string WriteLinesReport(const std::string& dir, const LineCalibration& lines);
std::string WriteLightReport(const std::string& dir, const GuideSet& guides, const LightFit& fit,
                             const Scan* scan);
std::string WriteTonesReport(const std::string& dir, const ToneCalibration& tones);

// summary.md (title + sections) and result.json.
void WriteCalibrationSummary(const std::string& dir, const std::string& title,
                             const std::string& markdown, const nlohmann::json& result);

}  // namespace campelo
