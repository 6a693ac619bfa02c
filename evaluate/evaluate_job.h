// `campelo evaluate PAIRS.json`: each pair's render and drawing regions profiled
// (evaluate/style_profile.h) and compared (evaluate/profile_score.h), in the manner of the
// paper's Fig. 16; JSON, CSV and Markdown tables and a contact sheet.
#pragma once

#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "evaluate/profile_score.h"
#include "evaluate/style_profile.h"

namespace campelo {

struct PairSide {
  std::string image;     // path
  ProfileRegion region;  // crop, figure, paper
  std::string mask;      // optional: the figure as a mask image (a render's mask.png)
  int erode_px = 0;      // the mask eroded by this much first
};

struct EvaluationPair {
  std::string name;
  std::string characteristic = "both";  // lines | illumination | texture | both
  PairSide render, drawing;
};

// {"pairs": [{"name", "characteristic", "render": SIDE, "drawing": SIDE}]}, SIDE =
// {"image": path, "rect": [x, y, w, h], "polygon": [[x, y], …], "mask": path, "erode": px,
//  "paper": [x, y, w, h] | luma | "outside"}
// (rect: the crop, else the polygon's or the mask's bounding box with a margin, else the whole
// image; polygon or mask: the figure; paper: a blank patch, its luma, the sheet outside the mask,
// else estimated). Paths are relative to the file's folder.
// Errors name the file and the dotted key.
std::vector<EvaluationPair> LoadPairs(const std::string& path);

struct PairResult {
  EvaluationPair pair;
  StyleProfile render, drawing;
  ProfileComparison comparison;
  double overall_score = 0;  // the score of the pair's characteristic
};

// The library's entry point: a render region against a drawing region, in memory. rgb:
// CV_32FC3 in [0, 1], RGB order. Throws InputError naming `name` for an unusable region.
PairResult Evaluate(const cv::Mat& render_rgb, const ProfileRegion& render,
                    const cv::Mat& drawing_rgb, const ProfileRegion& drawing,
                    const std::string& characteristic = "both", const std::string& name = "pair");

// Every pair of a pairs file: images loaded, regions profiled and compared.
std::vector<PairResult> EvaluatePairs(const std::vector<EvaluationPair>& pairs,
                                      const std::string& source);

nlohmann::json EvaluationToJson(const std::vector<PairResult>& results);
std::string EvaluationToCsv(const std::vector<PairResult>& results);
std::string EvaluationToMarkdown(const std::vector<PairResult>& results);
// results.json, scores.csv, scores.md, contact_sheet.png, atomically each.
void WriteEvaluationDir(const std::vector<PairResult>& results, const std::string& dir);

// `campelo evaluate profile`: one image's region profiled. mask_path (optional): the figure as a
// mask image of the image's size (a render's mask.png), eroded by erode_px first so that the
// anti-aliased rim is left out.
StyleProfile ProfileImage(const std::string& image_path, const ProfileRegion& region,
                          const ProfileOptions& options = {}, const std::string& mask_path = "",
                          int erode_px = 0);
// The profile as a Markdown table (statistic, value, definition).
std::string ProfileToMarkdown(const StyleProfile& profile);
// What the stroke statistics saw, at the profile scale, written atomically as an image: dark
// strokes brown, white strokes blue, the figure light grey, the rest white.
void WriteStrokeMap(const StyleProfile& profile, const std::string& path);

}  // namespace campelo
