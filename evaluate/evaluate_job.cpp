#include "evaluate/evaluate_job.h"

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <opencv2/imgproc.hpp>
#include <sstream>

#include "calibrate/scan_image.h"
#include "core/error.h"
#include "core/file_util.h"
#include "core/format.h"
#include "core/json_reader.h"
#include "core/mat_image.h"

namespace campelo {
namespace {

using nlohmann::json;

std::string F(double v, int digits = 2) { return FormatFixed(v, digits); }

CropRegion ReadRegion(JsonReader r, const std::filesystem::path& base) {
  CropRegion region;
  const std::filesystem::path image(r.String("image"));
  region.image = (image.is_absolute() ? image : base / image).string();
  if (!std::filesystem::exists(region.image)) r.Fail("image", "names no such file " + region.image);
  region.polygon = ReadRectOrPolygon(&r);
  r.Finish();
  return region;
}

}  // namespace

std::vector<EvaluationPair> LoadPairs(const std::string& path) {
  const json root = ReadJsonFile(path);
  JsonReader top(root, path);
  const std::filesystem::path base = std::filesystem::path(path).parent_path();
  std::vector<EvaluationPair> pairs;
  std::vector<JsonReader> entries = top.Objects("pairs", /*required=*/true);
  for (size_t i = 0; i < entries.size(); ++i) {
    JsonReader& p = entries[i];
    EvaluationPair pair;
    pair.name = "pair " + std::to_string(i);
    p.Read("name", &pair.name);
    p.ReadChoice("characteristic", &pair.characteristic, {"lines", "illumination", "both"});
    if (!p.Has("render") || !p.Has("drawing")) p.FailHere("needs \"render\" and \"drawing\"");
    pair.render = ReadRegion(p.Object("render"), base);
    pair.drawing = ReadRegion(p.Object("drawing"), base);
    p.Finish();
    pairs.push_back(pair);
  }
  top.Finish();
  if (pairs.empty()) throw FileError(path, "has no pairs");
  return pairs;
}

double OverallScore(const std::string& characteristic, const CropComparison& c) {
  if (characteristic == "lines") return c.lines_score;
  if (characteristic == "illumination") return c.illumination_score;
  return 0.5 * (c.lines_score + c.illumination_score);
}

namespace {

PairResult Compare(PairResult r) {
  r.render_features = ComputeFeatures(r.render_crop);
  r.drawing_features = ComputeFeatures(r.drawing_crop);
  r.comparison = CompareCrops(r.render_features, r.drawing_features);
  r.overall_score = OverallScore(r.pair.characteristic, r.comparison);
  return r;
}

}  // namespace

PairResult Evaluate(const cv::Mat& render_rgb, const std::vector<glm::dvec2>& render_polygon,
                    const cv::Mat& drawing_rgb, const std::vector<glm::dvec2>& drawing_polygon,
                    const std::string& characteristic, const std::string& name) {
  if (characteristic != "lines" && characteristic != "illumination" && characteristic != "both")
    throw InputError(name + ": characteristic must be lines, illumination or both");
  PairResult r;
  r.pair.name = name;
  r.pair.characteristic = characteristic;
  r.pair.render.polygon = render_polygon;
  r.pair.drawing.polygon = drawing_polygon;
  r.render_crop = MakeCrop(render_rgb, render_polygon, name + " (render)");
  r.drawing_crop = MakeCrop(drawing_rgb, drawing_polygon, name + " (drawing)");
  return Compare(std::move(r));
}

std::vector<PairResult> EvaluatePairs(const std::vector<EvaluationPair>& pairs,
                                      const std::string& source) {
  std::vector<PairResult> results;
  for (const EvaluationPair& pair : pairs) {
    PairResult r;
    r.pair = pair;
    r.render_crop = LoadCrop(pair.render, source + " (" + pair.name + ", render)");
    r.drawing_crop = LoadCrop(pair.drawing, source + " (" + pair.name + ", drawing)");
    results.push_back(Compare(std::move(r)));
  }
  return results;
}

json EvaluationToJson(const std::vector<PairResult>& results) {
  json pairs = json::array();
  for (const PairResult& r : results) {
    pairs.push_back(
        {{"name", r.pair.name},
         {"characteristic", r.pair.characteristic},
         {"render", r.pair.render.image},
         {"drawing", r.pair.drawing.image},
         {"lines_score", r.comparison.lines_score},
         {"illumination_score", r.comparison.illumination_score},
         {"overall_score", r.overall_score},
         {"line_distances", r.comparison.line_distances},
         {"illumination_distances", r.comparison.illumination_distances},
         {"paper", {{"render", r.render_crop.paper}, {"drawing", r.drawing_crop.paper}}}});
  }
  return json{{"pairs", pairs}, {"distance_scales", DistanceScales()}};
}

std::string EvaluationToCsv(const std::vector<PairResult>& results) {
  std::ostringstream csv;
  csv << "name,characteristic,lines_score,illumination_score,overall_score";
  if (!results.empty()) {
    for (const auto& [k, v] : results[0].comparison.line_distances) csv << "," << k;
    for (const auto& [k, v] : results[0].comparison.illumination_distances) csv << "," << k;
  }
  csv << "\n";
  for (const PairResult& r : results) {
    csv << r.pair.name << "," << r.pair.characteristic << "," << F(r.comparison.lines_score, 3)
        << "," << F(r.comparison.illumination_score, 3) << "," << F(r.overall_score, 3);
    for (const auto& [k, v] : r.comparison.line_distances) csv << "," << F(v, 5);
    for (const auto& [k, v] : r.comparison.illumination_distances) csv << "," << F(v, 5);
    csv << "\n";
  }
  return csv.str();
}

std::string EvaluationToMarkdown(const std::vector<PairResult>& results) {
  std::ostringstream md;
  md << "| pair | characteristic | lines | illumination | overall |\n|---|---|---|---|---|\n";
  for (const PairResult& r : results) {
    md << "| " << r.pair.name << " | " << r.pair.characteristic << " | "
       << F(r.comparison.lines_score) << " | " << F(r.comparison.illumination_score) << " | "
       << F(r.overall_score) << " |\n";
  }
  return md.str();
}

namespace {

// One row of the contact sheet: both crops, their tone histograms, their line masks, scores.
cv::Mat ContactRow(const PairResult& r) {
  const int h = 200;
  auto fit = [&](const cv::Mat& rgb) {
    cv::Mat out;
    cv::resize(rgb, out, cv::Size(std::max(8, rgb.cols * h / rgb.rows), h));
    cv::Mat bytes;
    out.convertTo(bytes, CV_8UC3, 255.0);
    cv::cvtColor(bytes, bytes, cv::COLOR_RGB2BGR);
    return bytes;
  };
  auto mask = [&](const cv::Mat& m) {
    cv::Mat out, bgr;
    cv::resize(m, out, cv::Size(std::max(8, m.cols * h / m.rows), h), 0, 0, cv::INTER_NEAREST);
    cv::cvtColor(255 - out, bgr, cv::COLOR_GRAY2BGR);
    return bgr;
  };
  cv::Mat hist(h, 220, CV_8UC3, cv::Scalar(255, 255, 255));
  auto draw = [&](const std::vector<double>& v, cv::Scalar color) {
    double peak = 1e-9;
    for (double x : v) peak = std::max(peak, x);
    for (size_t i = 0; i + 1 < v.size(); ++i) {
      const double x0 = 10 + 200.0 * i / v.size(), x1 = 10 + 200.0 * (i + 1) / v.size();
      cv::line(hist, cv::Point2d(x0, h - 30 - (h - 60) * v[i] / peak),
               cv::Point2d(x1, h - 30 - (h - 60) * v[i + 1] / peak), color, 2, cv::LINE_AA);
    }
  };
  draw(r.render_features.tone_hist, cv::Scalar(200, 120, 30));
  draw(r.drawing_features.tone_hist, cv::Scalar(30, 60, 160));
  cv::line(hist, cv::Point(110, 20), cv::Point(110, h - 30), cv::Scalar(180, 180, 180), 1);
  cv::putText(hist, "tone vs paper", cv::Point(10, h - 10), cv::FONT_HERSHEY_SIMPLEX, 0.4,
              cv::Scalar(60, 60, 60), 1, cv::LINE_AA);
  cv::putText(hist, "render / drawing", cv::Point(10, 14), cv::FONT_HERSHEY_SIMPLEX, 0.4,
              cv::Scalar(60, 60, 60), 1, cv::LINE_AA);
  cv::Mat scores(h, 230, CV_8UC3, cv::Scalar(255, 255, 255));
  const std::string lines[] = {r.pair.name, "lines " + F(r.comparison.lines_score),
                               "illumination " + F(r.comparison.illumination_score),
                               "overall " + F(r.overall_score)};
  for (int i = 0; i < 4; ++i) {
    cv::putText(scores, lines[i], cv::Point(8, 40 + 40 * i), cv::FONT_HERSHEY_SIMPLEX,
                i == 0 ? 0.45 : 0.6, cv::Scalar(30, 30, 30), i == 3 ? 2 : 1, cv::LINE_AA);
  }
  std::vector<cv::Mat> parts = {fit(r.render_crop.rgb),
                                fit(r.drawing_crop.rgb),
                                mask(r.render_features.line_mask),
                                mask(r.drawing_features.line_mask),
                                hist,
                                scores};
  cv::Mat row;
  cv::hconcat(parts, row);
  return row;
}

}  // namespace

void WriteEvaluationDir(const std::vector<PairResult>& results, const std::string& dir) {
  std::filesystem::create_directories(dir);
  const std::filesystem::path d(dir);
  WriteTextAtomically((d / "results.json").string(), EvaluationToJson(results).dump(2) + "\n");
  WriteTextAtomically((d / "scores.csv").string(), EvaluationToCsv(results));
  WriteTextAtomically((d / "scores.md").string(), EvaluationToMarkdown(results));
  std::vector<cv::Mat> rows;
  int width = 0;
  for (const PairResult& r : results) {
    rows.push_back(ContactRow(r));
    width = std::max(width, rows.back().cols);
  }
  for (cv::Mat& row : rows) {
    if (row.cols < width)
      cv::copyMakeBorder(row, row, 0, 4, 0, width - row.cols, cv::BORDER_CONSTANT,
                         cv::Scalar(255, 255, 255));
    else
      cv::copyMakeBorder(row, row, 0, 4, 0, 0, cv::BORDER_CONSTANT, cv::Scalar(255, 255, 255));
  }
  cv::Mat sheet, rgb;
  cv::vconcat(rows, sheet);
  cv::cvtColor(sheet, rgb, cv::COLOR_BGR2RGB);
  WriteMat(rgb, (d / "contact_sheet.png").string());
}

}  // namespace campelo
