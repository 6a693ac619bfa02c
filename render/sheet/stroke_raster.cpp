#include "render/sheet/stroke_raster.h"

#include <tbb/parallel_for.h>

#include <algorithm>
#include <cmath>

namespace campelo {

void TaperWidths(const std::vector<float>& arc, float width, float taper, std::vector<float>* out) {
  out->resize(arc.size());
  const float length = arc.empty() ? 0.0f : arc.back();
  const float ramp = std::max(taper * length, 1e-3f);
  for (size_t i = 0; i < arc.size(); ++i) {
    const float t = std::min({1.0f, arc[i] / ramp, (length - arc[i]) / ramp});
    // A rounded profile: the stroke swells quickly from its point.
    (*out)[i] = width * std::sqrt(std::max(t, 0.0f));
  }
}

namespace {

struct Box {
  int x0, y0, x1, y1;
};

Box StrokeBox(const Stroke& s) {
  float x0 = 1e30f, y0 = 1e30f, x1 = -1e30f, y1 = -1e30f;
  float w = 0.0f;
  for (size_t i = 0; i < s.points.size(); ++i) {
    x0 = std::min(x0, s.points[i].x), x1 = std::max(x1, s.points[i].x);
    y0 = std::min(y0, s.points[i].y), y1 = std::max(y1, s.points[i].y);
    w = std::max(w, s.widths[i]);
  }
  const float pad = 0.5f * w + 1.0f;
  return {int(std::floor(x0 - pad)), int(std::floor(y0 - pad)), int(std::ceil(x1 + pad)),
          int(std::ceil(y1 + pad))};
}

}  // namespace

void RasterizeStrokes(const std::vector<Stroke>& strokes, Image* coverage) {
  const int w = coverage->width, h = coverage->height;
  std::vector<Box> boxes(strokes.size());
  for (size_t s = 0; s < strokes.size(); ++s) boxes[s] = StrokeBox(strokes[s]);
  // Bands of rows in parallel: each band draws the strokes that reach it, so no two threads
  // write one pixel.
  // The strokes of each band listed first (compressed rows: the bands' lists end to end), so a
  // band visits only its own strokes, in their order.
  constexpr int kBand = 16;
  const int bands = (h + kBand - 1) / kBand;
  auto band_range = [&](const Box& box, int* first, int* last) {
    if (box.y1 < 0 || box.y0 >= h || box.x1 < 0 || box.x0 >= w) return false;
    *first = std::max(0, box.y0) / kBand, *last = std::min(h - 1, box.y1) / kBand;
    return true;
  };
  std::vector<uint32_t> band_start(size_t(bands) + 1, 0);
  int first = 0, last = 0;
  for (const Box& box : boxes)
    if (band_range(box, &first, &last))
      for (int b = first; b <= last; ++b) ++band_start[size_t(b) + 1];
  for (int b = 0; b < bands; ++b) band_start[size_t(b) + 1] += band_start[size_t(b)];
  std::vector<uint32_t> band_strokes(band_start.back());
  {
    std::vector<uint32_t> fill(band_start.begin(), band_start.end() - 1);
    for (size_t s = 0; s < boxes.size(); ++s)
      if (band_range(boxes[s], &first, &last))
        for (int b = first; b <= last; ++b) band_strokes[fill[size_t(b)]++] = uint32_t(s);
  }
  tbb::parallel_for(0, bands, [&](int band) {
    const int band_y0 = band * kBand, band_y1 = std::min(h, band_y0 + kBand) - 1;
    for (uint32_t j = band_start[size_t(band)]; j < band_start[size_t(band) + 1]; ++j) {
      const Stroke& stroke = strokes[band_strokes[j]];
      for (size_t i = 0; i + 1 < stroke.points.size(); ++i) {
        const glm::vec2 a = stroke.points[i], b = stroke.points[i + 1];
        const float ra = 0.5f * stroke.widths[i], rb = 0.5f * stroke.widths[i + 1];
        const float pad = std::max(ra, rb) + 1.0f;
        const int x0 = std::max(0, int(std::floor(std::min(a.x, b.x) - pad)));
        const int x1 = std::min(w - 1, int(std::ceil(std::max(a.x, b.x) + pad)));
        const int y0 = std::max(band_y0, int(std::floor(std::min(a.y, b.y) - pad)));
        const int y1 = std::min(band_y1, int(std::ceil(std::max(a.y, b.y) + pad)));
        const glm::vec2 ab = b - a;
        const float len2 = std::max(glm::dot(ab, ab), 1e-12f);
        for (int y = y0; y <= y1; ++y)
          for (int x = x0; x <= x1; ++x) {
            const glm::vec2 p(float(x) + 0.5f, float(y) + 0.5f);
            const float t = std::clamp(glm::dot(p - a, ab) / len2, 0.0f, 1.0f);
            const glm::vec2 off = p - (a + t * ab);
            const float r = ra + t * (rb - ra);
            // Thinner than a pixel: the full-pixel footprint, faded by the width.
            const float reach = std::max(r, 0.5f) + 0.5f;
            const float dist2 = glm::dot(off, off);
            if (dist2 > reach * reach * 1.0001f) continue;  // beyond the edge: no ink
            const float edge = std::clamp(reach - std::sqrt(dist2), 0.0f, 1.0f);
            const float value = edge * std::min(1.0f, 2.0f * r) * stroke.opacity;
            float& dst = coverage->pixels[size_t(y) * w + x];
            dst = std::max(dst, value);
          }
      }
    }
  });
}

}  // namespace campelo
