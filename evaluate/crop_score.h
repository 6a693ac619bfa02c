// Distances between two crops' features and their mapping to a 0–10 score (10 = the two crops
// are indistinguishable by these measures; the questionnaire's scale, paper §4).
//
// Each distance d becomes a similarity exp(-d / τ): τ is the distance at which similarity falls
// to 1/e, set from the tolerances the paper states or implies (line tones 0.4–0.8 wide, lit
// tones 0.6–0.8, "one or two pixels" of width). A characteristic's score is 10 × the mean of its
// similarities; the overall score is the mean of the characteristics the pair asks for.
#pragma once

#include <map>
#include <string>

#include "evaluate/crop_features.h"

namespace campelo {

struct CropComparison {
  std::map<std::string, double> line_distances, illumination_distances;  // name → distance
  double lines_score = 0, illumination_score = 0;
};

CropComparison CompareCrops(const CropFeatures& render, const CropFeatures& drawing);

// The τ of each distance, by name, for the documentation and the report.
const std::map<std::string, double>& DistanceScales();

}  // namespace campelo
