// The README's library example, compiled and run as a test: the four entry points of
// include/campelo/campelo.h on data made in memory.
#include <campelo/campelo.h>

#include <cmath>
#include <cstdio>

int main() {
  using namespace campelo;
  const Mesh mesh = MakeDefaultScene();  // or LoadMesh("igea.ply")
  View view;
  view.width = view.height = 256, view.elevation_deg = 25.0f;
  const RenderPasses passes = Render(mesh, PresetStyle("campelo"), view);
  const Scan scan = ScanFromImage(passes.final_image, "render");  // stands in for a drawing scan
  const StyleFitResult fit = FitStyle(scan, StyleFitInputs{});
  const PairResult score = Evaluate(scan.rgb, {}, scan.rgb, {}, "both");
  SurveyInputs study;
  study.votes.subjects = {"A", "B", "C"}, study.votes.questions = {1};
  study.votes.votes = {{7}, {8}, {6}};
  study.questions = {{1, "lines", "face", "igea", "veronese", "H"}};
  const SurveyReport report = AnalyzeSurvey(study, SurveyOptions{});
  std::printf("lines %.2f px, score %.1f, Q1 mean %.1f (%s)\n", fit.style.lines.width_px,
              score.overall_score, report.questions[0].mean, report.questions[0].cls.c_str());
  // An image against itself keeps the whole score its drawing likeness allows (a render, which
  // stands in for the drawing here, keeps little: the judge does not take it for a drawing).
  const double whole = 10.0 * score.comparison.drawing_likeness;
  return std::abs(score.overall_score - whole) < 1e-9 && report.questions[0].mean == 7.0 ? 0 : 1;
}
