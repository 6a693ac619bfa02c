#include "render/exemplar/by_example.h"

#include <tbb/parallel_for.h>

#include <algorithm>
#include <cmath>
#include <opencv2/imgproc.hpp>

#include "core/color.h"
#include "core/error.h"
#include "core/format.h"
#include "core/timer.h"
#include "render/exemplar/exemplar_guides.h"

namespace campelo {
namespace {

std::string RectText(const PixelRect& r) {
  return std::to_string(r.x0) + "," + std::to_string(r.y0) + "," + std::to_string(r.x1 - r.x0) +
         "," + std::to_string(r.y1 - r.y0);
}

Image CropOf(const Image& scan, const PixelRect& r) {
  Image out(r.x1 - r.x0, r.y1 - r.y0, 3);
  for (int y = r.y0; y < r.y1; ++y)
    for (int x = r.x0; x < r.x1; ++x) {
      const glm::vec3 c = scan.Rgb(x, y);
      float* o = &out.At(x - r.x0, y - r.y0);
      o[0] = c.r, o[1] = c.g, o[2] = c.b;
    }
  return out;
}

cv::Mat ToRgbMat(const Image& image) {
  cv::Mat m(image.height, image.width, CV_32FC3);
  for (int y = 0; y < image.height; ++y)
    for (int x = 0; x < image.width; ++x) {
      const glm::vec3 c = image.Rgb(x, y);
      // A crop made in memory may hold anything; NaN would poison the medians' ordering.
      auto unit = [](float v) { return std::isfinite(v) ? std::clamp(v, 0.0f, 1.0f) : 0.0f; };
      m.at<cv::Vec3f>(y, x) = cv::Vec3f(unit(c.r), unit(c.g), unit(c.b));
    }
  return m;
}

Image FromRgbMat(const cv::Mat& m) {
  Image out(m.cols, m.rows, 3);
  for (int y = 0; y < m.rows; ++y)
    for (int x = 0; x < m.cols; ++x) {
      const cv::Vec3f c = m.at<cv::Vec3f>(y, x);
      for (int k = 0; k < 3; ++k) out.At(x, y, k) = c[k];
    }
  return out;
}

cv::Mat PolygonMask(const std::vector<glm::vec2>& polygon, int w, int h) {
  cv::Mat mask(h, w, CV_8UC1, cv::Scalar(polygon.empty() ? 255 : 0));
  if (!polygon.empty()) {
    std::vector<cv::Point> points;
    for (const glm::vec2& p : polygon)
      points.emplace_back(int(std::lround(p.x)), int(std::lround(p.y)));
    cv::fillPoly(mask, std::vector<std::vector<cv::Point>>{points}, cv::Scalar(255));
  }
  return mask;
}

int MaskHeight(const cv::Mat& mask) {
  int top = mask.rows, bottom = -1;
  for (int y = 0; y < mask.rows; ++y)
    if (cv::countNonZero(mask.row(y))) top = std::min(top, y), bottom = y;
  return bottom >= top ? bottom - top + 1 : 0;
}

cv::Mat Resized(const cv::Mat& m, cv::Size size) {
  if (m.size() == size) return m.clone();
  cv::Mat out;
  cv::resize(m, out, size, 0, 0, size.width < m.cols ? cv::INTER_AREA : cv::INTER_LINEAR);
  return out;
}

cv::Size Scaled(cv::Size s, double f) {
  return {std::max(1, int(std::lround(s.width * f))), std::max(1, int(std::lround(s.height * f)))};
}

// A guide as a grey picture for --passes (shares in [0, 1]; tone about the paper at 0.5).
Image GuidePicture(const cv::Mat& guide, float offset) {
  Image out(guide.cols, guide.rows, 3);
  for (int y = 0; y < guide.rows; ++y)
    for (int x = 0; x < guide.cols; ++x) {
      const float v = std::clamp(guide.at<float>(y, x) + offset, 0.0f, 1.0f);
      for (int k = 0; k < 3; ++k) out.At(x, y, k) = v;
    }
  return out;
}

void AddGuidePictures(const std::string& side, const MarkGuides& g,
                      std::vector<std::pair<std::string, Image>>* pictures) {
  pictures->emplace_back(side + "_wash.png", GuidePicture(g.wash, 0));
  pictures->emplace_back(side + "_white.png", GuidePicture(g.white, 0));
  pictures->emplace_back(side + "_line.png", GuidePicture(g.line, 0));
  pictures->emplace_back(side + "_figure.png", GuidePicture(g.figure, 0));
  pictures->emplace_back(side + "_tone.png", GuidePicture(g.tone, 0.5f));
}

// The final vote weighs each patch by its centre's distance from the pixel (Gaussian, σ about a
// synthesis pixel): a plain mean over the patch's 25 predictions blurs a drawing's 1–2 px pen
// lines wherever neighbouring patches disagree by a pixel.
constexpr float kVoteFalloff = 0.5f;  // exp(−d²·k): σ = 1 synthesis pixel

struct Weights {
  float style, wash, white, line, figure, tone, orientation;
};

// One side's features: the style (RGB), the five guides and the orientation, each times √weight,
// into a window of `out` at (x0, y0). The source side adds the orientation's lift inside its
// figure (patch_synthesis.h); the target's stays 0.
void PackFeatures(const cv::Mat& rgb, const MarkGuides& g, const Weights& w, int x0, int y0,
                  bool source_side, FeatureImage* out) {
  const float ws = std::sqrt(w.style), ww = std::sqrt(w.wash), wh = std::sqrt(w.white),
              wl = std::sqrt(w.line), wf = std::sqrt(w.figure), wt = std::sqrt(w.tone),
              wo = std::sqrt(w.orientation);
  for (int y = 0; y < rgb.rows; ++y)
    for (int x = 0; x < rgb.cols; ++x) {
      float* f = out->At(x0 + x, y0 + y);
      const cv::Vec3f c = rgb.at<cv::Vec3f>(y, x);
      const cv::Vec2f o = g.orientation.at<cv::Vec2f>(y, x);
      f[0] = ws * c[0], f[1] = ws * c[1], f[2] = ws * c[2];
      f[3] = ww * g.wash.at<float>(y, x);
      f[4] = wh * g.white.at<float>(y, x);
      f[5] = wl * g.line.at<float>(y, x);
      f[6] = wf * g.figure.at<float>(y, x);
      f[7] = wt * g.tone.at<float>(y, x);
      f[8] = wo * o[0], f[9] = wo * o[1];
      const float inside = g.figure.at<float>(y, x);
      f[10] = source_side
                  ? wo * std::sqrt(std::max(0.0f, inside * inside - o[0] * o[0] - o[1] * o[1]))
                  : 0;
    }
}

// A piece of the source canvas: a picture, its guides, where a patch may lie, and for each pixel
// the position of the exemplar (as it lies) that it shows.
struct SourcePiece {
  cv::Mat rgb;  // CV_32FC3
  MarkGuides guides;
  cv::Mat usable;  // CV_8UC1
  cv::Mat shows;   // CV_64FC2, sub-pixel when turned; (−1, −1) for none (the blank paper patch)
};

// The exemplar turned by `degrees` about its centre onto a canvas that holds it whole. Its guides
// are read from the turned picture by the same estimator, so its orientation is the turned
// marks' own; pixels less than a pixel from the crop's edge are not usable (bilinear reads there
// mix in the reflected border).
SourcePiece TurnedExemplar(const cv::Mat& rgb, const cv::Mat& figure, double degrees,
                           float figure_height_px, const glm::vec3& paper) {
  const cv::Point2f centre(rgb.cols / 2.0f, rgb.rows / 2.0f);
  cv::Mat turn = cv::getRotationMatrix2D(centre, degrees, 1.0);
  const cv::Rect2f box =
      cv::RotatedRect(cv::Point2f(), cv::Size2f(float(rgb.cols), float(rgb.rows)), float(degrees))
          .boundingRect2f();
  const cv::Size size(int(std::ceil(box.width)), int(std::ceil(box.height)));
  turn.at<double>(0, 2) += size.width / 2.0 - centre.x;
  turn.at<double>(1, 2) += size.height / 2.0 - centre.y;
  SourcePiece piece;
  cv::warpAffine(rgb, piece.rgb, turn, size, cv::INTER_LINEAR, cv::BORDER_REFLECT101);
  cv::Mat turned_figure;
  cv::warpAffine(figure, turned_figure, turn, size, cv::INTER_LINEAR, cv::BORDER_CONSTANT);
  piece.guides = EstimateMarkGuides(piece.rgb, turned_figure, figure_height_px, paper);
  cv::Mat back;
  cv::invertAffineTransform(turn, back);
  piece.usable = cv::Mat(size, CV_8UC1, cv::Scalar(0));
  piece.shows = cv::Mat(size, CV_64FC2, cv::Scalar(-1, -1));
  for (int y = 0; y < size.height; ++y)
    for (int x = 0; x < size.width; ++x) {
      const double u =
          back.at<double>(0, 0) * x + back.at<double>(0, 1) * y + back.at<double>(0, 2);
      const double v =
          back.at<double>(1, 0) * x + back.at<double>(1, 1) * y + back.at<double>(1, 2);
      if (u < 0.5 || v < 0.5 || u > rgb.cols - 1.5 || v > rgb.rows - 1.5) continue;
      piece.usable.at<uint8_t>(y, x) = 1;
      piece.shows.at<cv::Vec2d>(y, x) = cv::Vec2d(u, v);
    }
  return piece;
}

// The exemplar's blank sheet: the median of its paper patch, else of the crop more than 2 px
// outside its figure; x < 0 when neither has enough pixels.
glm::vec3 ExemplarPaper(const cv::Mat& rgb, const cv::Mat& figure, const cv::Mat& paper_rgb) {
  if (!paper_rgb.empty())
    return MedianColour(paper_rgb, cv::Mat(paper_rgb.size(), CV_8UC1, cv::Scalar(255)));
  cv::Mat outside;
  cv::erode(~figure, outside, cv::Mat(), cv::Point(-1, -1), 2);
  return MedianColour(rgb, outside);
}

cv::Mat Above(const cv::Mat& figure, float t) {
  cv::Mat out;
  cv::compare(figure, t, out, cv::CMP_GT);
  return out;
}

}  // namespace

void CheckExemplar(Exemplar* e) {
  const std::string& src = e->source;
  if (e->rgb.width < kMinExemplarPx || e->rgb.height < kMinExemplarPx)
    throw FileError(src, "--rect: the exemplar is " + std::to_string(e->rgb.width) + "x" +
                             std::to_string(e->rgb.height) + " pixels; it needs at least " +
                             std::to_string(kMinExemplarPx) + " on each side");
  for (const glm::vec2& p : e->figure)
    if (!(p.x >= -0.5f && p.y >= -0.5f && p.x <= e->rgb.width + 0.5f &&
          p.y <= e->rgb.height + 0.5f))
      throw FileError(src, "--polygon: the point " + ShortestDecimal(p.x) + "," +
                               ShortestDecimal(p.y) + " (crop pixels) lies outside the crop");
  if (!e->paper.pixels.empty() && (e->paper.width < 8 || e->paper.height < 8))
    throw FileError(src, "--paper: the blank paper patch needs at least 8x8 pixels");
  const int longer = std::max(e->rgb.width, e->rgb.height);
  if (longer > kMaxExemplarSidePx) {
    const double f = double(kMaxExemplarSidePx) / longer;
    const cv::Mat m = Resized(ToRgbMat(e->rgb), Scaled({e->rgb.width, e->rgb.height}, f));
    e->notes.push_back("the exemplar (" + std::to_string(e->rgb.width) + "x" +
                       std::to_string(e->rgb.height) + ") was scaled to " + std::to_string(m.cols) +
                       "x" + std::to_string(m.rows) + " pixels, the most drawing by example reads");
    for (glm::vec2& p : e->figure) p *= float(f);
    if (!e->paper.pixels.empty() && e->paper.width * f >= 8 && e->paper.height * f >= 8)
      e->paper =
          FromRgbMat(Resized(ToRgbMat(e->paper), Scaled({e->paper.width, e->paper.height}, f)));
    e->rgb = FromRgbMat(m);
  }
  const cv::Mat rgb = ToRgbMat(e->rgb);
  const cv::Mat figure = PolygonMask(e->figure, rgb.cols, rgb.rows);
  if (cv::countNonZero(figure) < kMinExemplarPx * 4)
    throw FileError(src, "--polygon: the figure covers under " +
                             std::to_string(kMinExemplarPx * 4) + " pixels of the crop");
  if (e->paper.pixels.empty() && cv::countNonZero(figure) > 0.97 * figure.total())
    throw FileError(src,
                    "the crop has no blank paper around the figure: give --paper x,y,w,h "
                    "(a patch of bare sheet) or a --polygon inside the crop");
  // A figure of blank paper carries no marks to copy: under 2% of it lies 0.08 or more from
  // the paper's value (the tooth of a sheet stays within a few hundredths).
  const glm::vec3 paper =
      ExemplarPaper(rgb, figure, e->paper.pixels.empty() ? cv::Mat() : ToRgbMat(e->paper));
  if (paper.x < 0)
    throw FileError(src, "no blank paper found around the figure: give --paper x,y,w,h");
  const float paper_luma = Luma(paper);
  size_t marked = 0, total = 0;
  for (int y = 0; y < rgb.rows; ++y)
    for (int x = 0; x < rgb.cols; ++x) {
      if (!figure.at<uint8_t>(y, x)) continue;
      const cv::Vec3f c = rgb.at<cv::Vec3f>(y, x);
      ++total;
      marked += std::abs(Luma(c[0], c[1], c[2]) - paper_luma) >= 0.08f;
    }
  if (marked < 0.02 * total)
    throw FileError(src, "--rect: the figure is blank paper (" +
                             FormatFixed(100.0 * marked / std::max<size_t>(total, 1), 1) +
                             "% of it marked): crop a drawn figure");
}

Exemplar LoadExemplar(const ExemplarCrop& crop) {
  const Image scan = ReadImage(crop.path);
  const PixelRect whole{0, 0, scan.width, scan.height};
  auto inside = [&](const PixelRect& r) {
    return r.x0 >= 0 && r.y0 >= 0 && r.x1 <= scan.width && r.y1 <= scan.height && !r.Empty();
  };
  const PixelRect rect = crop.rect.value_or(whole);
  if (!inside(rect))
    throw FileError(crop.path, "--rect " + RectText(rect) + " leaves the " +
                                   std::to_string(scan.width) + "x" + std::to_string(scan.height) +
                                   " scan");
  Exemplar e;
  e.source = crop.path;
  e.rgb = CropOf(scan, rect);
  for (const glm::dvec2& p : crop.polygon) {
    if (!(p.x >= rect.x0 - 0.5 && p.y >= rect.y0 - 0.5 && p.x <= rect.x1 + 0.5 &&
          p.y <= rect.y1 + 0.5))
      throw FileError(crop.path, "--polygon: the point " + ShortestDecimal(p.x) + "," +
                                     ShortestDecimal(p.y) + " lies outside --rect " +
                                     RectText(rect));
    e.figure.emplace_back(float(p.x - rect.x0), float(p.y - rect.y0));
  }
  if (crop.paper_rect) {
    if (!inside(*crop.paper_rect))
      throw FileError(crop.path, "--paper " + RectText(*crop.paper_rect) + " leaves the " +
                                     std::to_string(scan.width) + "x" +
                                     std::to_string(scan.height) + " scan");
    e.paper = CropOf(scan, *crop.paper_rect);
  }
  CheckExemplar(&e);
  return e;
}

ByExampleResult RenderByExample(const Image& drawn, const GBuffer& gbuffer,
                                const Exemplar& exemplar, const ExemplarStyle& style,
                                const glm::vec3& paper_colour, uint32_t seed, const Image* lines,
                                float lines_dark, const ExemplarCoherence* previous) {
  Stopwatch clock, total_clock;
  ByExampleResult result;
  PatchSynthesisOptions synth;
  synth.patch_px = style.patch_px, synth.levels = style.levels;
  synth.iterations = style.iterations, synth.uniformity = style.uniformity, synth.seed = seed;
  std::string why;
  if (!synth.IsValid(&why)) throw InputError(why);
  const int w = drawn.width, h = drawn.height;

  // The render: its picture and its figure's coverage.
  const cv::Mat target_rgb = ToRgbMat(drawn);
  cv::Mat target_figure(h, w, CV_8UC1);
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x) target_figure.at<uint8_t>(y, x) = gbuffer.Covered(x, y) ? 255 : 0;
  const int target_height = MaskHeight(target_figure);
  if (target_height == 0) throw InputError("drawing by example: the render shows no figure");

