// The README's library example, compiled and run as a test against the public tier alone
// (include/campelo/): render, fit, score and analyse on data made in memory.
#include <campelo/campelo.h>

#include <cmath>
#include <cstdio>

int main() {
  using namespace campelo;
  const Mesh mesh = MakeDefaultScene();  // or LoadMesh("igea.ply")
  View view;
  view.width = view.height = 256, view.elevation_deg = 25.0f;
  const Frame frame = Render(mesh, PresetStyle("campelo"), view);
  const FitResult fit = FitStyle(frame.final_image);  // the render stands in for a drawing scan
  const EvaluateResult score = Evaluate(frame.final_image, {}, frame.final_image, {}, "both");
  SurveyRequest study;
  study.votes.subjects = {"A", "B", "C"}, study.votes.questions = {1};
  study.votes.votes = {{7}, {8}, {6}};
  study.questions = {{1, "lines", "face", "igea", "veronese", "H"}};
  const nlohmann::json report = AnalyzeSurvey(study);
  const nlohmann::json& q1 = report.at("questions").at(0);
  std::printf("lines %.2f px, score %.1f, Q1 mean %.1f (%s)\n", fit.style.lines.width_px,
              score.score, q1.at("mean").get<double>(), q1.at("class").get<std::string>().c_str());
  // An image against itself keeps the whole score its drawing likeness allows (a render, which
  // stands in for the drawing here, keeps little: the judge does not take it for a drawing).
  const double whole = 10.0 * score.drawing_likeness;
  return std::abs(score.score - whole) < 1e-9 && q1.at("mean").get<double>() == 7.0 ? 0 : 1;
}
