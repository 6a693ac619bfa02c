#include "evaluate/evaluate_job.h"

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <opencv2/imgproc.hpp>
#include <sstream>

#include "calibrate/scan_image.h"
#include "core/csv.h"
#include "core/error.h"
#include "core/file_util.h"
#include "core/format.h"
#include "core/json_reader.h"
#include "core/mat_image.h"

namespace campelo {
namespace {

using nlohmann::json;

std::string F(double v, int digits = 2) { return FormatFixed(v, digits); }

PairSide ReadSide(JsonReader r, const std::filesystem::path& base) {
  PairSide side;
  const std::filesystem::path image(r.String("image"));
  side.image = (image.is_absolute() ? image : base / image).string();
  if (!std::filesystem::exists(side.image)) r.Fail("image", "names no such file " + side.image);
  if (r.Has("rect")) {
    const std::array<double, 4> q = r.Rect("rect");
    side.region.rect = cv::Rect2d(q[0], q[1], q[2], q[3]);
  }
  if (r.Has("polygon")) {
    side.region.polygon = r.Points("polygon", 3);
    if (side.region.rect.area() <= 0) {
      double x0 = 1e300, y0 = 1e300, x1 = -1e300, y1 = -1e300;
      for (const glm::dvec2& p : side.region.polygon)
        x0 = std::min(x0, p.x), y0 = std::min(y0, p.y), x1 = std::max(x1, p.x),
        y1 = std::max(y1, p.y);
      side.region.rect = cv::Rect2d(x0, y0, x1 - x0, y1 - y0);
    }
  }
  if (r.Has("mask")) {
    const std::filesystem::path mask(r.String("mask"));
    side.mask = (mask.is_absolute() ? mask : base / mask).string();
    if (!std::filesystem::exists(side.mask)) r.Fail("mask", "names no such file " + side.mask);
  }
  if (r.Has("erode")) side.erode_px = r.Integer("erode", 0, 64);
  if (r.Has("paper")) {
    if (r.IsNumber("paper")) {
      side.region.paper_tone = r.Number("paper", 0.0, 1.0);
    } else if (r.IsString("paper")) {
      if (r.String("paper") != "outside") r.Fail("paper", "must be a rect, a luma or \"outside\"");
      if (side.mask.empty()) r.Fail("paper", "\"outside\" needs a \"mask\"");
      side.region.paper_outside_figure = true;
    } else {
      const std::array<double, 4> q = r.Rect("paper");
      side.region.paper_rect = cv::Rect2d(q[0], q[1], q[2], q[3]);
    }
  }
  r.Finish();
  return side;
}

PairResult Compare(PairResult r) {
  r.comparison = CompareProfiles(r.render, r.drawing);
  r.overall_score = r.comparison.Score(r.pair.characteristic);
  return r;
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
    p.ReadChoice("characteristic", &pair.characteristic,
                 {"lines", "illumination", "texture", "both"});
    if (!p.Has("render") || !p.Has("drawing")) p.FailHere("needs \"render\" and \"drawing\"");
    pair.render = ReadSide(p.Object("render"), base);
    pair.drawing = ReadSide(p.Object("drawing"), base);
    p.Finish();
    pairs.push_back(pair);
  }
  top.Finish();
  if (pairs.empty()) throw FileError(path, "has no pairs");
  return pairs;
}

PairResult Evaluate(const cv::Mat& render_rgb, const ProfileRegion& render,
                    const cv::Mat& drawing_rgb, const ProfileRegion& drawing,
                    const std::string& characteristic, const std::string& name) {
  if (!IsCharacteristic(characteristic))
    throw InputError(name + ": characteristic must be lines, illumination, texture or both");
  PairResult r;
  r.pair.name = name;
  r.pair.characteristic = characteristic;
  r.pair.render.region = render;
  r.pair.drawing.region = drawing;
  r.render = ComputeProfile(render_rgb, render, name + " (render)");
  r.drawing = ComputeProfile(drawing_rgb, drawing, name + " (drawing)");
  return Compare(std::move(r));
}

namespace {

// The region with its figure mask loaded (eroded) and, without a crop, the figure's box with a
// margin of paper, as a person cropping a head leaves.
ProfileRegion WithMask(const Scan& scan, const ProfileRegion& region, const std::string& mask_path,
                       int erode_px) {
  ProfileRegion r = region;
  if (mask_path.empty()) return r;
  if (erode_px < 0 || erode_px > 64) throw InputError("the mask erosion must be 0..64 pixels");
  SetFigureMask(LoadMask(mask_path, scan.rgb.cols, scan.rgb.rows), erode_px, &r);
  return r;
}

StyleProfile ProfileSide(const PairSide& side, const std::string& source) {
  const Scan scan = LoadScan(side.image);
  return ComputeProfile(scan.rgb, WithMask(scan, side.region, side.mask, side.erode_px), source);
}

}  // namespace

std::vector<PairResult> EvaluatePairs(const std::vector<EvaluationPair>& pairs,
                                      const std::string& source) {
  std::vector<PairResult> results;
  for (const EvaluationPair& pair : pairs) {
    PairResult r;
    r.pair = pair;
    r.render =
        ProfileSide(pair.render, source + " (" + pair.name + ", render): " + pair.render.image);
    r.drawing =
        ProfileSide(pair.drawing, source + " (" + pair.name + ", drawing): " + pair.drawing.image);
    results.push_back(Compare(std::move(r)));
  }
  return results;
}

StyleProfile ProfileImage(const std::string& image_path, const ProfileRegion& region,
                          const ProfileOptions& options, const std::string& mask_path,
                          int erode_px) {
  const Scan scan = LoadScan(image_path);
  return ComputeProfile(scan.rgb, WithMask(scan, region, mask_path, erode_px), image_path, options);
}

std::string ProfileToMarkdown(const StyleProfile& p) {
  std::ostringstream md;
  md << "paper " << F(p.paper, 3) << " (" << p.paper_source << ", confidence "
     << F(p.paper_confidence, 2) << "), " << p.figure_pixels << " figure pixels at scale "
     << F(p.scale, 3) << "\n\n| statistic | value | definition |\n|---|---|---|\n";
  for (const ProfileStatistic& s : ProfileStatistics()) {
    const double v = p.stats.count(s.name) ? p.stats.at(s.name) : std::nan("");
    md << "| " << s.name << " | " << (std::isfinite(v) ? F(v, 4) : "none") << " | " << s.about
       << " |\n";
  }
  md << "| orientation_hist |";
  for (double h : p.orientation_hist) md << " " << F(h, 2);
  md << " | " << kOrientationAbout << " |\n";
  for (const std::string& w : p.warnings) md << "\nwarning: " << w << "\n";
  return md.str();
}

namespace {

json Finite(double v) { return std::isfinite(v) ? json(v) : json(nullptr); }

json Distances(const std::map<std::string, double>& d) {
  json j = json::object();
  for (const auto& [k, v] : d) j[k] = Finite(v);
  return j;
}

const std::map<std::string, double>& Group(const PairResult& r, const char* characteristic) {
  static const std::map<std::string, double> kNone;
  const auto it = r.comparison.distances.find(characteristic);
  return it == r.comparison.distances.end() ? kNone : it->second;
}

}  // namespace

json EvaluationToJson(const std::vector<PairResult>& results) {
  json pairs = json::array();
  for (const PairResult& r : results) {
    pairs.push_back(
        {{"name", r.pair.name},
         {"characteristic", r.pair.characteristic},
         {"render", r.pair.render.image},
         {"drawing", r.pair.drawing.image},
         {"lines_score", r.comparison.Score("lines")},
         {"illumination_score", r.comparison.Score("illumination")},
         {"texture_score", r.comparison.Score("texture")},
         {"overall_score", r.overall_score},
         {"drawing_likeness", r.comparison.drawing_likeness},
         {"judge_similarity", r.comparison.judge_similarity},
         {"why_not_a_drawing", r.comparison.reasons},
         {"line_distances", Distances(Group(r, "lines"))},
         {"illumination_distances", Distances(Group(r, "illumination"))},
         {"texture_distances", Distances(Group(r, "texture"))},
         {"paper", {{"render", r.render.paper}, {"drawing", r.drawing.paper}}},
         {"paper_confidence",
          {{"render", r.render.paper_confidence}, {"drawing", r.drawing.paper_confidence}}},
         {"profiles", {{"render", ProfileToJson(r.render)}, {"drawing", ProfileToJson(r.drawing)}}},
         {"warnings", [&] {
            std::vector<std::string> w = r.render.warnings;
            w.insert(w.end(), r.drawing.warnings.begin(), r.drawing.warnings.end());
            return w;
          }()}});
  }
  json scales = json::object();
  for (const ProfileStatistic& st : ProfileStatistics()) scales[st.name] = st.tau;
  scales["orientation_l1"] = 0.3;
  return json{{"pairs", pairs}, {"distance_scales", scales}};
}

std::string EvaluationToCsv(const std::vector<PairResult>& results) {
  std::ostringstream csv;
  csv << "name,characteristic,lines_score,illumination_score,texture_score,overall_score";
  if (!results.empty())
    for (const char* g : {"lines", "illumination", "texture"})
      for (const auto& [k, v] : Group(results[0], g)) csv << "," << k;
  csv << "\n";
  for (const PairResult& r : results) {
    csv << CsvField(r.pair.name) << "," << r.pair.characteristic << ","
        << F(r.comparison.Score("lines"), 3) << "," << F(r.comparison.Score("illumination"), 3)
        << "," << F(r.comparison.Score("texture"), 3) << "," << F(r.overall_score, 3);
    for (const char* g : {"lines", "illumination", "texture"})
      for (const auto& [k, v] : Group(r, g)) csv << "," << (std::isfinite(v) ? F(v, 5) : "");
    csv << "\n";
  }
  return csv.str();
}

std::string EvaluationToMarkdown(const std::vector<PairResult>& results) {
  std::ostringstream md;
  md << "| pair | characteristic | lines | illumination | texture | overall | drawing likeness |\n"
        "|---|---|---|---|---|---|---|\n";
  for (const PairResult& r : results) {
    md << "| " << r.pair.name << " | " << r.pair.characteristic << " | "
       << F(r.comparison.Score("lines")) << " | " << F(r.comparison.Score("illumination")) << " | "
       << F(r.comparison.Score("texture")) << " | " << F(r.overall_score) << " | "
       << F(r.comparison.drawing_likeness) << " |\n";
  }
  for (const PairResult& r : results)
    for (const std::string& why : r.comparison.reasons)
      md << "\n" << r.pair.name << ": not taken for a drawing: " << why << "\n";
  for (const PairResult& r : results)
    for (const StyleProfile* p : {&r.render, &r.drawing})
      for (const std::string& w : p->warnings) md << "\nwarning: " << w << "\n";
  return md.str();
}

namespace {

// Tall enough for the terms panel: a header and one 13-px line per statistic.
int RowHeight() { return 32 + 13 * int(ProfileStatistics().size()); }

cv::Mat Fit(const cv::Mat& image, int h) {
  cv::Mat out;
  cv::resize(image, out, cv::Size(std::max(8, image.cols * h / image.rows), h), 0, 0,
             image.type() == CV_8UC1 ? cv::INTER_NEAREST : cv::INTER_AREA);
  return out;
}

// The crop at row height, BGR bytes.
cv::Mat CropPanel(const StyleProfile& p) {
  cv::Mat bytes;
  Fit(p.rgb, RowHeight()).convertTo(bytes, CV_8UC3, 255.0);
  cv::cvtColor(bytes, bytes, cv::COLOR_RGB2BGR);
  return bytes;
}

// Dark strokes in brown, white strokes in blue, on white; the figure in light grey. BGR bytes.
cv::Mat StrokeMap(const StyleProfile& p) {
  cv::Mat panel(p.figure.size(), CV_8UC3, cv::Scalar(255, 255, 255));
  panel.setTo(cv::Scalar(235, 235, 235), p.figure);
  panel.setTo(cv::Scalar(200, 110, 30), p.white_strokes);
  panel.setTo(cv::Scalar(30, 50, 110), p.dark_strokes);
  return panel;
}

cv::Mat StrokePanel(const StyleProfile& p) { return Fit(StrokeMap(p), RowHeight()); }

void Text(cv::Mat* m, const std::string& text, int x, int y, double size, int weight = 1) {
  cv::putText(*m, text, cv::Point(x, y), cv::FONT_HERSHEY_SIMPLEX, size, cv::Scalar(30, 30, 30),
              weight, cv::LINE_AA);
}

// Text cut to fit `width` pixels at this font size.
std::string Fitted(const std::string& text, double size, int width) {
  std::string t = text;
  int baseline = 0;
  while (t.size() > 3 &&
         cv::getTextSize(t, cv::FONT_HERSHEY_SIMPLEX, size, 1, &baseline).width > width)
    t = t.substr(0, t.size() - 4) + "...";
  return t;
}

// Text broken at spaces into lines that fit `width` pixels, at most `max_lines` (the last one
// cut to fit), so a long pair name is shown whole where it can be.
std::vector<std::string> Wrapped(const std::string& text, double size, int width, int max_lines) {
  std::vector<std::string> lines;
  std::istringstream words(text);
  int baseline = 0;
  auto fits = [&](const std::string& t) {
    return cv::getTextSize(t, cv::FONT_HERSHEY_SIMPLEX, size, 1, &baseline).width <= width;
  };
  std::string line;
  for (std::string word; words >> word;) {
    const std::string joined = line.empty() ? word : line + " " + word;
    if (fits(joined) || line.empty()) {
      line = joined;
    } else {
      lines.push_back(line);
      line = word;
    }
  }
  if (!line.empty()) lines.push_back(line);
  if (int(lines.size()) > max_lines) {
    std::string rest = lines[size_t(max_lines) - 1];
    for (size_t i = size_t(max_lines); i < lines.size(); ++i) rest += " " + lines[i];
    lines.resize(size_t(max_lines));
    lines.back() = rest;
  }
  for (std::string& l : lines) l = Fitted(l, size, width);
  return lines;
}

// The profile terms side by side: statistic, render value, drawing value, similarity bar.
cv::Mat TermsPanel(const PairResult& r) {
  cv::Mat panel(RowHeight(), 420, CV_8UC3, cv::Scalar(255, 255, 255));
  Text(&panel, "statistic", 6, 12, 0.35), Text(&panel, "render", 200, 12, 0.35);
  Text(&panel, "drawing", 262, 12, 0.35), Text(&panel, "similarity", 330, 12, 0.35);
  int y = 25;
  for (const ProfileStatistic& s : ProfileStatistics()) {
    const double a = r.render.stats.at(s.name), b = r.drawing.stats.at(s.name);
    auto value = [](double v) { return std::isfinite(v) ? F(v, 3) : std::string("-"); };
    Text(&panel, Fitted(s.name, 0.33, 188), 6, y, 0.33);
    Text(&panel, value(a), 200, y, 0.33), Text(&panel, value(b), 262, y, 0.33);
    const double d = r.comparison.distances.at(s.characteristic).at(s.name);
    const double similarity = std::isfinite(d) ? std::exp(-d / s.tau) : 0.0;
    cv::rectangle(panel, cv::Rect(330, y - 7, int(80 * similarity), 7), cv::Scalar(90, 140, 60),
                  cv::FILLED);
    cv::rectangle(panel, cv::Rect(330, y - 7, 80, 7), cv::Scalar(180, 180, 180), 1);
    y += 13;
  }
  return panel;
}

cv::Mat ScorePanel(const PairResult& r) {
  cv::Mat panel(RowHeight(), 220, CV_8UC3, cv::Scalar(255, 255, 255));
  int y = 30;
  for (const std::string& line : Wrapped(r.pair.name, 0.45, 210, 3)) {
    Text(&panel, line, 6, y, 0.45);
    y += 18;
  }
  y += 32;
  for (const char* c : {"lines", "illumination", "texture"}) {
    Text(&panel, std::string(c) + " " + F(r.comparison.Score(c)), 6, y, 0.55);
    y += 40;
  }
  Text(&panel, "overall " + F(r.overall_score), 6, y + 10, 0.6, 2);
  Text(&panel, Fitted("(" + r.pair.characteristic + ")", 0.4, 210), 6, y + 35, 0.4);
  return panel;
}

// One row of the contact sheet: both crops, both stroke maps, the terms, the scores.
cv::Mat ContactRow(const PairResult& r) {
  std::vector<cv::Mat> parts = {CropPanel(r.render),    CropPanel(r.drawing), StrokePanel(r.render),
                                StrokePanel(r.drawing), TermsPanel(r),        ScorePanel(r)};
  cv::Mat row;
  cv::hconcat(parts, row);
  return row;
}

}  // namespace

void WriteStrokeMap(const StyleProfile& p, const std::string& path) {
  cv::Mat rgb;
  cv::cvtColor(StrokeMap(p), rgb, cv::COLOR_BGR2RGB);
  WriteMat(rgb, path);
}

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