  cv::Mat exemplar_rgb = ToRgbMat(exemplar.rgb);
  cv::Mat exemplar_figure = PolygonMask(exemplar.figure, exemplar_rgb.cols, exemplar_rgb.rows);
  cv::Mat paper_rgb = exemplar.paper.pixels.empty() ? cv::Mat() : ToRgbMat(exemplar.paper);
  const int exemplar_height = std::max(1, MaskHeight(exemplar_figure));

  // The synthesis scale: the smaller picture's, neither side resampled up.
  const double asked = target_height * double(style.mark_scale) / exemplar_height;
  const double ratio = std::min(asked, double(style.max_magnification));
  if (asked > ratio * 1.01)
    result.notes.push_back("marks at " + FormatFixed(ratio / asked * style.mark_scale, 2) +
                           " of the exemplar's size relative to the figure: its " +
                           std::to_string(exemplar_height) + " px figure would be enlarged " +
                           FormatFixed(asked, 1) + "x (exemplar.max_magnification " +
                           ShortestDecimal(style.max_magnification) + ")");
  cv::Mat work_rgb = target_rgb, work_figure = target_figure;
  if (ratio > 1) {
    const cv::Size size = Scaled({w, h}, 1 / ratio);
    work_rgb = Resized(target_rgb, size);
    cv::Mat f;
    target_figure.convertTo(f, CV_32FC1, 1 / 255.0);
    work_figure = Above(Resized(f, size), 0.5f);
  } else if (ratio < 1) {
    const cv::Size size = Scaled(exemplar_rgb.size(), ratio);
    if (std::min(size.width, size.height) < 2 * style.patch_px)
      throw InputError("drawing by example: at this size the exemplar would be " +
                       std::to_string(size.width) + "x" + std::to_string(size.height) +
                       " pixels; render larger or lower exemplar.mark_scale");
    exemplar_rgb = Resized(exemplar_rgb, size);
    exemplar_figure = Above(Resized(exemplar_figure, size), 127);
    if (!paper_rgb.empty()) {
      const cv::Size ps = Scaled(paper_rgb.size(), ratio);
      paper_rgb =
          std::min(ps.width, ps.height) > style.patch_px ? Resized(paper_rgb, ps) : cv::Mat();
    }
  }
  const double synthesis_scale = std::max(1.0, ratio);  // render pixels per synthesis pixel
  const float figure_px = float(std::max(MaskHeight(work_figure), 1));

