#include "render/exemplar/exemplar_guides.h"

#include <algorithm>
#include <opencv2/imgproc.hpp>
#include <vector>

#include "core/color.h"

namespace campelo {
namespace {

// The structure tensor J = G_σ * (∇L ∇Lᵀ) over a few hatching intervals. Its anisotropy
// (λ1 − λ2) = |(Jxx − Jyy, 2Jxy)| points along the gradient's doubled angle; the strokes run
// across the gradient, hence the sign. Dividing by the trace plus a floor of the contrast a
// stroke has (4% of the paper's value per pixel) gives the coherence where strokes are and
// fades it to zero on the tooth of bare paper.
cv::Mat MarkOrientation(const cv::Mat& luma, float figure_height_px, float paper) {
  cv::Mat gx, gy;
  cv::Scharr(luma, gx, CV_32F, 1, 0, 1 / 32.0, 0, cv::BORDER_REPLICATE);
  cv::Scharr(luma, gy, CV_32F, 0, 1, 1 / 32.0, 0, cv::BORDER_REPLICATE);
  cv::Mat jxx = gx.mul(gx), jyy = gy.mul(gy), jxy = gx.mul(gy);
  const double sigma = std::clamp(figure_height_px / 60.0, 1.5, 10.0);
  for (cv::Mat* j : {&jxx, &jyy, &jxy})
    cv::GaussianBlur(*j, *j, cv::Size(), sigma, sigma, cv::BORDER_REPLICATE);
  const float floor = (0.04f * paper) * (0.04f * paper);
  cv::Mat out(luma.size(), CV_32FC2);
  for (int y = 0; y < luma.rows; ++y) {
    const float *a = jxx.ptr<float>(y), *b = jyy.ptr<float>(y), *c = jxy.ptr<float>(y);
    cv::Vec2f* o = out.ptr<cv::Vec2f>(y);
    for (int x = 0; x < luma.cols; ++x) {
      const float norm = a[x] + b[x] + floor;
      o[x] = cv::Vec2f(-(a[x] - b[x]) / norm, -2 * c[x] / norm);
    }
  }
  return out;
}

}  // namespace

MarkGuides EstimateMarkGuides(const cv::Mat& rgb, const cv::Mat& figure, float figure_height_px,
                              const glm::vec3& paper_rgb) {
  MarkGuides g;
  g.paper_rgb = paper_rgb;
  g.paper_luma = std::max(0.02f, Luma(paper_rgb));
  const float paper = g.paper_luma, headroom = std::max(0.02f, 1 - paper);
  cv::Mat luma(rgb.size(), CV_32FC1);
  for (int y = 0; y < rgb.rows; ++y) {
    const cv::Vec3f* p = rgb.ptr<cv::Vec3f>(y);
    float* l = luma.ptr<float>(y);
    for (int x = 0; x < rgb.cols; ++x) l[x] = Luma(p[x][0], p[x][1], p[x][2]);
  }
  cv::Mat wash(rgb.size(), CV_32FC1), white(rgb.size(), CV_32FC1), tone(rgb.size(), CV_32FC1);
  for (int y = 0; y < rgb.rows; ++y) {
    const float* l = luma.ptr<float>(y);
    float *w = wash.ptr<float>(y), *h = white.ptr<float>(y), *t = tone.ptr<float>(y);
    for (int x = 0; x < rgb.cols; ++x) {
      w[x] = std::clamp((paper - l[x]) / paper, 0.0f, 1.0f);
      h[x] = std::clamp((l[x] - paper) / headroom, 0.0f, 1.0f);
      t[x] = l[x] - paper;
    }
  }
  // About one hatching interval at a head's scale, so that the guides say how much wash or white
  // lies here, not where each stroke is: the strokes are what the exemplar supplies.
  const double sigma = std::clamp(figure_height_px / 110.0, 1.0, 12.0);
  cv::GaussianBlur(wash, g.wash, cv::Size(), sigma, sigma, cv::BORDER_REPLICATE);
  cv::GaussianBlur(white, g.white, cv::Size(), sigma, sigma, cv::BORDER_REPLICATE);
  const double wide = std::clamp(figure_height_px / 25.0, 2.0, 48.0);
  cv::GaussianBlur(tone, g.tone, cv::Size(), wide, wide, cv::BORDER_REPLICATE);
  // Thin dark marks: the closing minus the picture, over a window of a pen line's width or two.
  const int k = std::clamp(int(std::lround(figure_height_px / 90.0)) * 2 + 1, 3, 15);
  cv::Mat closed;
  cv::morphologyEx(luma, closed, cv::MORPH_CLOSE,
                   cv::getStructuringElement(cv::MORPH_ELLIPSE, cv::Size(k, k)));
  cv::Mat line = (closed - luma) / paper;
  cv::min(line, 1.0, line);
  cv::GaussianBlur(line, g.line, cv::Size(), 1.0, 1.0, cv::BORDER_REPLICATE);
  cv::GaussianBlur(figure, g.figure, cv::Size(), 1.5, 1.5, cv::BORDER_REPLICATE);
  // Inside the figure only: a render's outline is the most coherent mark it has, and would ask
  // for the drawing's strokes along it on the bare sheet outside.
  g.orientation = MarkOrientation(luma, figure_height_px, paper);
  for (int y = 0; y < rgb.rows; ++y) {
    cv::Vec2f* o = g.orientation.ptr<cv::Vec2f>(y);
    const float* f = g.figure.ptr<float>(y);
    for (int x = 0; x < rgb.cols; ++x) o[x] *= f[x];
  }
  return g;
}

glm::vec3 MedianColour(const cv::Mat& rgb, const cv::Mat& where) {
  std::vector<float> channel[3];
  for (int y = 0; y < rgb.rows; ++y) {
    const cv::Vec3f* p = rgb.ptr<cv::Vec3f>(y);
    const uint8_t* m = where.ptr<uint8_t>(y);
    for (int x = 0; x < rgb.cols; ++x)
      if (m[x])
        for (int c = 0; c < 3; ++c) channel[c].push_back(p[x][c]);
  }
  if (channel[0].size() < 16) return glm::vec3(-1.0f);
  glm::vec3 out;
  for (int c = 0; c < 3; ++c) {
    std::vector<float>& v = channel[c];
    std::nth_element(v.begin(), v.begin() + v.size() / 2, v.end());
    out[c] = v[v.size() / 2];
  }
  return out;
}

void MatchDistribution(const cv::Mat& source, const cv::Mat& source_where, cv::Mat* target,
                       const cv::Mat& target_where) {
  std::vector<float> from, to;
  for (int y = 0; y < source.rows; ++y)
    for (int x = 0; x < source.cols; ++x)
      if (source_where.at<uint8_t>(y, x)) from.push_back(source.at<float>(y, x));
  for (int y = 0; y < target->rows; ++y)
    for (int x = 0; x < target->cols; ++x)
      if (target_where.at<uint8_t>(y, x)) to.push_back(target->at<float>(y, x));
  if (from.size() < 16 || to.size() < 16) return;
  std::sort(from.begin(), from.end());
  std::sort(to.begin(), to.end());
  // Each target value goes to the source's value at the same rank (ties: the mean rank).
  for (int y = 0; y < target->rows; ++y)
    for (int x = 0; x < target->cols; ++x) {
      if (!target_where.at<uint8_t>(y, x)) continue;
      float& v = target->at<float>(y, x);
      const auto [lo, hi] = std::equal_range(to.begin(), to.end(), v);
      const double rank = (double(lo - to.begin()) + double(hi - to.begin())) / 2 / to.size();
      const double at = std::clamp(rank, 0.0, 1.0) * (from.size() - 1);
      const size_t i = size_t(at);
      const double t = at - i;
      v = float(from[i] + t * (from[std::min(i + 1, from.size() - 1)] - from[i]));
    }
}

}  // namespace campelo
