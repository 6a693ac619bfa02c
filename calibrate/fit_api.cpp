// The public FitStyle (include/campelo/fit.h) over the fit of calibrate/style_fit.h: the public
// image and annotations checked and turned into the scan, mask and inputs the fit reads.
#include <campelo/fit.h>

#include <opencv2/core.hpp>

#include "calibrate/guides.h"
#include "calibrate/scan_image.h"
#include "calibrate/style_fit.h"
#include "calibrate/tone_calibration.h"
#include "core/error.h"
#include "core/mat_image.h"

namespace campelo {

FitResult FitStyle(const Image& scan_image, const FitRequest& request) {
  const Scan scan = ScanFromImage(scan_image, request.name);
  StyleFitInputs inputs;
  inputs.base_preset = request.base_preset;
  PresetStyle(request.base_preset);  // an unknown preset is an InputError before any work
  if (!request.line_mask.pixels.empty()) {
    const Image& m = request.line_mask;
    if (m.width != scan_image.width || m.height != scan_image.height || m.channels != 1)
      throw InputError(request.name + ": the line mask must be one channel of the scan's size");
    inputs.line_mask = ToMat(m) > 0.5f;
  }
  if (request.guides) {
    GuideSet guides = *request.guides;
    if (guides.source.empty()) guides.source = request.name + " guides";
    ValidateGuides(guides);
    inputs.guides = std::move(guides);
  }
  ValidateRegions(request.regions, scan_image.width, scan_image.height, request.name + " regions");
  inputs.regions = request.regions;
  const StyleFitResult fit = FitStyle(scan, inputs);
  return {fit.style, fit.ToJson()};
}

}  // namespace campelo