  // The papers: the exemplar's patch or the crop around its figure; the render's blank sheet.
  const glm::vec3 exemplar_paper = ExemplarPaper(exemplar_rgb, exemplar_figure, paper_rgb);
  if (exemplar_paper.x < 0)
    throw FileError(exemplar.source,
                    "no blank paper found around the figure: give --paper x,y,w,h");
  cv::Mat target_outside;
  cv::erode(~work_figure, target_outside, cv::Mat(), cv::Point(-1, -1), 2);
  glm::vec3 target_paper = MedianColour(work_rgb, target_outside);
  if (target_paper.x < 0) target_paper = paper_colour;

  // One estimator on both sides.
  cv::Mat ef, tf;
  exemplar_figure.convertTo(ef, CV_32FC1, 1 / 255.0);
  work_figure.convertTo(tf, CV_32FC1, 1 / 255.0);
  const float exemplar_figure_px = float(MaskHeight(exemplar_figure));
  MarkGuides eg = EstimateMarkGuides(exemplar_rgb, ef, exemplar_figure_px, exemplar_paper);
  MarkGuides tg = EstimateMarkGuides(work_rgb, tf, figure_px, target_paper);
  // The render's values take the drawing's distribution inside the figure.
  for (auto [from, to] : {std::pair{&eg.wash, &tg.wash}, std::pair{&eg.white, &tg.white},
                          std::pair{&eg.tone, &tg.tone}})
    MatchDistribution(*from, exemplar_figure, to, work_figure);

