// Scores from two style profiles (evaluate/style_profile.h), in the manner of the paper's
// questionnaire (§4: 0–10, one characteristic at a time). Each statistic gives a distance d
// (a difference, or a log ratio for densities and lengths) and a similarity exp(−d/τ); a
// statistic that one region has and the other lacks (strokes, highlights, blank paper) has
// similarity 0, one that both lack similarity 1. A characteristic's similarity S is the mean
// similarity of its statistics: `lines` (the pen strokes), `illumination` (tone, wash, whites),
// `texture` (white strokes, highlight structure, grain); for `both` it is the mean of those
// three and of the judge's similarity (evaluate/drawing_judge.h: the oriented texture, the
// marks' placement, the contour, the sheet's absolute colour). A score is
// 10 × L × (0.5 + 0.5 S): half of it is looking like a drawing at all, half looking like this
// drawing. L (`drawing_likeness`) is the judge's probability that the first region is a drawing
// times its typicality among drawings, so an image against itself scores 10 × L, and blank
// paper, noise, a blurred or inverted copy keep almost nothing, whatever their statistics. No
// sign is assumed: a dark-dominant drawing is a drawing. Distances (evaluate/style_match.h)
// use R = min(1, L(render) / L(drawing)) instead, so that an image is at distance 0 from itself.
#pragma once

#include <map>
#include <string>
#include <vector>

#include "evaluate/drawing_judge.h"
#include "evaluate/style_profile.h"

namespace campelo {

struct ProfileComparison {
  // characteristic → statistic → distance (NaN: one side lacks it)
  std::map<std::string, std::map<std::string, double>> distances;
  std::map<std::string, double> scores;  // lines, illumination, texture, both
  double drawing_likeness = 1;       // L of the first region: the judge's P(drawing) × typicality
  double target_likeness = 1;        // L of the second region
  double relative_likeness = 1;      // min(1, drawing_likeness / target_likeness), for distances
  double judge_similarity = 1;       // 0..1, the judge's features of the two regions
  std::vector<std::string> reasons;  // why the first region was not taken for a drawing
  double Score(const std::string& characteristic) const { return scores.at(characteristic); }
};

// The first region (a render) against the second (a drawing), by the shipped judge or another.
ProfileComparison CompareProfiles(const StyleProfile& render, const StyleProfile& drawing);
ProfileComparison CompareProfiles(const StyleProfile& render, const StyleProfile& drawing,
                                  const DrawingJudge& judge);

inline constexpr const char* kCharacteristics[] = {"lines", "illumination", "texture", "both"};
bool IsCharacteristic(const std::string& name);

}  // namespace campelo
