#include "evaluate/style_profile.h"

#include <algorithm>
#include <cmath>
#include <nlohmann/json.hpp>
#include <numeric>
#include <opencv2/imgproc.hpp>

#include "core/error.h"
#include "core/format.h"
#include "core/mat_image.h"
#include "core/stats.h"
#include "core/thinning.h"
#include "evaluate/drawing_features.h"

namespace campelo {
namespace {

// A stroke is a thin feature whose top-hat (7×7) contrast exceeds this (luma units): the
// measure the drawings' statistics were first taken with.
constexpr float kStrokeContrast = 0.07f;
constexpr int kTopHatSize = 7;
constexpr double kNan = std::numeric_limits<double>::quiet_NaN();

const std::vector<ProfileStatistic> kStatistics = {
    // τ of every statistic: about the median difference between two heads of different sheets
    // in the shared scans (tests/evaluate/profile_test.cpp, PrintSpread), so that a typical
    // different
    // drawing of the tradition scores e^-1 on each term.
    //
    // Illumination: the tonal structure relative to the paper (§1.1.2: the paper is the middle
    // value; wash below it, white above it).
    {"tone_p5", "illumination", ProfileCompare::kDifference, 0, 0.15,
     "5th percentile of figure luma minus paper luma (the depth of the wash)"},
    {"tone_p50", "illumination", ProfileCompare::kDifference, 0, 0.09,
     "median of figure luma minus paper luma"},
    {"tone_p95", "illumination", ProfileCompare::kDifference, 0, 0.13,
     "95th percentile of figure luma minus paper luma (the lit tone)"},
    {"tone_p99", "illumination", ProfileCompare::kDifference, 0, 0.2,
     "99th percentile of figure luma minus paper luma (the brightest white)"},
    {"fullest_bin_share", "illumination", ProfileCompare::kDifference, 0, 0.045,
     "share of the figure in its single fullest 0.02-wide tone bin (a flat ambient floor is "
     "high)"},
    {"dark_fraction", "illumination", ProfileCompare::kDifference, 0, 0.25,
     "share of the figure more than 0.1 below paper"},
    {"light_fraction", "illumination", ProfileCompare::kDifference, 0, 0.09,
     "share of the figure more than 0.1 above paper"},
    {"white_tail", "illumination", ProfileCompare::kDifference, 0, 0.04,
     "p99 - p95 of the relative tone: how far the whites reach beyond the lit tone"},
    {"shadow_hf_share", "illumination", ProfileCompare::kDifference, 0, 0.1,
     "over pixels more than 0.06 below paper: energy of (Y - Gaussian blur sigma 3) over the "
     "energy of (Y - paper); a transparent wash laid in graded passes is low, hatching high"},
    {"tone_asymmetry", "illumination", ProfileCompare::kDifference, 0, 0.06,
     "(p95 - p50) - (p50 - p5) of the relative tone: whites reaching further above the paper "
     "than the wash goes below it is positive"},
    {"light_dark_chroma", "illumination", ProfileCompare::kDifference, 0, 0.05,
     "median chroma (max - min of R, G, B) of the brightest 5% of the figure minus that of the "
     "darkest 5%: white gouache over a coloured wash is negative, a negative image positive"},
    {"tone_extreme_asymmetry", "illumination", ProfileCompare::kDifference, 0, 0.08,
     "(p99 - p50) - (p50 - p1) of the relative tone: the brightest whites against the deepest "
     "darks"},
    {"tone_skewness", "illumination", ProfileCompare::kDifference, 0, 0.5,
     "skewness (third standardised moment) of the figure's relative tone"},
    {"wash_warmth", "illumination", ProfileCompare::kDifference, 0, 0.02,
     "median chromatic (R-B)/(R+G+B) of figure pixels more than 0.05 below paper minus that of "
     "the paper: a warm bistre wash is positive, whatever its depth"},
    // Lines: the dark pen strokes (black top-hat 7×7 > 0.07 inside the figure, skeletonised).
    {"dark_stroke_density", "lines", ProfileCompare::kLogRatio, 0.005, 0.4,
     "share of the figure in dark strokes (black top-hat 7x7 > 0.07)"},
    {"dark_endpoints_per_100px", "lines", ProfileCompare::kLogRatio, 0.5, 0.17,
     "stroke ends per 100 skeleton pixels of the dark strokes (a broken, hatched line is high)",
     "dark_stroke_density"},
    {"dark_stroke_length_p90", "lines", ProfileCompare::kLogRatio, 2.0, 0.3,
     "90th percentile of the length (skeleton pixels) of connected dark strokes",
     "dark_stroke_density"},
    {"dark_taper", "lines", ProfileCompare::kDifference, 0, 0.06,
     "mean stroke width at skeleton ends over mean width away (> 4 px) from the ends",
     "dark_stroke_density"},
    {"dark_width_mean", "lines", ProfileCompare::kDifference, 0, 0.8,
     "mean dark-stroke width at the skeleton, pixels at the profile scale (2 x distance "
     "transform - 1)",
     "dark_stroke_density"},
    {"line_core_tone", "lines", ProfileCompare::kDifference, 0, 0.12,
     "median luma minus paper at the dark strokes' skeleton", "dark_stroke_density"},
    // Texture: white heightening laid as strokes, the grain of the sheet.
    {"white_stroke_density", "texture", ProfileCompare::kLogRatio, 0.005, 0.45,
     "share of the figure in white strokes (white top-hat 7x7 > 0.07)"},
    {"white_endpoints_per_100px", "texture", ProfileCompare::kLogRatio, 0.5, 0.3,
     "stroke ends per 100 skeleton pixels of the white strokes (heightening laid as short "
     "touches is high)",
     "white_stroke_density"},
    {"white_stroke_length_p90", "texture", ProfileCompare::kLogRatio, 2.0, 0.22,
     "90th percentile of the length (skeleton pixels) of connected white strokes",
     "white_stroke_density"},
    {"white_dark_length_log", "texture", ProfileCompare::kDifference, 0, 0.15,
     "ln(white-stroke length p90 / dark-stroke length p90): heightening laid as touches shorter "
     "than the pen's lines is negative"},
    {"white_dark_contrast_log", "texture", ProfileCompare::kDifference, 0, 0.05,
     "ln(median white top-hat over white strokes / median black top-hat over dark strokes): "
     "opaque white touches against the pen"},
    {"white_dark_density_log", "texture", ProfileCompare::kDifference, 0, 0.1,
     "ln(white-stroke density / dark-stroke density)"},
    {"bright_in_strokes", "texture", ProfileCompare::kDifference, 0, 0.2,
     "share of the brightest 3% of figure pixels that lie in white strokes",
     "white_stroke_density"},
    {"highlight_hf_share", "texture", ProfileCompare::kDifference, 0, 0.25,
     "over pixels more than 0.06 above paper: energy of (Y - Gaussian blur sigma 3) over the "
     "energy of (Y - paper); hatched whites are high, a smooth highlight low"},
    {"figure_hf_sd", "texture", ProfileCompare::kLogRatio, 0.002, 0.35,
     "standard deviation of (Y - Gaussian blur sigma 1) inside the figure"},
    {"paper_grain_sd", "texture", ProfileCompare::kLogRatio, 0.002, 0.5,
     "standard deviation of (Y - Gaussian blur sigma 1.5) on blank paper"},
    {"paper_mottle_sd", "texture", ProfileCompare::kLogRatio, 0.002, 0.4,
     "standard deviation of (Gaussian blur sigma 4 of Y) on blank paper"},
};

std::vector<float> Values(const cv::Mat& image, const cv::Mat& mask) {
  return MaskedValues(image, mask);
}

double Sd(const cv::Mat& image, const cv::Mat& mask) {
  cv::Scalar mean, sd;
  cv::meanStdDev(image, mean, sd, mask);
  return sd[0];
}

cv::Mat Blur(const cv::Mat& image, double sigma) {
  cv::Mat out;
  cv::GaussianBlur(image, out, cv::Size(0, 0), sigma, sigma, cv::BORDER_REFLECT);
  return out;
}

cv::Rect IntRect(const cv::Rect2d& r) {
  return cv::Rect(int(std::floor(r.x)), int(std::floor(r.y)),
                  int(std::ceil(r.x + r.width) - std::floor(r.x)),
                  int(std::ceil(r.y + r.height) - std::floor(r.y)));
}

// A rect in image pixels, checked against the image.
cv::Rect CheckedRect(const cv::Rect2d& r, const cv::Mat& image, const std::string& what,
                     const std::string& source) {
  const double tolerance = 0.5;  // rounding of fractional rects
  if (!(std::isfinite(r.x) && std::isfinite(r.y) && std::isfinite(r.width) &&
        std::isfinite(r.height)) ||
      r.x < -tolerance || r.y < -tolerance || r.x + r.width > image.cols + tolerance ||
      r.y + r.height > image.rows + tolerance)
    throw InputError(source + ": the " + what + " leaves the " + std::to_string(image.cols) + "x" +
                     std::to_string(image.rows) + " image");
  const cv::Rect box = IntRect(r) & cv::Rect(0, 0, image.cols, image.rows);
  if (box.width < 8 || box.height < 8)
    throw InputError(source + ": the " + what + " is empty or smaller than 8x8 pixels");
  return box;
}

cv::Mat Resized(const cv::Mat& image, cv::Size size, bool mask) {
  cv::Mat out;
  const bool shrinking = size.height < image.rows;
  cv::resize(image, out, size, 0, 0,
             mask        ? cv::INTER_NEAREST
             : shrinking ? cv::INTER_AREA
                         : cv::INTER_LINEAR);
  return out;
}

struct PaperEstimate {
  double luma = 0, confidence = 0;
  glm::dvec3 rgb{0.0};
  size_t flat_pixels = 0;
  std::optional<double> rival;  // a second flat tone nearly as common: the estimate is doubtful
  // The flat paper's tone in the sheet's lightest and darkest thirds-by-thirds cell, when they
  // differ by more than kUnevenPaper: a sheet toned unevenly, where no one tone is its paper.
  std::optional<std::pair<double, double>> uneven;
};
constexpr double kUnevenPaper = 0.05;

// The mode of the sheet's flat (low-gradient) pixels outside the figure. The whole sheet, not
// the crop's border: a tight crop's border is figure.
PaperEstimate EstimatePaper(const cv::Mat& rgb, const cv::Mat& exclude) {
  const double shrink = std::min(1.0, 512.0 / std::max(rgb.cols, rgb.rows));
  const cv::Size size(std::max(8, int(rgb.cols * shrink)), std::max(8, int(rgb.rows * shrink)));
  const cv::Mat small = Resized(rgb, size, false);
  const cv::Mat luma = LumaOf(small);
  cv::Mat candidates(size, CV_8UC1, cv::Scalar(255));
  if (!exclude.empty()) candidates.setTo(0, Resized(exclude, size, true));
  cv::Mat gx, gy, grad;
  const cv::Mat smooth = Blur(luma, 1.0);
  cv::Sobel(smooth, gx, CV_32F, 1, 0, 3, 1.0 / 8.0);
  cv::Sobel(smooth, gy, CV_32F, 0, 1, 3, 1.0 / 8.0);
  cv::magnitude(gx, gy, grad);
  PaperEstimate e;
  std::vector<float> g = Values(grad, candidates);
  if (g.size() < 16) return e;
  const double flat_limit = stats::Quantile(g, 0.3);
  cv::Mat flat = candidates & (grad <= flat_limit);
  const std::vector<float> tones = Values(luma, flat);
  e.flat_pixels = tones.size();
  constexpr int kBins = 200;
  std::vector<double> hist(kBins, 0.0), smoothed(kBins, 0.0);
  for (float t : tones) hist[std::clamp(int(t * kBins), 0, kBins - 1)] += 1;
  for (int i = 0; i < kBins; ++i)
    for (int k = -2; k <= 2; ++k) smoothed[i] += hist[std::clamp(i + k, 0, kBins - 1)];
  const int mode = int(std::max_element(smoothed.begin(), smoothed.end()) - smoothed.begin());
  e.luma = (mode + 0.5) / kBins;
  // Another peak with a third of the mode's mass, 0.04 or more away (a toned sheet with lighter
  // blank paper, or a large flat shadow): two candidates, and no way to tell them apart here.
  for (int i = 1; i + 1 < kBins; ++i) {
    const bool peak = smoothed[i] >= smoothed[i - 1] && smoothed[i] > smoothed[i + 1];
    if (peak && std::abs(i - mode) >= 8 && smoothed[i] >= smoothed[mode] / 3 &&
        (!e.rival || smoothed[i] > smoothed[int(*e.rival * kBins)]))
      e.rival = (i + 0.5) / kBins;
  }
  // A lighter flat area that is no peak of its own (a toned or washed sheet whose blank paper
  // survives in a corner): a long upper tail of the flat tones, well above the mode and much
  // longer than the lower one (an evenly mottled sheet spreads both ways).
  const double p10 = stats::Quantile(tones, 0.1), p50 = stats::Quantile(tones, 0.5),
               p90 = stats::Quantile(tones, 0.9);
  if (!e.rival && p90 - e.luma > 0.05 && p90 - p50 > 2.0 * (p50 - p10)) e.rival = p90;
  {
    std::vector<double> cells;
    for (int cy = 0; cy < 3; ++cy)
      for (int cx = 0; cx < 3; ++cx) {
        const cv::Rect cell(cx * size.width / 3, cy * size.height / 3, size.width / 3,
                            size.height / 3);
        const std::vector<float> v = Values(luma(cell), flat(cell));
        if (v.size() >= 50) cells.push_back(stats::Quantile(v, 0.5));
      }
    if (cells.size() >= 2) {
      const auto [lo, hi] = std::minmax_element(cells.begin(), cells.end());
      if (*hi - *lo > kUnevenPaper) e.uneven = std::make_pair(*lo, *hi);
    }
  }
  size_t near = 0;
  for (float t : tones) near += std::abs(t - e.luma) <= 0.03;
  e.confidence = tones.empty() ? 0.0 : double(near) / tones.size();
  cv::Mat at_mode = flat & (cv::abs(luma - e.luma) <= 0.02);
  std::vector<cv::Mat> channels;
  cv::split(small, channels);
  for (int c = 0; c < 3; ++c) {
    const std::vector<float> v = Values(channels[c], at_mode);
    e.rgb[c] = v.empty() ? e.luma : stats::Quantile(v, 0.5);
  }
  return e;
}

void AddPaperTexture(const cv::Mat& luma, const cv::Mat& mask, StyleProfile* p) {
  cv::Mat inner;
  cv::erode(mask, inner, cv::getStructuringElement(cv::MORPH_RECT, cv::Size(7, 7)));
  if (cv::countNonZero(inner) < 200) {
    p->stats["paper_grain_sd"] = p->stats["paper_mottle_sd"] = kNan;
    return;
  }
  p->stats["paper_grain_sd"] = Sd(luma - Blur(luma, 1.5), inner);
  p->stats["paper_mottle_sd"] = Sd(Blur(luma, 4.0), inner);
}

// Below this share of the figure, what the stroke mask holds is specks of grain, not strokes:
// their shape is not measured.
constexpr double kMinStrokeDensity = 0.01;
// The balance of white against dark strokes is measured only where both families are well
// established: a family fading under blur or noise is not a change of media.
constexpr double kEstablishedStrokeDensity = 0.03;

// Skeleton pixels with exactly one 8-neighbour.
cv::Mat Endpoints(const cv::Mat& skeleton) {
  cv::Mat ones = skeleton / 255, neighbours;
  cv::filter2D(ones, neighbours, CV_32F, cv::Mat::ones(3, 3, CV_32F), cv::Point(-1, -1), 0,
               cv::BORDER_CONSTANT);
  return skeleton & (neighbours == 2.0f);  // itself and one neighbour
}

struct Skeleton {
  cv::Mat pixels, endpoints;  // CV_8UC1; empty when the family has no strokes to measure
};

// Ends and lengths of the strokes of one family ("dark" or "white") from the mask's skeleton.
Skeleton AddStrokeShape(const std::string& family, const cv::Mat& strokes, StyleProfile* p) {
  auto& s = p->stats;
  const std::string ends_key = family + "_endpoints_per_100px",
                    length_key = family + "_stroke_length_p90";
  cv::Mat skeleton;
  skeleton = ZhangSuenThinning(strokes);
  const int skeleton_pixels = cv::countNonZero(skeleton);
  const double density = double(cv::countNonZero(strokes)) / std::max<size_t>(1, p->figure_pixels);
  if (skeleton_pixels < 10 || density < kMinStrokeDensity) {
    s[ends_key] = s[length_key] = kNan;
    return {};
  }
  const cv::Mat endpoints = Endpoints(skeleton);
  s[ends_key] = 100.0 * cv::countNonZero(endpoints) / skeleton_pixels;
  cv::Mat labels, component_stats, centroids;
  const int n = cv::connectedComponentsWithStats(skeleton, labels, component_stats, centroids, 8);
  std::vector<double> lengths;
  for (int i = 1; i < n; ++i) lengths.push_back(component_stats.at<int>(i, cv::CC_STAT_AREA));
  s[length_key] = stats::Quantile(lengths, 0.9);
  return {skeleton, endpoints};
}

// Dark-stroke statistics from the stroke mask's skeleton.
void AddStrokeStats(const cv::Mat& strokes, const cv::Mat& tone, const cv::Mat& luma,
                    StyleProfile* p) {
  auto& s = p->stats;
  p->orientation_hist.clear();
  const Skeleton shape = AddStrokeShape("dark", strokes, p);
  if (shape.pixels.empty()) {
    for (const char* k : {"dark_taper", "dark_width_mean", "line_core_tone"}) s[k] = kNan;
    return;
  }
  const cv::Mat& skeleton = shape.pixels;
  const int skeleton_pixels = cv::countNonZero(skeleton);

  cv::Mat distance, to_end;
  cv::distanceTransform(strokes, distance, cv::DIST_L2, cv::DIST_MASK_PRECISE);
  const cv::Mat not_end = shape.endpoints == 0;
  cv::distanceTransform(not_end, to_end, cv::DIST_L2, 3);
  std::vector<float> widths, core_tones;
  double end_sum = 0, mid_sum = 0;
  int end_n = 0, mid_n = 0;
  for (int y = 0; y < skeleton.rows; ++y)
    for (int x = 0; x < skeleton.cols; ++x) {
      if (!skeleton.at<uchar>(y, x)) continue;
      const float w = std::max(1.0f, 2.0f * distance.at<float>(y, x) - 1.0f);
      widths.push_back(w);
      core_tones.push_back(tone.at<float>(y, x));
      if (to_end.at<float>(y, x) <= 1.5f)
        end_sum += w, ++end_n;
      else if (to_end.at<float>(y, x) > 4.0f)
        mid_sum += w, ++mid_n;
    }
  s["dark_width_mean"] =
      widths.empty() ? kNan : std::accumulate(widths.begin(), widths.end(), 0.0) / widths.size();
  s["line_core_tone"] = stats::Quantile(core_tones, 0.5);
  s["dark_taper"] = end_n && mid_n ? (end_sum / end_n) / (mid_sum / mid_n) : kNan;

  // Direction along the stroke: perpendicular to the structure tensor's dominant gradient.
  cv::Mat gx, gy;
  const cv::Mat smooth = Blur(luma, 1.0);
  cv::Sobel(smooth, gx, CV_32F, 1, 0, 3);
  cv::Sobel(smooth, gy, CV_32F, 0, 1, 3);
  const cv::Mat jxx = Blur(gx.mul(gx), 2.0), jxy = Blur(gx.mul(gy), 2.0),
                jyy = Blur(gy.mul(gy), 2.0);
  p->orientation_hist.assign(12, 0.0);
  for (int y = 0; y < skeleton.rows; ++y)
    for (int x = 0; x < skeleton.cols; ++x) {
      if (!skeleton.at<uchar>(y, x)) continue;
      double angle =
          0.5 * std::atan2(2.0 * jxy.at<float>(y, x), jxx.at<float>(y, x) - jyy.at<float>(y, x)) +
          M_PI / 2;
      angle = std::fmod(angle + M_PI, M_PI);
      p->orientation_hist[std::clamp(int(angle / M_PI * 12), 0, 11)] += 1.0 / skeleton_pixels;
    }
}

}  // namespace

bool ProfileOptions::IsValid(std::string* why) const {
  if (height_px < 32 || height_px > 4096) {
    if (why) *why = "profile.height_px must be between 32 and 4096";
    return false;
  }
  return true;
}

const std::vector<ProfileStatistic>& ProfileStatistics() { return kStatistics; }

int SetFigureMask(const cv::Mat& mask, int erode_px, ProfileRegion* region) {
  region->figure_mask = mask.clone();
  if (erode_px > 0)
    cv::erode(
        mask, region->figure_mask,
        cv::getStructuringElement(cv::MORPH_ELLIPSE, cv::Size(2 * erode_px + 1, 2 * erode_px + 1)));
  std::vector<cv::Point> covered;
  cv::findNonZero(region->figure_mask, covered);
  if (region->rect.area() <= 0 && !covered.empty()) {
    cv::Rect box = cv::boundingRect(covered);
    const int margin = int(0.08 * std::max(box.width, box.height));
    box =
        cv::Rect(box.x - margin, box.y - margin, box.width + 2 * margin, box.height + 2 * margin) &
        cv::Rect(0, 0, mask.cols, mask.rows);
    region->rect = cv::Rect2d(box);
  }
  return int(covered.size());
}

StyleProfile ComputeProfile(const cv::Mat& rgb, const ProfileRegion& region,
                            const std::string& source, const ProfileOptions& options) {
  std::string why;
  if (!options.IsValid(&why)) throw InputError(why);
  if (rgb.empty() || rgb.type() != CV_32FC3) throw InputError(source + ": not an RGB image");
  if (!cv::checkRange(rgb)) throw InputError(source + ": the image has NaN or infinite pixels");
  if (!region.figure_mask.empty() && region.figure_mask.size() != rgb.size())
    throw InputError(source + ": the figure mask's size differs from the image's");
  StyleProfile p;
  p.source = source;
  const cv::Rect2d whole(0, 0, rgb.cols, rgb.rows);
  const cv::Rect box =
      CheckedRect(region.rect.area() > 0 ? region.rect : whole, rgb, "crop", source);
  for (const glm::dvec2& q : region.polygon)
    if (!std::isfinite(q.x) || !std::isfinite(q.y) || q.x < -0.5 || q.y < -0.5 ||
        q.x > rgb.cols + 0.5 || q.y > rgb.rows + 0.5)
      throw InputError(source + ": the figure polygon leaves the " + std::to_string(rgb.cols) +
                       "x" + std::to_string(rgb.rows) + " image");

  if (!region.polygon.empty()) {
    double twice_area = 0;
    for (size_t i = 0; i < region.polygon.size(); ++i) {
      const glm::dvec2 &a = region.polygon[i], &b = region.polygon[(i + 1) % region.polygon.size()];
      twice_area += a.x * b.y - b.x * a.y;
    }
    if (region.polygon.size() < 3 || std::abs(twice_area) < 2.0)
      throw InputError(source + ": the figure polygon has no area");
  }
  // The figure in image pixels.
  cv::Mat figure_full(rgb.size(), CV_8UC1, cv::Scalar(0));
  if (region.polygon.size() >= 3) {
    std::vector<cv::Point> points;
    for (const glm::dvec2& q : region.polygon)
      points.emplace_back(int(std::lround(q.x)), int(std::lround(q.y)));
    cv::fillPoly(figure_full, std::vector<std::vector<cv::Point>>{points}, cv::Scalar(255));
  } else {
    figure_full(box).setTo(255);
  }
  if (!region.figure_mask.empty()) figure_full &= region.figure_mask;

  // The paper.
  std::optional<cv::Rect> patch;
  if (region.paper_rect) patch = CheckedRect(*region.paper_rect, rgb, "paper patch", source);
  if (region.paper_tone) {
    if (!(*region.paper_tone >= 0 && *region.paper_tone <= 1))
      throw InputError(source + ": the paper tone must be in [0, 1]");
    p.paper = *region.paper_tone;
    p.paper_rgb = glm::dvec3(p.paper);
    p.paper_source = "value";
  } else if (region.paper_outside_figure) {
    if (region.figure_mask.empty())
      throw InputError(source + ": the paper outside the figure needs a figure mask");
    cv::Mat near;
    cv::dilate(region.figure_mask, near, cv::Mat(), cv::Point(-1, -1), 4);
    const cv::Mat outside = near == 0;
    if (cv::countNonZero(outside) < 64)
      throw InputError(source + ": the figure mask leaves no paper around the figure");
    std::vector<cv::Mat> channels;
    cv::split(rgb, channels);
    for (int c = 0; c < 3; ++c) p.paper_rgb[c] = stats::Quantile(Values(channels[c], outside), 0.5);
    p.paper = stats::Quantile(Values(LumaOf(rgb), outside), 0.5);
    p.paper_source = "outside the figure";
  } else if (patch) {
    std::vector<cv::Mat> channels;
    cv::split(rgb(*patch), channels);
    const cv::Mat all(patch->size(), CV_8UC1, cv::Scalar(255));
    for (int c = 0; c < 3; ++c) p.paper_rgb[c] = stats::Quantile(Values(channels[c], all), 0.5);
    p.paper = stats::Quantile(Values(LumaOf(rgb(*patch)), all), 0.5);
    p.paper_source = "patch";
  } else {
    // The figure is left out of the sheet's estimate unless it is the whole sheet.
    const bool figure_is_sheet = cv::countNonZero(figure_full) > 0.5 * rgb.total();
    const PaperEstimate e = EstimatePaper(rgb, figure_is_sheet ? cv::Mat() : figure_full);
    p.paper = e.luma, p.paper_rgb = e.rgb, p.paper_confidence = e.confidence;
    p.paper_source = "estimated";
    if (e.flat_pixels < 200) {
      p.warnings.push_back("the sheet has too few flat pixels (" + std::to_string(e.flat_pixels) +
                           ") to estimate its paper tone; give a blank-paper patch");
    } else if (e.confidence < 0.3) {
      p.warnings.push_back("the paper tone " + FormatFixed(e.luma, 3) +
                           " is a doubtful estimate (only " + FormatFixed(100 * e.confidence, 0) +
                           "% of the sheet's flat pixels lie near it); give a blank-paper patch");
    } else if (e.uneven) {
      p.paper_confidence = std::min(p.paper_confidence, 0.5);
      p.warnings.push_back("the paper tone " + FormatFixed(e.luma, 3) +
                           " is doubtful: the sheet's flat paper ranges from " +
                           FormatFixed(e.uneven->first, 3) + " to " +
                           FormatFixed(e.uneven->second, 3) +
                           " across it; give a blank-paper patch near the figure");
    } else if (e.rival) {
      p.paper_confidence = std::min(p.paper_confidence, 0.5);
      p.warnings.push_back(
          "the paper tone is doubtful: the sheet's flat pixels have two "
          "common tones, " +
          FormatFixed(e.luma, 3) + " (used) and " + FormatFixed(*e.rival, 3) +
          "; give a blank-paper patch");
    }
  }

  // The crop at the common scale.
  p.scale = double(options.height_px) / box.height;
  const cv::Size size(std::max(8, int(std::lround(box.width * p.scale))), options.height_px);
  p.rgb = Resized(rgb(box), size, false);
  cv::min(cv::max(p.rgb, 0.0), 1.0, p.rgb);
  p.figure = Resized(figure_full(box), size, true);
  p.figure_pixels = size_t(cv::countNonZero(p.figure));
  if (p.figure_pixels < 64) throw InputError(source + ": the figure is empty");
  const cv::Mat luma = LumaOf(p.rgb);
  const cv::Mat tone = luma - p.paper;
  auto& s = p.stats;

  // Illumination.
  const std::vector<float> t = Values(tone, p.figure);
  s["tone_p5"] = stats::Quantile(t, 0.05);
  s["tone_p50"] = stats::Quantile(t, 0.5);
  s["tone_p95"] = stats::Quantile(t, 0.95);
  s["tone_p99"] = stats::Quantile(t, 0.99);
  s["white_tail"] = s["tone_p99"] - s["tone_p95"];
  s["tone_asymmetry"] = (s["tone_p95"] - s["tone_p50"]) - (s["tone_p50"] - s["tone_p5"]);
  s["tone_extreme_asymmetry"] =
      (s["tone_p99"] - s["tone_p50"]) - (s["tone_p50"] - stats::Quantile(t, 0.01));
  {
    double mean = 0, m2 = 0, m3 = 0;
    for (float v : t) mean += v;
    mean /= t.size();
    for (float v : t) m2 += (v - mean) * (v - mean), m3 += (v - mean) * (v - mean) * (v - mean);
    m2 /= t.size(), m3 /= t.size();
    s["tone_skewness"] = m2 > 1e-12 ? m3 / std::pow(m2, 1.5) : 0.0;
  }
  std::vector<size_t> bins(100, 0);
  size_t dark = 0, light = 0;
  for (float v : t) {
    ++bins[std::clamp(int((v + 1.0f) / 0.02f), 0, 99)];
    dark += v<-0.1f, light += v> 0.1f;
  }
  s["fullest_bin_share"] = double(*std::max_element(bins.begin(), bins.end())) / t.size();
  s["dark_fraction"] = double(dark) / t.size();
  s["light_fraction"] = double(light) / t.size();
  {
    std::vector<cv::Mat> c;
    cv::split(p.rgb, c);
    cv::Mat max_c = cv::max(cv::max(c[0], c[1]), c[2]), min_c = cv::min(cv::min(c[0], c[1]), c[2]);
    const cv::Mat chroma_abs = max_c - min_c;
    const double dark_limit = s["tone_p5"], light_limit = s["tone_p95"];
    const std::vector<float> dark_chroma = Values(chroma_abs, p.figure & (tone <= dark_limit)),
                             light_chroma = Values(chroma_abs, p.figure & (tone >= light_limit));
    s["light_dark_chroma"] =
        dark_chroma.empty() || light_chroma.empty()
            ? kNan
            : stats::Quantile(light_chroma, 0.5) - stats::Quantile(dark_chroma, 0.5);
    const cv::Mat washed = p.figure & (tone < -0.05f);
    const cv::Mat chroma = (c[0] - c[2]) / (c[0] + c[1] + c[2] + 1e-3);
    const std::vector<float> warm = Values(chroma, washed);
    const glm::dvec3& q = p.paper_rgb;
    s["wash_warmth"] = warm.size() < 30
                           ? kNan
                           : stats::Quantile(warm, 0.5) - (q.r - q.b) / (q.r + q.g + q.b + 1e-3);
  }

  // Strokes, dark and white.
  const cv::Mat element =
      cv::getStructuringElement(cv::MORPH_RECT, cv::Size(kTopHatSize, kTopHatSize));
  cv::Mat black_hat, white_hat;
  cv::morphologyEx(luma, black_hat, cv::MORPH_BLACKHAT, element, cv::Point(-1, -1), 1,
                   cv::BORDER_REFLECT);
  cv::morphologyEx(luma, white_hat, cv::MORPH_TOPHAT, element, cv::Point(-1, -1), 1,
                   cv::BORDER_REFLECT);
  p.dark_strokes = (black_hat > kStrokeContrast) & p.figure;
  p.white_strokes = (white_hat > kStrokeContrast) & p.figure;
  s["dark_stroke_density"] = double(cv::countNonZero(p.dark_strokes)) / p.figure_pixels;
  s["white_stroke_density"] = double(cv::countNonZero(p.white_strokes)) / p.figure_pixels;
  AddStrokeStats(p.dark_strokes, tone, luma, &p);
  AddStrokeShape("white", p.white_strokes, &p);
  // The heightening against the pen.
  const double dd = s["dark_stroke_density"], wd = s["white_stroke_density"];
  const bool both = dd >= kEstablishedStrokeDensity && wd >= kEstablishedStrokeDensity;
  const double dl = s["dark_stroke_length_p90"], wl = s["white_stroke_length_p90"];
  s["white_dark_length_log"] = both ? std::log(wl / dl) : kNan;
  if (both) {
    const double wc = stats::Quantile(Values(white_hat, p.white_strokes), 0.5),
                 dc = stats::Quantile(Values(black_hat, p.dark_strokes), 0.5);
    s["white_dark_contrast_log"] = std::log(wc / dc);
  } else {
    s["white_dark_contrast_log"] = kNan;
  }
  s["white_dark_density_log"] = both ? std::log(wd / dd) : kNan;

  // Texture of the figure.
  const std::vector<float> y = Values(luma, p.figure);
  const double brightest = stats::Quantile(y, 0.97);
  const cv::Mat top = p.figure & (luma >= brightest);
  const int top_n = cv::countNonZero(top);
  s["bright_in_strokes"] =
      top_n < 10 ? kNan : double(cv::countNonZero(top & p.white_strokes)) / top_n;
  // How much of the tone's departure from the paper is fine structure (strokes) rather than
  // a smooth gradation, above and below the paper.
  const cv::Mat high_pass = luma - Blur(luma, 3.0);
  auto hf_share = [&](const cv::Mat& where) {
    if (cv::countNonZero(where) < 30) return kNan;
    cv::Mat w;
    where.convertTo(w, CV_32F, 1.0 / 255.0);
    const double hf = cv::sum(high_pass.mul(high_pass).mul(w))[0];
    const double all = cv::sum(tone.mul(tone).mul(w))[0];
    return std::min(1.0, hf / std::max(all, 1e-12));
  };
  s["highlight_hf_share"] = hf_share(p.figure & (tone > 0.06f));
  s["shadow_hf_share"] = hf_share(p.figure & (tone < -0.06f));
  s["figure_hf_sd"] = Sd(luma - Blur(luma, 1.0), p.figure);

  // Texture of the blank paper, at the same scale: the patch, or the flat paper-toned pixels
  // around the figure.
  if (patch && !region.paper_tone) {
    const cv::Size patch_size(std::max(8, int(std::lround(patch->width * p.scale))),
                              std::max(8, int(std::lround(patch->height * p.scale))));
    const cv::Mat patch_luma = LumaOf(Resized(rgb(*patch), patch_size, false));
    AddPaperTexture(patch_luma, cv::Mat(patch_size, CV_8UC1, cv::Scalar(255)), &p);
    AddDrawingFeatures(p.rgb, p.figure, p.paper_rgb, patch_luma, &p.stats);
  } else {
    const cv::Rect around =
        cv::Rect(box.x - box.width / 2, box.y - box.height / 2, 2 * box.width, 2 * box.height) &
        cv::Rect(0, 0, rgb.cols, rgb.rows);
    const cv::Size around_size(std::max(8, int(std::lround(around.width * p.scale))),
                               std::max(8, int(std::lround(around.height * p.scale))));
    const cv::Mat around_luma = LumaOf(Resized(rgb(around), around_size, false));
    const cv::Mat outside = Resized(figure_full(around), around_size, true) == 0;
    const cv::Mat paper_like = outside & (cv::abs(Blur(around_luma, 2.0) - p.paper) < 0.04);
    AddPaperTexture(around_luma, paper_like, &p);
    AddDrawingFeatures(p.rgb, p.figure, p.paper_rgb, cv::Mat(), &p.stats);
    p.stats["sheet_tooth"] = p.stats["paper_grain_sd"];  // the same measure, on the paper around
  }
  for (std::string& w : p.warnings) w = source + ": " + w;
  for (const std::string& w : p.warnings) Warn(w);
  return p;
}

nlohmann::json ProfileToJson(const StyleProfile& p) {
  using nlohmann::json;
  json stats = json::object(), about = json::object();
  for (const ProfileStatistic& st : kStatistics) {
    const double v = p.stats.count(st.name) ? p.stats.at(st.name) : kNan;
    stats[st.name] = std::isfinite(v) ? json(v) : json(nullptr);
    about[st.name] = st.about;
  }
  for (const DrawingFeature& f : DrawingFeatures()) {
    const double v = p.stats.count(f.name) ? p.stats.at(f.name) : kNan;
    stats[f.name] = std::isfinite(v) ? json(v) : json(nullptr);
    about[f.name] = f.about;
  }
  about["orientation_hist"] = kOrientationAbout;
  about["paper"] =
      "luma of the blank paper: the median of a given patch, a given value, or "
      "the mode of the sheet's flat pixels outside the figure";
  return json{{"source", p.source},
              {"paper",
               {{"luma", p.paper},
                {"rgb", {p.paper_rgb.r, p.paper_rgb.g, p.paper_rgb.b}},
                {"source", p.paper_source},
                {"confidence", p.paper_confidence}}},
              {"paper_confidence", p.paper_confidence},
              {"warnings", p.warnings},
              {"scale", p.scale},
              {"figure_pixels", p.figure_pixels},
              {"stats", stats},
              {"orientation_hist", p.orientation_hist},
              {"about", about}};
}

}  // namespace campelo
