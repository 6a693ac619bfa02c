#include "calibrate/media_calibration.h"

#include <algorithm>
#include <cmath>
#include <opencv2/imgproc.hpp>

#include "core/color.h"
#include "core/image.h"
#include "core/stats.h"
#include "render/sheet/paper_texture.h"
#include "render/style/style_schema.h"

namespace campelo {
namespace {

cv::Mat RegionMask(const Scan& scan, const std::vector<ToneRegion>& regions,
                   std::initializer_list<const char*> labels) {
  cv::Mat m = cv::Mat::zeros(scan.brightness.size(), CV_8UC1);
  for (const ToneRegion& r : regions) {
    if (std::none_of(labels.begin(), labels.end(), [&](const char* l) { return r.label == l; }))
      continue;
    std::vector<cv::Point> points;
    for (const glm::dvec2& p : r.polygon)
      points.emplace_back(int(std::lround(p.x)), int(std::lround(p.y)));
    cv::fillPoly(m, std::vector<std::vector<cv::Point>>{points}, cv::Scalar(255));
  }
  return m;
}

double MaskedSd(const cv::Mat& values, const cv::Mat& mask) {
  cv::Scalar mean, sd;
  cv::meanStdDev(values, mean, sd, mask);
  return sd[0];
}

// The sheet's texture is measured at the reference height (the scan's height taken as the
// render's, as the line width is): the tooth as the sd of (Y − blur σ 8), its whole fine energy
// whatever its feature size, and the mottle as the sd of (blur σ 8).
constexpr double kTextureSigma = 8.0;

void TextureSds(const cv::Mat& y, const cv::Mat& mask, double* tooth, double* mottle) {
  cv::Mat low;
  cv::GaussianBlur(y, low, cv::Size(0, 0), kTextureSigma);
  *tooth = MaskedSd(y - low, mask);
  *mottle = MaskedSd(low, mask);
}

// The sd the renderer's own sheet shows per unit of each key, measured the same way: the tooth
// alone (grain 0.1) and the mottle alone (mottle 0.1) at the reference scale.
struct TextureResponse {
  double grain = 0, mottle = 0;
};
TextureResponse MeasureTextureResponse() {
  TextureResponse r;
  for (const bool grain : {true, false}) {
    PaperStyle p;
    p.grain = grain ? 0.1f : 0.0f;
    p.mottle = grain ? 0.0f : 0.1f;
    p.edge_darkening = p.foxing = 0;
    constexpr int kSize = 512;
    Image factors;
    MakePaperTexture(p, 1.0f, kSize, kSize, {}, &factors);
    cv::Mat y(kSize, kSize, CV_32FC1);
    for (int i = 0; i < kSize * kSize; ++i)
      y.at<float>(i / kSize, i % kSize) = factors.pixels[size_t(i) * factors.channels];
    double tooth = 0, mottle = 0;
    TextureSds(y, cv::Mat(y.size(), CV_8UC1, cv::Scalar(255)), &tooth, &mottle);
    (grain ? r.grain : r.mottle) = (grain ? tooth : mottle) / 0.1;
  }
  return r;
}

}  // namespace

MediaCalibration CalibrateMedia(const Scan& scan, const std::vector<ToneRegion>& regions,
                                const cv::Mat& line_mask, const ToneCalibration& tones,
                                const Style& base) {
  MediaCalibration m;
  const cv::Mat& y = scan.brightness;
  const double paper = tones.paper_brightness;
  cv::Mat usable(y.size(), CV_8UC1, cv::Scalar(255));
  if (!line_mask.empty()) {
    cv::Mat near_lines;
    cv::dilate(line_mask, near_lines, cv::Mat(), cv::Point(-1, -1), 2);
    usable.setTo(0, near_lines);
  }
  cv::Mat smooth;
  cv::GaussianBlur(y, smooth, cv::Size(0, 0), 2.0);
  cv::Mat paper_mask, wash_mask, lit_mask;
  if (!regions.empty()) {
    paper_mask = RegionMask(scan, regions, {"paper"});
    wash_mask = RegionMask(scan, regions, {"darkest"});
    lit_mask = RegionMask(scan, regions, {"light", "specular"});
  } else {
    paper_mask = cv::abs(smooth - paper) < 0.03;
    cv::erode(paper_mask, paper_mask, cv::Mat(), cv::Point(-1, -1), 3);
    wash_mask = y < paper - 0.06;
    lit_mask = smooth > paper + 0.06;
  }
  paper_mask &= usable, wash_mask &= usable;
  m.pixels_paper = cv::countNonZero(paper_mask);
  m.pixels_wash = cv::countNonZero(wash_mask);
  m.pixels_lit = cv::countNonZero(lit_mask);

  // Wash: the darkest tenth of the washed pixels, channel by channel over the paper's colour.
  m.wash_depth = base.wash.depth;
  m.wash_color = base.wash.color;
  if (m.pixels_wash >= 50) {
    // Smoothed first: the wash's colour, not the sheet's tooth (which would bias the darkest
    // tenth darker).
    cv::Mat rgb_smooth;
    cv::GaussianBlur(scan.rgb, rgb_smooth, cv::Size(0, 0), 2.0);
    std::vector<std::pair<float, cv::Vec3f>> washed;
    for (int r = 0; r < y.rows; ++r)
      for (int c = 0; c < y.cols; ++c)
        if (wash_mask.at<uchar>(r, c))
          washed.emplace_back(smooth.at<float>(r, c), rgb_smooth.at<cv::Vec3f>(r, c));
    std::sort(washed.begin(), washed.end(),
              [](const auto& a, const auto& b) { return a.first < b.first; });
    const size_t n = std::max<size_t>(1, washed.size() / 10);
    for (int k = 0; k < 3; ++k) {
      std::vector<float> ratios;
      for (size_t i = 0; i < n; ++i)
        ratios.push_back(washed[i].second[k] / std::max(tones.paper_color[k], 1e-3f));
      m.deepest_ratio[k] = std::clamp(float(stats::Quantile(ratios, 0.5)), 0.0f, 1.0f);
    }
    // paper × (1 − depth (1 − colour)) = deepest: keep the preset's depth unless the deepest
    // channel needs more pigment than it can give.
    const float absorbed =
        1.0f - std::min({m.deepest_ratio.r, m.deepest_ratio.g, m.deepest_ratio.b});
    m.wash_depth = std::clamp(std::max(base.wash.depth, absorbed / 0.9f), 0.05f, 1.0f);
    for (int k = 0; k < 3; ++k)
      m.wash_color[k] = std::clamp(1.0f - (1.0f - m.deepest_ratio[k]) / m.wash_depth, 0.0f, 1.0f);
  }

  // Paper: tooth and mottle, relative to the paper's brightness, over the renderer's response.
  m.grain = base.paper.grain, m.mottle = base.paper.mottle;
  if (m.pixels_paper >= 200 && paper > 0.02) {
    const double to_reference = base.lines.reference_height_px / double(y.rows);
    cv::Mat y_ref = y, mask_ref = paper_mask;
    if (std::abs(to_reference - 1.0) > 0.05) {
      const cv::Size size(std::max(16, int(std::lround(y.cols * to_reference))),
                          std::max(16, int(std::lround(y.rows * to_reference))));
      cv::resize(y, y_ref, size, 0, 0, to_reference < 1 ? cv::INTER_AREA : cv::INTER_LINEAR);
      cv::resize(paper_mask, mask_ref, size, 0, 0, cv::INTER_NEAREST);
    }
    // Away from the mask's edge, where the blur would mix in the figure.
    cv::erode(mask_ref, mask_ref, cv::Mat(), cv::Point(-1, -1), 4);
    if (cv::countNonZero(mask_ref) >= 100) {
      TextureSds(y_ref, mask_ref, &m.paper_grain_sd, &m.paper_mottle_sd);
      const TextureResponse response = MeasureTextureResponse();
      m.grain = float(ClampToStyleRange("paper.grain", m.paper_grain_sd / paper / response.grain));
      m.mottle =
          float(ClampToStyleRange("paper.mottle", m.paper_mottle_sd / paper / response.mottle));
    }
  }

  // Heightening: white strokes (white top-hat 7×7 > 0.07) over the lit pixels. The renderer's
  // seeds are a Poisson process of density density/spacing², each stroke covering about
  // length × width, so at full light a share 1 − exp(−density · length · width / spacing²).
  m.heightening_density = base.heightening.density;
  if (m.pixels_lit >= 50) {
    cv::Mat tophat;
    cv::morphologyEx(y, tophat, cv::MORPH_TOPHAT,
                     cv::getStructuringElement(cv::MORPH_RECT, cv::Size(7, 7)));
    const cv::Mat strokes = (tophat > 0.07f) & lit_mask;
    m.white_stroke_share = double(cv::countNonZero(strokes)) / double(m.pixels_lit);
    const HeighteningStyle& h = base.heightening;
    const double per_seed =
        double(h.length_px) * h.width_px / (double(h.spacing_px) * h.spacing_px);
    const double share = std::min(m.white_stroke_share, 0.95);
    m.heightening_density =
        float(ClampToStyleRange("heightening.density", -std::log(1.0 - share) / per_seed));
  }
  return m;
}

}  // namespace campelo
