#include "evaluate/drawing_features.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <opencv2/imgproc.hpp>

#include "core/color.h"
#include "core/mat_image.h"
#include "core/stats.h"

namespace campelo {

namespace {

constexpr double kNan = std::numeric_limits<double>::quiet_NaN();
constexpr int kLevels = 4;        // pyramid levels: 256, 128, 64, 32 px high at the profile scale
constexpr int kOrientations = 4;  // 0°, 45°, 90°, 135°
// A mark: this far from the paper's luma (about the tooth of the coarsest shared sheets, well
// above the finest).
constexpr float kMarkContrast = 0.06f;

const std::vector<DrawingFeature> kFeatures = {
    {"ps_energy_0", "texture",
     "log10 of the mean energy (sum over 4 orientations of |complex Gabor|^2, wavelength 4 px) "
     "of the figure's luma at the finest scale (256 px high): blank paper is low, noise high"},
    {"ps_energy_1", "texture", "the same at half the scale (128 px high)"},
    {"ps_energy_2", "texture", "the same at a quarter of the scale (64 px high)"},
    {"ps_energy_3", "texture", "the same at an eighth of the scale (32 px high)"},
    {"ps_energy_floor_0", "texture",
     "log10 of the 10th percentile over the figure of the finest scale's energy: the paper's "
     "tooth and the scan's grain seen through the media; a clean digital picture's flat areas "
     "are far lower"},
    {"ps_fine_coarse_log", "texture",
     "ps_energy_0 - ps_energy_2: how much of the structure is fine marks rather than broad "
     "modelling (a blurred copy is low, noise high)"},
    {"ps_anisotropy_0", "texture",
     "mean over the figure, weighted by energy, of (max - min)/sum of the four orientations' "
     "locally averaged magnitudes at the finest scale: parallel hatching is high, noise and "
     "stipple low"},
    {"ps_anisotropy_1", "texture", "the same at half the scale"},
    {"ps_anisotropy_2", "texture", "the same at a quarter of the scale"},
    {"ps_kurtosis_0", "texture",
     "log of the kurtosis of the real Gabor responses at the finest scale, pooled over "
     "orientations: sparse strokes are high, Gaussian noise log 3"},
    {"ps_kurtosis_1", "texture", "the same at half the scale"},
    {"ps_kurtosis_2", "texture", "the same at a quarter of the scale"},
    {"ps_cross_scale_0", "texture",
     "correlation over the figure of the magnitude at the finest scale (reduced) with that at "
     "the next coarser scale: edges and strokes persist across scales, noise does not"},
    {"ps_cross_scale_1", "texture", "the same between half and a quarter of the scale"},
    {"ps_cross_scale_2", "texture", "the same between a quarter and an eighth of the scale"},
    {"luma_skewness", "texture", "skewness of the figure's luma"},
    {"luma_kurtosis_log", "texture", "log of the kurtosis of the figure's luma"},
    {"luma_spread", "texture", "p98 - p2 of the figure's luma: the drawing's range of values"},
    {"light_marks_coverage", "marks",
     "share of the figure more than 0.06 above the paper's luma (the white heightening)"},
    {"dark_marks_coverage", "marks",
     "share of the figure more than 0.06 below the paper's luma (pen, wash, chalk)"},
    {"light_marks_massing", "marks",
     "(coverage of light marks on the lit half - on the shade half) / (their sum + 0.02); the lit "
     "half is where the crop's own tone field (luma blurred by 10% of its height) is above its "
     "median: white massed on the lit planes is near 1, strewn near 0"},
    {"dark_marks_massing", "marks",
     "the same for dark marks on the shade half: the shadows massed"},
    {"light_marks_coherence", "marks",
     "mean structure-tensor coherence ((l1 - l2)/(l1 + l2))^2 at the light marks' pixels "
     "(gradients smoothed over 2 px): hatching in parallel sets is high"},
    {"dark_marks_coherence", "marks", "the same at the dark marks' pixels"},
    {"light_marks_directions", "marks",
     "entropy (0..1) of the structure tensor's direction at the light marks' pixels, 8 bins "
     "weighted by coherence: hatching at one angle is low, sets crossing at several angles "
     "higher"},
    {"dark_marks_directions", "marks", "the same at the dark marks' pixels"},
    {"dark_accent_depth", "marks",
     "1st percentile of the figure's luma minus the paper's: how deep the darkest accents go"},
    {"contour_dark_share", "contour",
     "share of the figure's rim (3 px inside its boundary) that is a dark mark"},
    {"contour_lost_in_light", "contour",
     "dark share of the rim on the shade half minus that on the lit half: a contour found in "
     "the shade and lost in the light is positive, a closed even outline near 0"},
    {"sheet_luma", "sheet", "the paper's luma (absolute)"},
    {"sheet_a", "sheet", "the paper's CIELAB a* / 100 (green - red)"},
    {"sheet_b", "sheet", "the paper's CIELAB b* / 100 (blue - yellow)"},
    {"sheet_tooth", "sheet",
     "sd of the blank paper's luma minus its Gaussian blur (sigma 1.5 px): the paper's tooth "
     "(the patch, or the flat paper-toned pixels around the figure: paper_grain_sd)"},
    {"sheet_chroma", "sheet", "the paper's CIELAB chroma / 100: how saturated the sheet is"},
    {"dark_marks_db", "sheet",
     "CIELAB b* / 100 of the darkest 5% of the figure minus the paper's: brown and black media "
     "are warmer or more neutral than a blue sheet, their inverse bluer"},
    {"dark_marks_da", "sheet", "the same for a* (red chalk, bistre are positive)"},
    {"light_marks_db", "sheet",
     "CIELAB b* / 100 of the brightest 5% of the figure minus the paper's: white gouache and "
     "chalk are neutral"},
    {"dark_marks_b", "sheet",
     "CIELAB b* / 100 of the darkest 5% of the figure (absolute): ink, bistre and chalk are "
     "brown, black or red, never blue"},
    {"light_marks_b", "sheet",
     "CIELAB b* / 100 of the brightest 5% of the figure (absolute): white gouache and chalk "
     "are neutral or warm; the inverse of a brown ink is blue"},
    {"light_marks_chroma", "sheet",
     "CIELAB chroma / 100 of the brightest 5% of the figure: white media are nearly neutral"},
};

std::vector<float> Values(const cv::Mat& image, const cv::Mat& mask) {
  return MaskedValues(image, mask);
}

double Moment(const std::vector<float>& v, int k, double mean) {
  double m = 0;
  for (float x : v) m += std::pow(x - mean, k);
  return v.empty() ? kNan : m / double(v.size());
}

double Mean(const std::vector<float>& v) {
  double m = 0;
  for (float x : v) m += x;
  return v.empty() ? kNan : m / double(v.size());
}

double Correlation(const cv::Mat& a, const cv::Mat& b, const cv::Mat& mask) {
  const std::vector<float> x = Values(a, mask), y = Values(b, mask);
  if (x.size() < 16) return kNan;
  const double mx = Mean(x), my = Mean(y);
  double sxy = 0, sxx = 0, syy = 0;
  for (size_t i = 0; i < x.size(); ++i)
    sxy += (x[i] - mx) * (y[i] - my), sxx += (x[i] - mx) * (x[i] - mx),
        syy += (y[i] - my) * (y[i] - my);
  return sxx > 1e-20 && syy > 1e-20 ? sxy / std::sqrt(sxx * syy) : 0.0;
}

cv::Mat ReducedMask(const cv::Mat& mask, cv::Size size) {
  cv::Mat m;
  cv::resize(mask, m, size, 0, 0, cv::INTER_AREA);
  return m > 200;
}

// One pyramid level's complex Gabor responses: real parts and magnitudes per orientation.
struct Band {
  std::vector<cv::Mat> real, magnitude;
  cv::Mat energy;  // Σ magnitude²
};

Band GaborBand(const cv::Mat& luma) {
  constexpr double kWavelength = 4.0, kSigma = 0.56 * kWavelength;
  const cv::Size ksize(13, 13);
  Band band;
  band.energy = cv::Mat::zeros(luma.size(), CV_32F);
  for (int k = 0; k < kOrientations; ++k) {
    const double theta = CV_PI * k / kOrientations;
    cv::Mat even = cv::getGaborKernel(ksize, kSigma, theta, kWavelength, 1.0, 0, CV_32F);
    cv::Mat odd = cv::getGaborKernel(ksize, kSigma, theta, kWavelength, 1.0, CV_PI / 2, CV_32F);
    even -= cv::mean(even)[0];  // no response to a flat field
    const double norm = cv::norm(even, cv::NORM_L1);
    even /= norm, odd /= cv::norm(odd, cv::NORM_L1);
    cv::Mat re, im, mag;
    cv::filter2D(luma, re, CV_32F, even, cv::Point(-1, -1), 0, cv::BORDER_REFLECT);
    cv::filter2D(luma, im, CV_32F, odd, cv::Point(-1, -1), 0, cv::BORDER_REFLECT);
    cv::magnitude(re, im, mag);
    band.energy += mag.mul(mag);
    band.real.push_back(re);
    band.magnitude.push_back(mag);
  }
  return band;
}

// CIELAB of an sRGB colour: L in 0..100, a and b about −100..100.
cv::Vec3f Lab(const cv::Vec3f& rgb) {
  cv::Mat one(1, 1, CV_32FC3, cv::Scalar(rgb[0], rgb[1], rgb[2]));
  cv::Mat lab;
  cv::cvtColor(one, lab, cv::COLOR_RGB2Lab);
  return lab.at<cv::Vec3f>(0, 0);
}

// Mean RGB of the pixels of mask.
cv::Vec3f MeanColour(const cv::Mat& rgb, const cv::Mat& mask) {
  const cv::Scalar m = cv::mean(rgb, mask);
  return cv::Vec3f(float(m[0]), float(m[1]), float(m[2]));
}

}  // namespace

const std::vector<DrawingFeature>& DrawingFeatures() { return kFeatures; }

void AddDrawingFeatures(const cv::Mat& rgb, const cv::Mat& figure, const glm::dvec3& paper,
                        const cv::Mat& paper_patch_luma, std::map<std::string, double>* stats) {
  auto& s = *stats;
  for (const DrawingFeature& f : kFeatures) s[f.name] = kNan;
  cv::Mat luma = LumaOf(rgb);
  const double paper_luma = Luma(float(paper.r), float(paper.g), float(paper.b));

  // The oriented pyramid.
  std::vector<Band> bands;
  std::vector<cv::Mat> masks;
  cv::Mat level = luma.clone();
  for (int l = 0; l < kLevels; ++l) {
    const cv::Mat mask = l == 0 ? figure > 0 : ReducedMask(figure, level.size());
    bands.push_back(GaborBand(level));
    masks.push_back(mask);
    if (level.rows < 16 || level.cols < 16) break;
    cv::pyrDown(level, level);
  }
  for (size_t l = 0; l < bands.size(); ++l) {
    const std::string n = std::to_string(l);
    if (cv::countNonZero(masks[l]) < 16) continue;
    s["ps_energy_" + n] = std::log10(cv::mean(bands[l].energy, masks[l])[0] + 1e-9);
    if (l == 0)
      s["ps_energy_floor_0"] =
          std::log10(stats::Quantile(Values(bands[0].energy, masks[0]), 0.1) + 1e-9);
    if (l >= 3) continue;
    // Orientation dominance of the locally averaged magnitudes.
    std::vector<cv::Mat> local(kOrientations);
    for (int k = 0; k < kOrientations; ++k)
      cv::GaussianBlur(bands[l].magnitude[k], local[k], cv::Size(), 2.0);
    cv::Mat hi = local[0].clone(), lo = local[0].clone(), sum = local[0].clone();
    for (int k = 1; k < kOrientations; ++k)
      hi = cv::max(hi, local[k]), lo = cv::min(lo, local[k]), sum += local[k];
    cv::Mat dominance;
    cv::divide(hi - lo, sum + 1e-6, dominance);
    cv::Mat masked_weight = sum.clone();
    masked_weight.setTo(0, masks[l] == 0);
    const double weight = cv::sum(masked_weight)[0];
    s["ps_anisotropy_" + n] =
        weight > 1e-12 ? cv::sum(dominance.mul(masked_weight))[0] / weight : kNan;
    std::vector<float> re;
    for (int k = 0; k < kOrientations; ++k) {
      const std::vector<float> v = Values(bands[l].real[k], masks[l]);
      re.insert(re.end(), v.begin(), v.end());
    }
    const double mean = Mean(re), m2 = Moment(re, 2, mean), m4 = Moment(re, 4, mean);
    s["ps_kurtosis_" + n] = m2 > 1e-14 ? std::log(m4 / (m2 * m2)) : kNan;
    if (l + 1 < bands.size()) {
      cv::Mat fine_mag, coarse_mag;
      cv::sqrt(bands[l].energy, fine_mag);
      cv::sqrt(bands[l + 1].energy, coarse_mag);
      cv::resize(fine_mag, fine_mag, coarse_mag.size(), 0, 0, cv::INTER_AREA);
      s["ps_cross_scale_" + n] = Correlation(fine_mag, coarse_mag, masks[l + 1]);
    }
  }
  if (std::isfinite(s["ps_energy_0"]) && std::isfinite(s["ps_energy_2"]))
    s["ps_fine_coarse_log"] = s["ps_energy_0"] - s["ps_energy_2"];

  // The values.
  const std::vector<float> y = Values(luma, figure);
  if (y.size() < 16) return;
  {
    const double mean = Mean(y), m2 = Moment(y, 2, mean);
    if (m2 > 1e-12) {
      s["luma_skewness"] = Moment(y, 3, mean) / std::pow(m2, 1.5);
      s["luma_kurtosis_log"] = std::log(Moment(y, 4, mean) / (m2 * m2));
    }
    s["luma_spread"] = stats::Quantile(y, 0.98) - stats::Quantile(y, 0.02);
    s["dark_accent_depth"] = stats::Quantile(y, 0.01) - paper_luma;
  }

  // Where the marks go: the crop's own tone field splits the figure into lit and shade halves.
  const cv::Mat tone = luma - paper_luma;
  const cv::Mat light = (tone > kMarkContrast) & figure, dark = (tone < -kMarkContrast) & figure;
  cv::Mat field;
  cv::GaussianBlur(luma, field, cv::Size(), 0.1 * luma.rows);
  const double field_median = stats::Quantile(Values(field, figure), 0.5);
  const cv::Mat lit = figure & (field >= field_median), shade = figure & (field < field_median);
  const double n_fig = double(y.size());
  const double n_lit = std::max(1, cv::countNonZero(lit)),
               n_shade = std::max(1, cv::countNonZero(shade));
  s["light_marks_coverage"] = cv::countNonZero(light) / n_fig;
  s["dark_marks_coverage"] = cv::countNonZero(dark) / n_fig;
  auto massing = [&](const cv::Mat& marks, const cv::Mat& home, double n_home, const cv::Mat& away,
                     double n_away) {
    const double a = cv::countNonZero(marks & home) / n_home,
                 b = cv::countNonZero(marks & away) / n_away;
    return (a - b) / (a + b + 0.02);
  };
  s["light_marks_massing"] = massing(light, lit, n_lit, shade, n_shade);
  s["dark_marks_massing"] = massing(dark, shade, n_shade, lit, n_lit);

  // Stroke organisation: structure-tensor coherence at the marks.
  {
    cv::Mat gx, gy;
    cv::Sobel(luma, gx, CV_32F, 1, 0, 3);
    cv::Sobel(luma, gy, CV_32F, 0, 1, 3);
    cv::Mat jxx = gx.mul(gx), jyy = gy.mul(gy), jxy = gx.mul(gy);
    for (cv::Mat* j : {&jxx, &jyy, &jxy}) cv::GaussianBlur(*j, *j, cv::Size(), 2.0);
    cv::Mat diff = jxx - jyy, root, coherence;
    cv::sqrt(diff.mul(diff) + 4 * jxy.mul(jxy), root);
    cv::divide(root, jxx + jyy + 1e-6, coherence);
    coherence = coherence.mul(coherence);
    cv::Mat angle(luma.size(), CV_32F);
    for (int r = 0; r < luma.rows; ++r)
      for (int q = 0; q < luma.cols; ++q)
        angle.at<float>(r, q) =
            0.5f * std::atan2(2 * jxy.at<float>(r, q), jxx.at<float>(r, q) - jyy.at<float>(r, q));
    // Normalised entropy of the coherence-weighted directions at `marks` (8 bins over 180°).
    auto directions = [&](const cv::Mat& marks) {
      std::vector<double> bins(8, 0.0);
      double total = 0;
      for (int r = 0; r < luma.rows; ++r)
        for (int q = 0; q < luma.cols; ++q) {
          if (!marks.at<uchar>(r, q)) continue;
          const double a = angle.at<float>(r, q) + CV_PI / 2;  // 0..π
          const double w = coherence.at<float>(r, q);
          bins[std::clamp(int(a / CV_PI * 8), 0, 7)] += w, total += w;
        }
      if (total <= 1e-9) return kNan;
      double h = 0;
      for (double b : bins)
        if (b > 0) h -= (b / total) * std::log(b / total);
      return h / std::log(8.0);
    };
    if (cv::countNonZero(light) >= 30) {
      s["light_marks_coherence"] = cv::mean(coherence, light)[0];
      s["light_marks_directions"] = directions(light);
    }
    if (cv::countNonZero(dark) >= 30) {
      s["dark_marks_coherence"] = cv::mean(coherence, dark)[0];
      s["dark_marks_directions"] = directions(dark);
    }
  }

  // The contour: the rim just inside the figure's boundary.
  {
    cv::Mat inner;
    cv::erode(figure, inner, cv::getStructuringElement(cv::MORPH_ELLIPSE, cv::Size(7, 7)));
    const cv::Mat rim = figure & (inner == 0);
    const int n_rim = cv::countNonZero(rim);
    if (n_rim >= 30 && cv::countNonZero(inner) > 0) {
      s["contour_dark_share"] = cv::countNonZero(rim & dark) / double(n_rim);
      const double lit_rim = std::max(1, cv::countNonZero(rim & lit)),
                   shade_rim = std::max(1, cv::countNonZero(rim & shade));
      s["contour_lost_in_light"] = cv::countNonZero(rim & dark & shade) / shade_rim -
                                   cv::countNonZero(rim & dark & lit) / lit_rim;
    }
  }

  // The sheet and the media in absolute colour.
  const cv::Vec3f paper_lab = Lab(cv::Vec3f(float(paper.r), float(paper.g), float(paper.b)));
  s["sheet_luma"] = paper_luma;
  s["sheet_a"] = paper_lab[1] / 100.0;
  s["sheet_b"] = paper_lab[2] / 100.0;
  s["sheet_chroma"] = std::hypot(paper_lab[1], paper_lab[2]) / 100.0;
  if (!paper_patch_luma.empty() && paper_patch_luma.rows >= 8 && paper_patch_luma.cols >= 8) {
    cv::Mat blurred;
    cv::GaussianBlur(paper_patch_luma, blurred, cv::Size(), 1.5);
    cv::Scalar mean, sd;
    cv::meanStdDev(paper_patch_luma - blurred, mean, sd);
    s["sheet_tooth"] = sd[0];
  }
  const double p5 = stats::Quantile(y, 0.05), p95 = stats::Quantile(y, 0.95);
  const cv::Mat darkest = figure & (luma <= p5), brightest = figure & (luma >= p95);
  if (cv::countNonZero(darkest) >= 10 && cv::countNonZero(brightest) >= 10) {
    const cv::Vec3f d = Lab(MeanColour(rgb, darkest)), b = Lab(MeanColour(rgb, brightest));
    s["dark_marks_db"] = (d[2] - paper_lab[2]) / 100.0;
    s["dark_marks_da"] = (d[1] - paper_lab[1]) / 100.0;
    s["light_marks_db"] = (b[2] - paper_lab[2]) / 100.0;
    s["dark_marks_b"] = d[2] / 100.0;
    s["light_marks_b"] = b[2] / 100.0;
    s["light_marks_chroma"] = std::hypot(b[1], b[2]) / 100.0;
  }
}

}  // namespace campelo
