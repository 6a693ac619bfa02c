// The style profile of a region of a drawing or a render: the statistics a pen-wash-and-
// heightening drawing is made of (paper §1.1: the sheet's tone is the middle value, shadows a
// warm wash below it, light white gouache laid as strokes above it, pen strokes that start,
// taper and end), each measured relative to the sheet's blank paper and at a common scale, so
// that a render and a drawing that never show the same scene can be compared term by term.
//
// The profile is computed on the region's figure (a polygon inside the crop, or a mask) after
// scaling the crop to `ProfileOptions::height_px`. Every statistic's definition is in
// ProfileStatistics() and travels with the JSON ("about"). The paper tone comes from a blank
// patch when one is given, else it is estimated from the whole sheet (the mode of its
// low-gradient pixels outside the figure) with a confidence and a warning when doubtful.
#pragma once

#include <glm/glm.hpp>
#include <map>
#include <nlohmann/json_fwd.hpp>
#include <opencv2/core.hpp>
#include <optional>
#include <string>
#include <vector>

namespace campelo {

struct ProfileRegion {
  cv::Rect2d rect;                       // the crop, image pixels; empty: the whole image
  std::vector<glm::dvec2> polygon;       // the figure, image pixels; empty: the whole crop
  cv::Mat figure_mask;                   // optional CV_8UC1 of the image's size (a render's mask)
  std::optional<cv::Rect2d> paper_rect;  // blank paper on the same sheet, image pixels
  std::optional<double> paper_tone;      // or the paper's luma, known
  // Or the paper is the sheet outside figure_mask (a render's background): the median colour
  // of the pixels more than 4 px from the mask.
  bool paper_outside_figure = false;
};

struct ProfileOptions {
  int height_px = 256;  // the crop is scaled to this height before measuring
  bool IsValid(std::string* why) const;
};

struct StyleProfile {
  std::string source;  // what was profiled, for messages
  // The paper: luma and RGB, how it was found ("patch", "value", "estimated"), and how sure
  // the estimate is (share of the sheet's flat pixels within ±0.03 of it; 1 for a patch).
  double paper = 0;
  glm::dvec3 paper_rgb{0.0};
  std::string paper_source;
  double paper_confidence = 1;
  std::vector<std::string> warnings;
  double scale = 1;          // profile pixels per image pixel
  size_t figure_pixels = 0;  // at the profile scale
  // name → value (ProfileStatistics() lists them); NaN when the region has none of what the
  // statistic measures (no strokes, no highlights, no blank paper).
  std::map<std::string, double> stats;
  std::vector<double> orientation_hist;  // 12 bins over [0°, 180°) of dark-stroke direction
  // At the profile scale, for contact sheets: the crop (CV_32FC3 RGB), the figure, the dark-
  // and white-stroke masks (CV_8UC1).
  cv::Mat rgb, figure, dark_strokes, white_strokes;
};

// The figure given as a mask (CV_8UC1, the image's size; a render's mask pass): eroded by
// erode_px first so that an anti-aliased rim is left out, and, when the region has no crop yet,
// the crop set to the figure's bounding box with an 8% margin (within the image). Returns the
// figure's pixel count after erosion.
int SetFigureMask(const cv::Mat& mask, int erode_px, ProfileRegion* region);

// Throws InputError naming `source` when the region leaves the image, is smaller than 8×8
// pixels, or its figure is empty.
StyleProfile ComputeProfile(const cv::Mat& rgb, const ProfileRegion& region,
                            const std::string& source, const ProfileOptions& options = {});

// The statistics: which characteristic each belongs to, how two values are compared, the
// distance scale τ (a term's similarity is exp(−d/τ)), and the definition.
enum class ProfileCompare {
  kDifference,  // d = |a − b|
  kLogRatio,    // d = |ln((a + floor) / (b + floor))|
};
struct ProfileStatistic {
  const char* name;
  const char* characteristic;  // "lines", "illumination" or "texture"
  ProfileCompare compare;
  double floor;  // kLogRatio only
  double tau;
  const char* about;
  // A shape statistic of a stroke family counts only as far as the two regions have as many
  // such strokes: its similarity is multiplied by the similarity of this density statistic.
  const char* gated_by = nullptr;
};
const std::vector<ProfileStatistic>& ProfileStatistics();
inline constexpr const char* kOrientationAbout =
    "dark-stroke direction at skeleton pixels, 12 bins over 0-180 degrees (structure tensor); "
    "compared by half the L1 distance";

nlohmann::json ProfileToJson(const StyleProfile& profile);

}  // namespace campelo