  // The source canvas: the crop as it lies, its turned copies (exemplar.rotations), and the
  // blank paper patch, side by side past gaps no patch spans, each piece its own label.
  std::vector<SourcePiece> pieces(1);
  pieces[0].rgb = exemplar_rgb, pieces[0].guides = eg;
  pieces[0].usable = cv::Mat(exemplar_rgb.size(), CV_8UC1, cv::Scalar(1));
  pieces[0].shows = cv::Mat(exemplar_rgb.size(), CV_64FC2);
  for (int y = 0; y < exemplar_rgb.rows; ++y)
    for (int x = 0; x < exemplar_rgb.cols; ++x)
      pieces[0].shows.at<cv::Vec2d>(y, x) = cv::Vec2d(x, y);
  const int rotations = std::clamp(style.rotations, 1, 12);  // a style built in memory
  for (int k = 1; k < rotations; ++k)
    pieces.push_back(TurnedExemplar(exemplar_rgb, ef, 180.0 * k / rotations, exemplar_figure_px,
                                    exemplar_paper));
  if (!paper_rgb.empty()) {
    SourcePiece paper;
    paper.rgb = paper_rgb;
    paper.guides = EstimateMarkGuides(paper_rgb, cv::Mat(paper_rgb.size(), CV_32FC1, cv::Scalar(0)),
                                      figure_px, exemplar_paper);
    paper.usable = cv::Mat(paper_rgb.size(), CV_8UC1, cv::Scalar(1));
    paper.shows = cv::Mat(paper_rgb.size(), CV_64FC2, cv::Scalar(-1, -1));
    pieces.push_back(std::move(paper));
  }
  const int gap = style.patch_px + 1;
  int canvas_w = 0, canvas_h = 0;
  std::vector<int> piece_x;
  for (const SourcePiece& p : pieces) {
    piece_x.push_back(canvas_w ? canvas_w + gap : 0);
    canvas_w = piece_x.back() + p.rgb.cols, canvas_h = std::max(canvas_h, p.rgb.rows);
  }
  const Weights weights{style.style_weight,      style.wash_weight,   style.white_weight,
                        style.line_weight,       style.figure_weight, style.tone_weight,
                        style.orientation_weight};
  FeatureImage source(canvas_w, canvas_h);
  std::vector<uint8_t> labels(size_t(canvas_w) * canvas_h, 0);
  std::vector<cv::Vec2d> shows(labels.size(), cv::Vec2d(-1, -1));
  // The turned copies share the occupancy of the exemplar pixels they show (the nearest); the
  // paper counts for itself.
  std::vector<int32_t> shown(2 * labels.size(), -1);
  cv::Mat canvas_rgb(canvas_h, canvas_w, CV_32FC3, cv::Scalar(0, 0, 0));
  for (size_t k = 0; k < pieces.size(); ++k) {
    const SourcePiece& p = pieces[k];
    const int x0 = piece_x[k];
    PackFeatures(p.rgb, p.guides, weights, x0, 0, true, &source);
    p.rgb.copyTo(canvas_rgb(cv::Rect(x0, 0, p.rgb.cols, p.rgb.rows)));
    for (int y = 0; y < p.rgb.rows; ++y)
      for (int x = 0; x < p.rgb.cols; ++x) {
        if (!p.usable.at<uint8_t>(y, x)) continue;
        const size_t j = size_t(y) * canvas_w + x0 + x;
        labels[j] = uint8_t(k + 1), shows[j] = p.shows.at<cv::Vec2d>(y, x);
        if (shows[j][0] >= 0)
          shown[2 * j] = int32_t(std::lround(shows[j][0])),
                    shown[2 * j + 1] = int32_t(std::lround(shows[j][1]));
      }
  }
  synth.shown = &shown;
  FeatureImage target(work_rgb.cols, work_rgb.rows);
  PackFeatures(work_rgb, tg, weights, 0, 0, false, &target);

