// The public Profile and Evaluate (include/campelo/evaluate.h) over the profiles and the scorer
// of evaluate/: the public image and region checked and turned into the matrices and regions
// they read.
#include <campelo/evaluate.h>

#include <cmath>
#include <opencv2/core.hpp>

#include "calibrate/scan_image.h"
#include "core/error.h"
#include "core/mat_image.h"
#include "evaluate/evaluate_job.h"
#include "evaluate/style_profile.h"

namespace campelo {
namespace {

// RGB CV_32FC3 of an image of any channel count; NaN pixels read as 0 (black), as an array
// handed in from NumPy may hold them.
cv::Mat RgbOf(const Image& image, const std::string& what) {
  if (image.width < 8 || image.height < 8)
    throw InputError(what + ": the image is smaller than 8×8 pixels");
  cv::Mat rgb = ScanFromImage(image, what).rgb;
  cv::patchNaNs(rgb, 0.0);
  return rgb;
}

ProfileRegion RegionOf(const Region& in, const Image& image, const std::string& what) {
  ProfileRegion r;
  if (in.rect) r.rect = cv::Rect2d((*in.rect)[0], (*in.rect)[1], (*in.rect)[2], (*in.rect)[3]);
  for (const auto& p : in.polygon) r.polygon.push_back({p[0], p[1]});
  if (in.paper_rect)
    r.paper_rect = cv::Rect2d((*in.paper_rect)[0], (*in.paper_rect)[1], (*in.paper_rect)[2],
                              (*in.paper_rect)[3]);
  r.paper_tone = in.paper_tone;
  r.paper_outside_figure = in.paper_outside_mask;
  if (!in.mask.pixels.empty()) {
    const Image& m = in.mask;
    if (m.width != image.width || m.height != image.height || m.channels != 1)
      throw InputError(what + ": the mask must be one channel of the image's size");
    SetFigureMask(ToMat(m) > 0.5f, 0, &r);
  } else if (in.paper_outside_mask) {
    throw InputError(what + ": the paper outside the mask needs a mask");
  }
  return r;
}

}  // namespace

nlohmann::json Profile(const Image& image, const Region& region, int height_px) {
  ProfileOptions options;
  options.height_px = height_px;
  std::string why;
  if (!options.IsValid(&why)) throw InputError(why);
  return ProfileToJson(
      ComputeProfile(RgbOf(image, "image"), RegionOf(region, image, "image"), "image", options));
}

EvaluateResult Evaluate(const Image& render, const Region& render_region, const Image& drawing,
                        const Region& drawing_region, const std::string& characteristic,
                        const std::string& name) {
  const PairResult r =
      Evaluate(RgbOf(render, name + " (render)"), RegionOf(render_region, render, name),
               RgbOf(drawing, name + " (drawing)"), RegionOf(drawing_region, drawing, name),
               characteristic, name);
  return {r.overall_score, r.comparison.drawing_likeness, EvaluationToJson({r}).at("pairs").at(0)};
}

}  // namespace campelo
