#include "evaluate/match_report.h"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <opencv2/imgproc.hpp>
#include <sstream>

#include "core/csv.h"
#include "core/file_util.h"
#include "core/format.h"
#include "core/mat_image.h"
#include "core/plot_canvas.h"
#include "evaluate/drawing_features.h"
#include "evaluate/drawing_judge.h"
#include "render/style/style_schema.h"

namespace campelo {
namespace {

namespace fs = std::filesystem;
using nlohmann::json;

std::string F(double v, int digits = 4) {
  return std::isfinite(v) ? FormatFixed(v, digits) : std::string("");
}
json Number(double v) { return std::isfinite(v) ? json(v) : json(nullptr); }

// Keys whose value differs between the two styles: key → (start, matched), as JSON values.
std::vector<std::tuple<std::string, json, json>> StyleDiff(const Style& a, const Style& b) {
  const json ja = StyleToJson(a), jb = StyleToJson(b);
  std::vector<std::tuple<std::string, json, json>> diff;
  for (const StyleKey& key : StyleKeys()) {
    const json& va = ja.at(key.Section()).at(key.Name());
    const json& vb = jb.at(key.Section()).at(key.Name());
    if (va != vb) diff.emplace_back(key.key, va, vb);
  }
  return diff;
}

// The three crops at one height, side by side with a label over each.
void WriteContactSheet(const StyleMatchSummary& s, const std::string& path) {
  const int h = 256;
  std::vector<cv::Mat> tiles;
  const std::pair<const StyleProfile*, const char*> panels[] = {
      {&s.target, "drawing"}, {&s.preset_profile, "start style"}, {&s.matched_profile, "matched"}};
  for (const auto& [p, label] : panels) {
    if (p->rgb.empty()) continue;
    cv::Mat tile, bytes;
    cv::resize(p->rgb, tile, cv::Size(std::max(8, p->rgb.cols * h / std::max(1, p->rgb.rows)), h),
               0, 0, cv::INTER_AREA);
    tile.convertTo(bytes, CV_8UC3, 255.0);
    cv::copyMakeBorder(bytes, bytes, 22, 4, 4, 4, cv::BORDER_CONSTANT, cv::Scalar(255, 255, 255));
    cv::putText(bytes, label, cv::Point(6, 16), cv::FONT_HERSHEY_SIMPLEX, 0.5,
                cv::Scalar(30, 30, 30), 1, cv::LINE_AA);
    tiles.push_back(bytes);
  }
  cv::Mat sheet;
  cv::hconcat(tiles, sheet);
  WriteMat(sheet, path);
}

void WriteConvergencePlot(const StyleMatchSummary& s, const std::string& dir) {
  const int w = 560, h = 320, left = 56, right = 16, top = 28, bottom = 40;
  PlotCanvas c(w, h);
  c.Rect({0, 0}, {float(w), float(h)}, glm::vec3(1.0f));
  double hi = 0;
  for (const MatchEvaluation& e : s.history) hi = std::max(hi, e.distance);
  hi = std::max(hi * 1.05, 1e-6);
  const int n = std::max<int>(2, int(s.history.size()));
  auto at = [&](int i, double d) {
    return glm::vec2(left + float(i) / float(n - 1) * (w - left - right),
                     top + float(1.0 - d / hi) * (h - top - bottom));
  };
  c.Line({float(left), float(h - bottom)}, {float(w - right), float(h - bottom)}, glm::vec3(0.3f));
  c.Line({float(left), float(top)}, {float(left), float(h - bottom)}, glm::vec3(0.3f));
  for (int k = 0; k <= 4; ++k) {
    const double d = hi * k / 4.0;
    c.Text(at(0, d) + glm::vec2(-6, 4), F(d, 2), 10, 1.0f);
  }
  c.Text({float(w) / 2, float(h - 10)}, "render", 11, 0.5f);
  c.Text({float(left), 16}, "profile distance (grey: each render; blue: best so far)", 11);
  for (size_t i = 0; i < s.history.size(); ++i)
    c.Circle(at(int(i), s.history[i].distance), 2.0f, glm::vec3(0.6f));
  for (size_t i = 1; i < s.history.size(); ++i)
    c.Line(at(int(i - 1), s.history[i - 1].best), at(int(i), s.history[i].best),
           glm::vec3(0.15f, 0.35f, 0.75f), 2.0f);
  c.WritePng((fs::path(dir) / "convergence.png").string());
  c.WriteSvg((fs::path(dir) / "convergence.svg").string());
}

}  // namespace

json MatchSummaryToJson(const StyleMatchSummary& s) {
  json j;
  j["termination"] = s.termination;
  j["evaluations"] = s.evaluations;
  j["ms"] = s.ms;
  j["render_size"] = {s.render_width, s.render_height};
  j["preset"] = {{"distance", s.preset_distance},
                 {"inside_tolerance", s.preset_inside},
                 {"score", s.preset_score},
                 {"reduction_to_matched",
                  s.preset_distance > 0 ? 1.0 - s.final_distance / s.preset_distance : 0.0}};
  j["distance"] = {
      {"start", s.start_distance},
      {"matched", s.final_distance},
      {"reduction", s.start_distance > 0 ? 1.0 - s.final_distance / s.start_distance : 0.0}};
  j["inside_tolerance"] = {{"start", s.start_inside},
                           {"matched", s.final_inside},
                           {"tolerance", "d <= tau of each statistic (similarity >= 1/e)"}};
  j["score"] = {{"start", s.start_score}, {"matched", s.final_score}};
  j["keys"] = s.keys;
  j["held"] = s.held;
  json diff = json::object();
  for (const auto& [key, a, b] : StyleDiff(s.start, s.style)) diff[key] = {a, b};
  j["changed"] = diff;
  const auto before = NormalisedTerms(s.start_comparison),
             after = NormalisedTerms(s.matched_comparison);
  json terms = json::object();
  for (const ProfileStatistic& st : ProfileStatistics())
    terms[st.name] = {{"drawing", Number(s.target.stats.at(st.name))},
                      {"start", Number(s.start_profile.stats.at(st.name))},
                      {"matched", Number(s.matched_profile.stats.at(st.name))},
                      {"start_d_over_tau", Number(before.at(st.name))},
                      {"matched_d_over_tau", Number(after.at(st.name))}};
  j["terms"] = terms;
  j["style"] = StyleToJson(s.style);
  return j;
}

std::string MatchSummaryText(const StyleMatchSummary& s) {
  std::ostringstream o;
  o << "match: " << s.termination << " after " << s.evaluations << " renders ("
    << F(s.ms / 1000.0, 1) << " s)\n"
    << "  renders " << s.render_width << "x" << s.render_height << "\n"
    << "  profile distance " << F(s.preset_distance, 3) << " (start style) -> "
    << F(s.start_distance, 3) << " (closed-form keys set) -> " << F(s.final_distance, 3)
    << " (matched)";
  if (s.preset_distance > 0)
    o << ", " << F(100.0 * (1.0 - s.final_distance / s.preset_distance), 1) << "% lower";
  o << "\n  statistics inside the drawing's tolerance (d <= tau) " << F(100.0 * s.preset_inside, 0)
    << "% -> " << F(100.0 * s.final_inside, 0) << "%\n"
    << "  score (both) " << F(s.preset_score, 2) << " -> " << F(s.final_score, 2) << "\n";
  for (const std::string& h : s.held) o << "  held: " << h << "\n";
  for (const auto& [key, a, b] : StyleDiff(s.start, s.style))
    o << "  " << key << ": " << a.dump() << " -> " << b.dump() << "\n";
  return o.str();
}

void WriteMatchReport(const StyleMatchSummary& s, const std::string& dir) {
  fs::create_directories(dir);
  auto path = [&](const char* name) { return (fs::path(dir) / name).string(); };
  WriteContactSheet(s, path("contact_sheet.png"));
  WriteConvergencePlot(s, dir);
  {
    std::ostringstream csv;
    csv << "render,distance,best";
    for (const std::string& k : s.keys) csv << "," << k;
    csv << "\n";
    for (const MatchEvaluation& e : s.history) {
      csv << e.index << "," << F(e.distance, 6) << "," << F(e.best, 6);
      for (double x : e.x) csv << "," << F(x, 5);
      csv << "\n";
    }
    WriteTextAtomically(path("convergence.csv"), csv.str());
  }
  const auto before = NormalisedTerms(s.start_comparison),
             after = NormalisedTerms(s.matched_comparison);
  std::ostringstream profile, table;
  const auto preset = NormalisedTerms(CompareProfiles(s.preset_profile, s.target));
  profile << "statistic,characteristic,drawing,start_style,start,matched,start_style_d_over_tau,"
             "start_d_over_tau,matched_d_over_tau\n";
  table << "| statistic | drawing | start style | matched | d/τ start style | d/τ matched |\n"
           "|---|---|---|---|---|---|\n";
  for (const ProfileStatistic& st : ProfileStatistics()) {
    const double d = s.target.stats.at(st.name), p = s.preset_profile.stats.at(st.name),
                 a = s.start_profile.stats.at(st.name), m = s.matched_profile.stats.at(st.name);
    profile << st.name << "," << st.characteristic << "," << F(d) << "," << F(p) << "," << F(a)
            << "," << F(m) << "," << F(preset.at(st.name)) << "," << F(before.at(st.name)) << ","
            << F(after.at(st.name)) << "\n";
    table << "| " << st.name << " | " << F(d, 3) << " | " << F(p, 3) << " | " << F(m, 3) << " | "
          << F(preset.at(st.name), 2) << " | " << F(after.at(st.name), 2) << " |\n";
  }
  // The judge's features (evaluate/drawing_features.h): what it sees of each, and how much it
  // takes each for a drawing. d/τ is the profile statistics' alone.
  for (const DrawingFeature& f : DrawingFeatures()) {
    const auto value = [&](const StyleProfile& p) {
      const auto it = p.stats.find(f.name);
      return it == p.stats.end() ? std::nan("") : it->second;
    };
    profile << f.name << ",judge " << f.group << "," << F(value(s.target)) << ","
            << F(value(s.preset_profile)) << "," << F(value(s.start_profile)) << ","
            << F(value(s.matched_profile)) << ",,,\n";
  }
  const DrawingJudge& judge = DefaultDrawingJudge();
  const auto likeness = [&](const StyleProfile& p) {
    return judge.Probability(p.stats) * judge.Typicality(p.stats);
  };
  table << "| drawing likeness (the judge) | " << F(likeness(s.target), 3) << " | "
        << F(likeness(s.preset_profile), 3) << " | " << F(likeness(s.matched_profile), 3)
        << " | | |\n";
  WriteTextAtomically(path("profile.csv"), profile.str());
  std::ostringstream diff;
  diff << "key,start,matched\n";
  for (const auto& [key, a, b] : StyleDiff(s.start, s.style))
    diff << key << "," << CsvField(a.dump()) << "," << CsvField(b.dump()) << "\n";
  WriteTextAtomically(path("style_diff.csv"), diff.str());
  SaveStyle(s.style, path("style.json"));
  WriteTextAtomically(path("result.json"), MatchSummaryToJson(s).dump(2) + "\n");
  WriteTextAtomically(
      path("summary.md"),
      "# Style match\n\nThe drawing's crop, the start render and the matched render "
      "(contact_sheet.png); the distance per render (convergence.png).\n\n```\n" +
          MatchSummaryText(s) + "```\n\n" + table.str());
}

}  // namespace campelo
