// Scores from two style profiles (evaluate/style_profile.h), in the manner of the paper's
// questionnaire (§4: 0–10, one characteristic at a time). Each statistic gives a distance d
// (a difference, or a log ratio for densities and lengths) and a similarity exp(−d/τ); a
// statistic that one region has and the other lacks (strokes, highlights, blank paper) has
// similarity 0, one that both lack similarity 1. A characteristic's score is 10 × the mean
// similarity of its statistics: `lines` (the pen strokes), `illumination` (tone, wash, whites),
// `texture` (white strokes, highlight structure, grain); `both` is the mean of all three. Each
// is multiplied by the media polarity agreement (`polarity`, see kPolarityStatistics).
#pragma once

#include <map>
#include <string>

#include "evaluate/style_profile.h"

namespace campelo {

struct ProfileComparison {
  // characteristic → statistic → distance (NaN: one side lacks it)
  std::map<std::string, std::map<std::string, double>> distances;
  std::map<std::string, double> scores;  // lines, illumination, texture, both
  double polarity = 1;  // 0..1: do the two regions' media have the same polarity (see .cpp)
  double Score(const std::string& characteristic) const { return scores.at(characteristic); }
};

// The statistics whose sign every drawing head of the shared scans shares (the media polarity),
// each with the scale of its evidence in units of its τ: the tone distribution's asymmetries
// flip exactly in a negative image; the stroke families' balance also moves when strokes fade,
// so it speaks more softly.
struct PolarityWitness {
  const char* statistic;
  double scale;
};
inline constexpr PolarityWitness kPolarityStatistics[] = {{"tone_asymmetry", 1.0},
                                                          {"tone_extreme_asymmetry", 1.0},
                                                          {"tone_skewness", 1.0},
                                                          {"wash_warmth", 1.0},
                                                          {"white_dark_density_log", 1.5}};

ProfileComparison CompareProfiles(const StyleProfile& render, const StyleProfile& drawing);

inline constexpr const char* kCharacteristics[] = {"lines", "illumination", "texture", "both"};
bool IsCharacteristic(const std::string& name);

}  // namespace campelo