  // A turntable's next frame: each synthesis pixel starts from the patch the previous frame
  // had where this pixel's surface point was; the sheet keeps its own.
  NearestField seed_field;
  if (previous && previous->field.width == work_rgb.cols &&
      previous->field.height == work_rgb.rows &&
      std::abs(previous->synthesis_scale - synthesis_scale) < 1e-6) {
    const NearestField& before = previous->field;
    seed_field = before;
    const float sc = float(synthesis_scale);
    for (int y = 0; y < seed_field.height; ++y)
      for (int x = 0; x < seed_field.width; ++x) {
        const int fx = std::clamp(int((x + 0.5f) * sc), 0, w - 1);
        const int fy = std::clamp(int((y + 0.5f) * sc), 0, h - 1);
        if (!gbuffer.Covered(fx, fy)) continue;
        const glm::vec3 p = previous->camera.Project(gbuffer.Position(fx, fy));
        const int px = int(std::floor(p.x / sc)), py = int(std::floor(p.y / sc));
        if (p.z <= 0 || px < 0 || py < 0 || px >= before.width || py >= before.height) continue;
        const size_t i = size_t(y) * seed_field.width + x, j = size_t(py) * before.width + px;
        seed_field.x[i] = before.x[j], seed_field.y[i] = before.y[j];
      }
    synth.initial = &seed_field;
    synth.finest_iterations = style.coherent_iterations;
    result.seeded = true;
  }
  clock.LapMs();
  const PatchSynthesisResult synthesis = SynthesizePatches(source, labels, target, synth);
  result.synthesis_ms = clock.LapMs();

