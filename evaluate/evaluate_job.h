// `campelo evaluate PAIRS.json`: every pair's crops loaded, brought to a common scale and paper,
// compared, scored; JSON, CSV and Markdown tables and a contact sheet in the manner of the
// paper's Fig. 16.
#pragma once

#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "evaluate/crop_features.h"
#include "evaluate/crop_score.h"

namespace campelo {

struct EvaluationPair {
  std::string name;
  std::string characteristic = "both";  // lines | illumination | both
  CropRegion render, drawing;
};

// Paths inside the file are relative to the file's folder. Errors name the file and the key.
std::vector<EvaluationPair> LoadPairs(const std::string& path);

struct PairResult {
  EvaluationPair pair;
  CropComparison comparison;
  double overall_score = 0;
  Crop render_crop, drawing_crop;
  CropFeatures render_features, drawing_features;
};

// The library's entry point: a render crop against a drawing crop, in memory. rgb: CV_32FC3 in
// [0, 1], RGB order; polygons in pixels (empty: the whole image); characteristic: lines,
// illumination or both. Throws InputError naming `name` for an empty or outside crop.
PairResult Evaluate(const cv::Mat& render_rgb, const std::vector<glm::dvec2>& render_polygon,
                    const cv::Mat& drawing_rgb, const std::vector<glm::dvec2>& drawing_polygon,
                    const std::string& characteristic = "both", const std::string& name = "pair");

// Every pair of a pairs file: crops loaded from their images and compared.
std::vector<PairResult> EvaluatePairs(const std::vector<EvaluationPair>& pairs,
                                      const std::string& source);
double OverallScore(const std::string& characteristic, const CropComparison& c);

nlohmann::json EvaluationToJson(const std::vector<PairResult>& results);
std::string EvaluationToCsv(const std::vector<PairResult>& results);
std::string EvaluationToMarkdown(const std::vector<PairResult>& results);
// results.json, scores.csv, scores.md, contact_sheet.png, atomically each.
void WriteEvaluationDir(const std::vector<PairResult>& results, const std::string& dir);

}  // namespace campelo
