// `campelo calibrate fit`: everything the scan and the person's annotations allow, turned into
// a complete style file (the contract with render/): lines always, the light with guides, tones
// with regions (else estimated from the scan's tone distribution).
#pragma once

#include <campelo/style.h>

#include <nlohmann/json.hpp>
#include <optional>
#include <string>

#include "calibrate/light_fit.h"
#include "calibrate/line_calibration.h"
#include "calibrate/media_calibration.h"
#include "calibrate/tone_calibration.h"

namespace campelo {

struct StyleFitOptions {
  std::string scan_path;
  std::string mask_path, guides_path, regions_path;  // each optional
  std::string base_preset = "campelo";
  LineCalibrationOptions lines;
  LightFitOptions light;
};

// What a fit reads, in memory: the scan and whatever a person annotated on it.
struct StyleFitInputs {
  cv::Mat line_mask;                // CV_8UC1 of the scan's size, 255 = line; empty: extracted
  std::optional<GuideSet> guides;   // light guides; none: the base preset's light
  std::vector<ToneRegion> regions;  // tone regions; none: estimated from the scan
  std::string base_preset = "campelo";
  LineCalibrationOptions lines;
  LightFitOptions light;
};

struct StyleFitResult {
  Scan scan;  // kept for the report, which draws the guides over it
  Style style;
  LineCalibration lines;
  std::optional<GuideSet> guides;
  std::optional<LightFit> light;
  ToneCalibration tones;
  MediaCalibration media;  // fills the wash, paper-texture and heightening keys
  // What the fit left as the base preset has it: every other style key, and a note for each
  // measurement it could not make ("light not fitted: no guides; kept light.direction …").
  std::vector<std::string> kept_at_preset;
  std::vector<std::string> notes;
  nlohmann::json ToJson() const;
};

// The library's entry point: everything the inputs allow, fitted in memory. Throws InputError
// for unusable input (too few guides, a mask of the wrong size).
StyleFitResult FitStyle(const Scan& scan, const StyleFitInputs& inputs);
// The same from files (options' paths). Nothing is written by this function.
StyleFitResult FitStyle(const StyleFitOptions& options);
// Writes the report folder (CSV, plots, summary, result.json, and a preview of the built-in
// scene rendered in memory in the fitted style).
void WriteStyleFitReport(const StyleFitResult& result, const StyleFitOptions& options,
                         const std::string& dir);

}  // namespace campelo