  // The final pass at the render's resolution: every output pixel the mean of what the patches
  // around it put there, the exemplar read at sub-pixel positions.
  const NearestField& field = synthesis.field;
  const int r = style.patch_px / 2;
  const float s = float(synthesis_scale);
  result.image = Image(w, h, 3);
  tbb::parallel_for(0, h, [&](int y) {
    for (int x = 0; x < w; ++x) {
      const float u = (x + 0.5f) / s - 0.5f, v = (y + 0.5f) / s - 0.5f;
      const int cu = std::clamp(int(std::lround(u)), 0, field.width - 1);
      const int cv = std::clamp(int(std::lround(v)), 0, field.height - 1);
      float sum[3] = {0, 0, 0}, total = 0;
      for (int qy = std::max(0, cv - r); qy <= std::min(field.height - 1, cv + r); ++qy)
        for (int qx = std::max(0, cu - r); qx <= std::min(field.width - 1, cu + r); ++qx) {
          const size_t i = size_t(qy) * field.width + qx;
          const float dx = u - qx, dy = v - qy;
          if (std::abs(dx) > r + 0.5f || std::abs(dy) > r + 0.5f) continue;
          const float sx =
              std::clamp(field.x[i] + dx, field.x[i] - float(r), field.x[i] + float(r));
          const float sy =
              std::clamp(field.y[i] + dy, field.y[i] - float(r), field.y[i] + float(r));
          const int x0 = int(std::floor(sx)), y0 = int(std::floor(sy));
          const float tx = sx - x0, ty = sy - y0;
          const int x1 = std::min(x0 + 1, canvas_w - 1), y1 = std::min(y0 + 1, canvas_h - 1);
          const cv::Vec3f a = canvas_rgb.at<cv::Vec3f>(y0, x0),
                          b = canvas_rgb.at<cv::Vec3f>(y0, x1),
                          c = canvas_rgb.at<cv::Vec3f>(y1, x0),
                          d = canvas_rgb.at<cv::Vec3f>(y1, x1);
          float sample[3];
          for (int k = 0; k < 3; ++k)
            sample[k] =
                (1 - ty) * ((1 - tx) * a[k] + tx * b[k]) + ty * ((1 - tx) * c[k] + tx * d[k]);
          const float weight = std::exp(-(dx * dx + dy * dy) * kVoteFalloff);
          for (int k = 0; k < 3; ++k) sum[k] += weight * sample[k];
          total += weight;
        }
      for (int k = 0; k < 3; ++k) result.image.At(x, y, k) = total > 0 ? sum[k] / total : 0;
    }
  });

