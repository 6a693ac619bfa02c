// The judge: how likely a region is to be a drawing, and how close two regions are, learned
// from drawings and from controls that are not drawings (each drawing's own blank paper, noise
// at its figure's mean and sd, a blurred and a tone-inverted copy), over the features of
// evaluate/drawing_features.h. A logistic regression on robustly standardised features: the
// probability it gives is the share a drawing's score keeps (evaluate/profile_score.h).
//
// What is learned — the standardisation, the weights, the similarity's scale, each feature's
// range among drawings — is learned from the examples given; the forced-choice benchmark
// (evaluate/forced_choice.h) trains one judge per sheet, without that sheet. The shipped judge
// (DefaultDrawingJudge) is trained on every shared crop by `campelo evaluate train-judge`.
#pragma once

#include <map>
#include <nlohmann/json_fwd.hpp>
#include <string>
#include <vector>

namespace campelo {

struct JudgeExample {
  std::map<std::string, double> stats;  // a profile's statistics (StyleProfile::stats)
  bool drawing = false;
  std::string group;  // the sheet it came from: examples of one group are held out together
  std::string name;
};

struct JudgeOptions {
  double l2 = 1.0;  // ridge penalty on the standardised weights
  int iterations = 50;
  bool IsValid(std::string* why) const;
};

struct DrawingJudge {
  std::vector<std::string> features;
  std::vector<double> center, scale;  // robust standardisation over all training examples
  std::vector<double> weights;
  double bias = 0;
  // Similarity: features standardised by the drawings' own spread (drawing_scale); the mean
  // capped |z| difference d gives exp(−d / similarity_tau), τ the median d between training
  // drawings of different sheets.
  std::vector<double> drawing_center, drawing_scale;
  double similarity_tau = 1;
  std::vector<double> drawing_low, drawing_high;  // 2nd and 98th percentiles among drawings
  int training_drawings = 0, training_controls = 0, training_groups = 0;
  double training_accuracy = 0;

  // P(drawing) of a profile's statistics, 0..1.
  double Probability(const std::map<std::string, double>& stats) const;
  // 0..1: how far the features stay within the variety of the training drawings — 1 when each
  // lies within 2.5 of the drawings' robust scales of their median, falling by e for each scale
  // beyond that on average (each feature's excess capped at 3). A one-class view, learned from
  // drawings only.
  double Typicality(const std::map<std::string, double>& stats) const;
  // 0..1: 1 for identical features.
  double Similarity(const std::map<std::string, double>& a,
                    const std::map<std::string, double>& b) const;
  // Why the statistics do not look like a drawing: one phrase for each of the (at most two)
  // features that weigh most against it, e.g. "no strokes found (ps_energy_0 below every
  // drawing)". Empty when P(drawing) × Typicality ≥ 0.5.
  std::vector<std::string> Explain(const std::map<std::string, double>& stats) const;

  nlohmann::json ToJson() const;
  static DrawingJudge FromJson(const nlohmann::json& j, const std::string& source);
};

// Throws InputError when there are no drawings or no controls among the examples.
DrawingJudge TrainDrawingJudge(const std::vector<JudgeExample>& examples,
                               const JudgeOptions& options = {});

// The judge shipped in the library (evaluate/drawing_judge_model.json, compiled in).
const DrawingJudge& DefaultDrawingJudge();

}  // namespace campelo
