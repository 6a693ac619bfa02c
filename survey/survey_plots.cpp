// Figures of the survey report (per-question means with intervals and class thresholds, and a
// heatmap of the votes) and the report folder.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>

#include "core/csv.h"
#include "core/file_util.h"
#include "core/plot_canvas.h"
#include "survey/survey_report.h"

namespace campelo {
namespace {

glm::vec3 ClassColor(const std::string& cls) {
  if (cls == "H") return {0.15f, 0.45f, 0.70f};
  if (cls == "L") return {0.80f, 0.30f, 0.20f};
  return {0.45f, 0.45f, 0.45f};
}

}  // namespace

PlotCanvas QuestionMeansPlot(const SurveyReport& r) {
  const int n = int(r.questions.size());
  // A few questions spread out (up to 60 px each) so the plot does not shrink to a sliver.
  const float step = std::clamp(360.0f / float(std::max(n, 1)), 28.0f, 60.0f);
  const float left = 60, right = 20, top = 56, bottom = 50;
  const float width = left + right + step * n, height = 396;
  PlotCanvas c{int(width), int(height)};
  const VoteScale& scale = r.votes.scale;
  const double range = scale.hi - scale.lo;
  auto y_of = [&](double v) {
    return float(top + (height - top - bottom) * (1.0 - (v - scale.lo) / range));
  };
  const int tick = std::max(1, int(std::ceil(range / 5.0)));
  c.Text({left, 22}, "Mean vote per question, 95% t interval (thin: bootstrap)", 13);
  c.Text({left, 40}, "dashed: class thresholds", 13);
  for (int v = scale.lo; v <= scale.hi; v += tick) {
    c.Line({left - 4, y_of(v)}, {width - right, y_of(v)}, glm::vec3(0.9f));
    c.Text({left - 8, y_of(v) + 4}, std::to_string(v), 11, 1.0f);
  }
  c.Line({left, y_of(r.options.high)}, {width - right, y_of(r.options.high)}, {0.15f, 0.45f, 0.7f},
         1.0f, true);
  c.Line({left, y_of(r.options.low)}, {width - right, y_of(r.options.low)}, {0.8f, 0.3f, 0.2f},
         1.0f, true);
  for (int i = 0; i < n; ++i) {
    const QuestionResult& q = r.questions[i];
    const float x = left + step * (i + 0.5f);
    c.Text({x, height - bottom + 18}, std::to_string(q.question), 11, 0.5f);
    if (!std::isfinite(q.mean)) continue;
    const glm::vec3 color = ClassColor(q.cls);
    // A t interval can run past the scale's ends; it is drawn to the end, without its cap there.
    auto in_scale = [&](double v) { return std::clamp(v, double(scale.lo), double(scale.hi)); };
    c.Line({x + 5, y_of(in_scale(q.boot_low))}, {x + 5, y_of(in_scale(q.boot_high))},
           color * 0.6f + 0.4f, 1.0f);
    c.Line({x, y_of(in_scale(q.ci95_low))}, {x, y_of(in_scale(q.ci95_high))}, color, 2.0f);
    if (q.ci95_low >= scale.lo)
      c.Line({x - 4, y_of(q.ci95_low)}, {x + 4, y_of(q.ci95_low)}, color, 1.0f);
    if (q.ci95_high <= scale.hi)
      c.Line({x - 4, y_of(q.ci95_high)}, {x + 4, y_of(q.ci95_high)}, color, 1.0f);
    c.Circle({x, y_of(q.mean)}, 3.5f, color);
    if (q.published_mean) c.Rect({x - 3, y_of(*q.published_mean) - 1}, {6, 2}, {0.1f, 0.1f, 0.1f});
  }
  c.Text({left + step * n * 0.5f, height - 12},
         "question (colour: class H / M / L; black tick: published mean)", 12, 0.5f);
  c.Text({18, top + (height - top - bottom) * 0.5f}, "mean vote", 12, 0.5f, glm::vec3(0.1f), true);
  c.FitToContent(8);
  return c;
}

PlotCanvas VotesHeatmap(const SurveyReport& r) {
  const VoteTable& v = r.votes;
  const int range = v.scale.hi - v.scale.lo;
  const float cell = 22, left = 60, top = 40;
  const float width = left + cell * v.questions.size() + 90,
              height = top + cell * v.subjects.size() + 40;
  PlotCanvas c{int(width), int(height)};
  c.Text({left, 24}, "Votes: subjects x questions; white = blank", 13);
  for (size_t j = 0; j < v.questions.size(); ++j) {
    c.Text({left + cell * (j + 0.5f), top + cell * v.subjects.size() + 16},
           std::to_string(v.questions[j]), 10, 0.5f);
  }
  for (size_t i = 0; i < v.subjects.size(); ++i) {
    c.Text({left - 6, top + cell * (i + 0.7f)}, v.subjects[i], 10, 1.0f);
    for (size_t j = 0; j < v.questions.size(); ++j) {
      const glm::vec2 origin(left + cell * j, top + cell * i);
      if (!v.votes[i][j]) {
        c.Rect(origin, {cell - 1, cell - 1}, glm::vec3(1.0f));
        continue;
      }
      const float t = float(*v.votes[i][j] - v.scale.lo) / float(range);  // sepia (low) to blue
      const glm::vec3 color =
          glm::mix(glm::vec3(0.55f, 0.35f, 0.20f), glm::vec3(0.20f, 0.40f, 0.75f), t) * 0.6f +
          glm::vec3(0.4f) * (1.0f - std::abs(t - 0.5f) * 2.0f) * 0.6f;
      c.Rect(origin, {cell - 1, cell - 1}, color);
      c.Text(origin + glm::vec2(cell * 0.5f, cell * 0.7f), std::to_string(*v.votes[i][j]), 10, 0.5f,
             glm::vec3(1.0f));
    }
  }
  const float lx = left + cell * v.questions.size() + 20;
  const int steps = std::min(range, 10);
  for (int k = 0; k <= steps; ++k) {
    const float t = float(k) / float(steps);
    const int value = v.scale.lo + int(std::lround(t * range));
    const glm::vec3 color =
        glm::mix(glm::vec3(0.55f, 0.35f, 0.20f), glm::vec3(0.20f, 0.40f, 0.75f), t) * 0.6f +
        glm::vec3(0.4f) * (1.0f - std::abs(t - 0.5f) * 2.0f) * 0.6f;
    c.Rect({lx, top + cell * (steps - k) * 0.9f}, {16, cell * 0.9f - 1}, color);
    c.Text({lx + 22, top + cell * (steps - k) * 0.9f + 13}, std::to_string(value), 10);
  }
  c.FitToContent(8);
  return c;
}

void WriteSurveyReportDir(const SurveyReport& r, const std::string& dir) {
  namespace fs = std::filesystem;
  fs::create_directories(dir);
  const fs::path d(dir);
  auto text = [&](const char* name, const std::string& content) {
    WriteTextAtomically((d / name).string(), content);
  };
  text("questions.csv", QuestionsCsv(r));
  std::string votes = "subject";
  for (int q : r.votes.questions) votes += ",q" + std::to_string(q);
  votes += "\n";
  for (size_t i = 0; i < r.votes.subjects.size(); ++i) {
    votes += CsvTextField(r.votes.subjects[i]);
    for (const auto& v : r.votes.votes[i]) votes += "," + (v ? std::to_string(*v) : std::string());
    votes += "\n";
  }
  text("votes.csv", votes);
  text("subjects.csv", SubjectsCsv(r));
  text("rules.csv", r.rules_csv);
  text("report.md", ReportToMarkdown(r));
  text("report.json", ReportToJson(r).dump(2) + "\n");
  text("questions.tex", ReportToLatex(r));
  const PlotCanvas intervals = QuestionMeansPlot(r), heatmap = VotesHeatmap(r);
  intervals.WritePng((d / "question_means.png").string());
  intervals.WriteSvg((d / "question_means.svg").string());
  heatmap.WritePng((d / "votes_heatmap.png").string());
  heatmap.WriteSvg((d / "votes_heatmap.svg").string());
}

}  // namespace campelo