  // The render's pen lines in the exemplar's ink: the mean colour of the darkest 2% of its figure.
  if (lines && style.keep_lines > 0 && lines->width == w && lines->height == h &&
      cv::countNonZero(exemplar_figure) > 0) {
    std::vector<std::pair<float, cv::Vec3f>> figure_pixels;
    for (int y = 0; y < exemplar_rgb.rows; ++y)
      for (int x = 0; x < exemplar_rgb.cols; ++x)
        if (exemplar_figure.at<uint8_t>(y, x)) {
          const cv::Vec3f c = exemplar_rgb.at<cv::Vec3f>(y, x);
          figure_pixels.emplace_back(Luma(c[0], c[1], c[2]), c);
        }
    const size_t n = std::max<size_t>(1, figure_pixels.size() / 50);
    std::partial_sort(figure_pixels.begin(), figure_pixels.begin() + n, figure_pixels.end(),
                      [](const auto& a, const auto& b) { return a.first < b.first; });
    cv::Vec3f ink(0, 0, 0);
    for (size_t i = 0; i < n; ++i) ink += figure_pixels[i].second / float(n);
    const float span = std::max(1e-3f, 1 - lines_dark);
    for (int y = 0; y < h; ++y)
      for (int x = 0; x < w; ++x) {
        const float strength =
            style.keep_lines * std::clamp((1 - lines->At(x, y)) / span, 0.0f, 1.0f);
        for (int k = 0; k < 3; ++k) {
          float& v = result.image.At(x, y, k);
          v += strength * (ink[k] - v);
        }
      }
  }

  // What it used: the largest rigid copy inside the figure, the busiest patch.
  std::vector<uint8_t> inside(size_t(field.width) * field.height, 0);
  size_t figure_pixels = 0;
  for (int y = 0; y < field.height; ++y)
    for (int x = 0; x < field.width; ++x)
      if (work_figure.at<uint8_t>(y, x)) inside[size_t(y) * field.width + x] = 1, ++figure_pixels;
  result.largest_copy_share =
      figure_pixels ? double(LargestCopiedChunk(field, inside)) / figure_pixels : 0;
  // Use as the occupancy of StyLit and Ebsynth counts it: how many target patches cover each
  // exemplar pixel, against the mean over the exemplar's usable pixels (the uniform share).
  // A turned copy's pixel counts for the exemplar pixels it shows, bilinearly (it is their blend;
  // rounding would count some twice and others never); a paper pixel for itself.
  const size_t exemplar_pixels = size_t(exemplar_rgb.cols) * exemplar_rgb.rows;
  std::vector<double> coverage(exemplar_pixels + labels.size(), 0.0);  // the paper after
  for (size_t i = 0; i < field.x.size(); ++i)
    for (int dy = -r; dy <= r; ++dy)
      for (int dx = -r; dx <= r; ++dx) {
        const size_t j = size_t(field.y[i] + dy) * canvas_w + field.x[i] + dx;
        const cv::Vec2d at = shows[j];
        if (at[0] < 0) {
          coverage[exemplar_pixels + j] += 1;
          continue;
        }
        const int x0 = std::min(int(at[0]), exemplar_rgb.cols - 1);
        const int y0 = std::min(int(at[1]), exemplar_rgb.rows - 1);
        const int x1 = std::min(x0 + 1, exemplar_rgb.cols - 1);
        const int y1 = std::min(y0 + 1, exemplar_rgb.rows - 1);
        const float tx = float(at[0] - x0), ty = float(at[1] - y0);
        coverage[size_t(y0) * exemplar_rgb.cols + x0] += (1 - tx) * (1 - ty);
        coverage[size_t(y0) * exemplar_rgb.cols + x1] += tx * (1 - ty);
        coverage[size_t(y1) * exemplar_rgb.cols + x0] += (1 - tx) * ty;
        coverage[size_t(y1) * exemplar_rgb.cols + x1] += tx * ty;
      }
  double covered = 0, busiest = 0;
  for (double c : coverage) covered += c, busiest = std::max(busiest, c);
  const size_t usable = exemplar_pixels + size_t(paper_rgb.cols) * paper_rgb.rows;
  result.max_usage_ratio = busiest / std::max(1e-9, covered / std::max<size_t>(usable, 1));
  result.mean_distance = synthesis.mean_distance;
  result.levels = synthesis.levels;
  result.synthesis_scale = synthesis_scale;
  result.synthesis_width = field.width, result.synthesis_height = field.height;

  AddGuidePictures("exemplar", eg, &result.pictures);
  AddGuidePictures("target", tg, &result.pictures);
  Image nnf(field.width, field.height, 3);
  for (size_t i = 0; i < field.x.size(); ++i) {
    nnf.pixels[i * 3 + 0] = (field.x[i] + 0.5f) / canvas_w;
    nnf.pixels[i * 3 + 1] = (field.y[i] + 0.5f) / canvas_h;
    nnf.pixels[i * 3 + 2] = 0.5f;
  }
  result.pictures.emplace_back("field.png", std::move(nnf));
  result.notes.insert(result.notes.begin(), exemplar.notes.begin(), exemplar.notes.end());
  result.coherence.field = field;
  result.coherence.camera = gbuffer.frame;
  result.coherence.synthesis_scale = synthesis_scale;
  result.total_ms = total_clock.ElapsedMs();
  return result;
}

ByExampleResult RenderByExample(const RenderPasses& passes, const Style& style,
                                const Exemplar& exemplar, const ExemplarCoherence* previous) {
  return RenderByExample(passes.final_image, passes.gbuffer, exemplar, style.exemplar,
                         style.paper.color, style.paper.seed, &passes.lines,
                         style.lines.brightness_dark, previous);
}

DrawingExemplar LoadDrawingExemplar(const std::string& scan,
                                    const std::optional<std::array<int, 4>>& rect,
                                    const std::vector<glm::vec2>& polygon,
                                    const std::optional<std::array<int, 4>>& paper) {
  auto pixels = [](const std::array<int, 4>& q) {
    return PixelRect{q[0], q[1], q[0] + q[2], q[1] + q[3]};
  };
  ExemplarCrop crop;
  crop.path = scan;
  if (rect) crop.rect = pixels(*rect);
  for (const glm::vec2& p : polygon) crop.polygon.emplace_back(p.x, p.y);
  if (paper) crop.paper_rect = pixels(*paper);
  return LoadExemplar(crop);
}

}  // namespace campelo
