#include "render/media/wash.h"

#include <tbb/parallel_for.h>

#include <algorithm>
#include <cmath>

#include "core/noise.h"
#include "render/sheet/paper_texture.h"

namespace campelo {

namespace {

// The blocks (of side f, the image offset (sx, sy) within the first) that hold a pixel of `box`:
// the others hold background only, whose means are zero.
PixelRect BlocksOver(const PixelRect& box, int f, int sx, int sy) {
  if (box.Empty()) return {};
  return {(box.x0 + sx) / f, (box.y0 + sy) / f, (box.x1 - 1 + sx) / f + 1,
          (box.y1 - 1 + sy) / f + 1};
}

// Zeroes row `by` of blocks (`channels` each, `width` of them) beyond the figure's blocks; false
// when the whole row lies beyond them.
bool ZeroBeyond(const PixelRect& figure, int by, int channels, int width, float* row) {
  if (by < figure.y0 || by >= figure.y1) {
    std::fill_n(row, size_t(channels) * width, 0.0f);
    return false;
  }
  std::fill_n(row, size_t(channels) * figure.x0, 0.0f);
  std::fill(row + size_t(channels) * figure.x1, row + size_t(channels) * width, 0.0f);
  return true;
}

}  // namespace

BlockField::BlockField(const Image* blocks, int f, int sx, int sy, int width, int height)
    : blocks_(blocks), columns_(size_t(std::max(width, 0))), rows_(size_t(std::max(height, 0))) {
  // Image::BilinearChannels's clamp, taps and weight along one axis of `size` blocks.
  auto taps = [f](int pixel, int offset, int size) {
    const float at = std::clamp((pixel + offset + 0.5f) / f - 0.5f, 0.0f, float(size - 1));
    const int lo = int(at);
    return Taps{lo, std::min(lo + 1, size - 1), at - lo};
  };
  for (int x = 0; x < width; ++x) columns_[size_t(x)] = taps(x, sx, blocks->width);
  for (int y = 0; y < height; ++y) rows_[size_t(y)] = taps(y, sy, blocks->height);
}

SoftShadowField MakeSoftShadow(const GBuffer& g, const SheetWindow& window, float sigma_px,
                               const Image& shadow, Image* a, Image* b) {
  SoftShadowField field;
  // Only covered pixels can be shadowed: the figure's box is searched.
  const PixelRect box = g.CoveredBox();
  bool any = false;
  for (int y = box.y0; y < box.y1 && !any; ++y) {
    const float* row = &shadow.pixels[g.Index(box.x0, y)];
    any = std::any_of(row, row + (box.x1 - box.x0), [](float v) { return v > 0.0f; });
  }
  if (sigma_px < 0.3f || !any) {
    field.sharp = &shadow;
    return field;
  }
  // The blocks' side: the low-resolution blur keeps at least 1.25 of its pixels in sigma.
  const int f = std::clamp(int(sigma_px / 1.25f), 1, 8);
  if (f == 1) {
    BlurWithinFigure(g, shadow, sigma_px, a, b);
    field.blurred = a;
    return field;
  }
  // Block means of (shadow × coverage, coverage), blurred, read back bilinearly and divided:
  // the figure's own average, as BlurWithinFigure gives. The blocks' box and the bilinear
  // read-back (a tent of half-width f) blur too, so the low-resolution Gaussian makes up the
  // rest of sigma²: at 1024² the full-resolution blur was 5 ms of the frame.
  const int W = g.width, H = g.height;
  const int sx = window.x % f, sy = window.y % f;
  const int w_low = (W + sx + f - 1) / f, h_low = (H + sy + f - 1) / f;
  a->Resize(w_low, h_low, 2);
  const PixelRect figure = BlocksOver(box, f, sx, sy);
  tbb::parallel_for(0, h_low, [&](int by) {
    if (!ZeroBeyond(figure, by, 2, w_low, &a->pixels[2 * size_t(by) * w_low])) return;
    for (int bx = figure.x0; bx < figure.x1; ++bx) {
      float value = 0.0f, cover = 0.0f;
      int count = 0;
      for (int y = std::max(0, by * f - sy); y < std::min(H, by * f + f - sy); ++y)
        for (int x = std::max(0, bx * f - sx); x < std::min(W, bx * f + f - sx); ++x, ++count) {
          const size_t i = g.Index(x, y);
          if (g.prim[i] == kNoFace) continue;
          value += shadow.pixels[i], cover += 1.0f;
        }
      float* block = &a->pixels[2 * (size_t(by) * w_low + bx)];
      block[0] = value / float(count), block[1] = cover / float(count);
    }
  });
  const float ff = float(f * f);
  const float rest = sigma_px * sigma_px - (ff - 1.0f) / 12.0f - ff / 6.0f;
  GaussianBlur(*a, std::sqrt(std::max(rest, 0.25f)) / float(f), b, a);
  field.blocks = BlockField(a, f, sx, sy, W, H);
  return field;
}

void SoftenShadow(const GBuffer& g, const SheetWindow& window, float sigma_px, const Image& shadow,
                  Image* out, Image* a, Image* b) {
  const SoftShadowField field = MakeSoftShadow(g, window, sigma_px, shadow, a, b);
  if (field.sharp) {
    *out = shadow;
    return;
  }
  out->Resize(g.width, g.height, 1);
  tbb::parallel_for(0, g.height, [&](int y) {
    for (int x = 0; x < g.width; ++x) {
      const size_t i = g.Index(x, y);
      out->pixels[i] = g.prim[i] == kNoFace ? 0.0f : field.At(g, x, y);
    }
  });
}

WashTextureKey::WashTextureKey(const Style& style, float s, int w, int h, const SheetWindow& win)
    : pigment_variation(style.wash.pigment_variation),
      granulation(style.wash.granulation),
      grain_scale_px(style.paper.grain_scale_px),
      fibre(style.paper.fibre),
      scale(s),
      seed(style.paper.seed),
      width(w),
      height(h),
      window(win) {}

void MakeWashTexture(const Style& style, float scale, int width, int height,
                     const SheetWindow& window, Image* out) {
  const WashStyle& w = style.wash;
  const float variation_inv = 1.0f / std::max(60.0f * scale, 1e-3f);
  const float grain_inv = 1.0f / std::max(style.paper.grain_scale_px * scale, 1e-3f);
  const float fibre = style.paper.fibre;
  const uint32_t seed = uint32_t(style.paper.seed);
  out->Resize(width, height, 1);
  tbb::parallel_for(0, height, [&](int row) {
    for (int column = 0; column < width; ++column) {
      const float x = float(column + window.x), y = float(row + window.y);  // on the sheet
      float f = 1.0f;
      if (w.pigment_variation > 0) {
        const float n = 0.7f * ValueNoise(x * variation_inv, y * variation_inv, seed + 811) +
                        0.3f * ValueNoise(3 * x * variation_inv, 3 * y * variation_inv, seed + 812);
        f *= 1.0f + w.pigment_variation * n;
      }
      // More pigment in the tooth's valleys (where the sheet's texture is darker).
      if (w.granulation > 0) f *= 1.0f - w.granulation * PaperTooth(x, y, grain_inv, seed, fibre);
      out->pixels[size_t(row) * width + column] = f;
    }
  });
}

CavityField::CavityField(const GBuffer& g, const Camera& camera, const Style& style, float scale,
                         Image* a, Image* b)
    : cavity_(style.wash.cavity), frame_(camera.Frame()) {
  if (cavity_ <= 0 && style.wash.accent <= 0) return;
  made_ = true;
  sigma_ = std::max(style.wash.cavity_radius_px * scale, 0.5f);
  // The blurred line of far-side pixels peaks near 0.4 / sigma on the line itself.
  occlusion_gain_ = 12.0f * sigma_;
  const float sigma = sigma_;
  // One blur of (depth × coverage, coverage, occluded): the figure's own mean depth, how much of
  // the neighbourhood is figure, and how near the far side of a large depth jump lies (a
  // surface passing behind another: it reads as behind its neighbourhood, but is no recess).
  // The means are smooth, so they are taken at 1/f of the resolution (block averages, then the
  // blur at sigma / f, read back bilinearly): at 1024² the full-resolution blur was a quarter of
  // the frame.
  const int W = g.width, H = g.height;
  const int f = std::clamp(int(sigma / 2.0f), 1, 8);
  // The blocks lie on the sheet's grid of f × f, so a window of the sheet (a tile) takes the
  // sheet's blocks: (sx, sy) is the window's offset within its first block.
  const int sx = camera.window_x % f, sy = camera.window_y % f;
  const int w_low = (W + sx + f - 1) / f, h_low = (H + sy + f - 1) / f;
  a->Resize(w_low, h_low, 3);
  const PixelRect figure = BlocksOver(g.CoveredBox(), f, sx, sy);
  tbb::parallel_for(0, h_low, [&](int by) {
    if (!ZeroBeyond(figure, by, 3, w_low, &a->pixels[3 * size_t(by) * w_low])) return;
    for (int bx = figure.x0; bx < figure.x1; ++bx) {
      float sum[3] = {0, 0, 0};
      int count = 0;
      for (int y = std::max(0, by * f - sy); y < std::min(H, by * f + f - sy); ++y)
        for (int x = std::max(0, bx * f - sx); x < std::min(W, bx * f + f - sx); ++x, ++count) {
          const size_t i = g.Index(x, y);
          if (g.prim[i] == kNoFace) continue;
          const float d = g.depth[i], jump = 1.5f * WidthAt(d);
          bool occluded = false;
          for (const auto& [dx, dy] : {std::pair{1, 0}, {-1, 0}, {0, 1}, {0, -1}}) {
            const int u = x + dx, v = y + dy;
            if (u < 0 || v < 0 || u >= W || v >= H) continue;
            const size_t j = g.Index(u, v);
            occluded |= g.prim[j] != kNoFace && d - g.depth[j] > jump;
          }
          sum[0] += d, sum[1] += 1.0f, sum[2] += occluded ? 1.0f : 0.0f;
        }
      float* out = &a->pixels[3 * (size_t(by) * w_low + bx)];
      for (int c = 0; c < 3; ++c) out[c] = sum[c] / float(count);
    }
  });
  GaussianBlur(*a, sigma / float(f), b, a);
  means_ = BlockField(a, f, sx, sy, W, H);
}

CavityField::Parts CavityField::PartsAt(const GBuffer& g, int x, int y) const {
  if (!made_) return {};
  const size_t i = g.Index(x, y);
  // The blurred means here: bilinear between the block centres.
  float blurred[3];
  means_.AtChannels(x, y, 0, 3, blurred);
  const float cover = std::max(blurred[1], 1e-3f);
  const float behind = g.depth[i] - blurred[0] / cover;
  // Near the figure's edge the neighbourhood is one-sided, all of it inward, so a convex
  // rim (closer inside) would read as a recess: the wash fades out where the neighbourhood
  // is less than nine tenths figure (about 1.3 sigma from the edge).
  const float inside = std::clamp((blurred[1] - 0.75f) / 0.15f, 0.0f, 1.0f);
  const float open = std::max(0.0f, 1.0f - occlusion_gain_ * blurred[2]);
  if (behind <= 0.0f || inside <= 0.0f || open <= 0.0f) return {};
  return {inside, open, std::min(behind / WidthAt(g.depth[i]), 1.0f)};
}

float CavityField::At(const GBuffer& g, int x, int y) const {
  if (cavity_ <= 0) return 0.0f;
  const Parts p = PartsAt(g, x, y);
  if (p.ratio <= 0.0f) return 0.0f;
  return cavity_ * p.inside * p.inside * (3.0f - 2.0f * p.inside) * p.open * p.ratio;
}

float CavityField::Recess(const GBuffer& g, int x, int y) const {
  const Parts p = PartsAt(g, x, y);
  return p.inside * p.inside * (3.0f - 2.0f * p.inside) * p.open * p.ratio;
}

void LayDarkAccents(const GBuffer& g, const CavityField& cavity, const Image& share,
                    const Style& style, Image* shading) {
  const WashStyle& w = style.wash;
  if (w.accent <= 0.0f) return;
  const glm::vec3 dark = w.accent_color;
  const float lo = w.accent_threshold, span = 0.3f;
  tbb::parallel_for(0, g.height, [&](int y) {
    for (int x = 0; x < g.width; ++x) {
      const size_t i = g.Index(x, y);
      if (g.prim[i] == kNoFace) continue;
      const float t = std::clamp((cavity.Recess(g, x, y) - lo) / span, 0.0f, 1.0f);
      if (t <= 0.0f) continue;
      const float a = w.accent * t * t * (3.0f - 2.0f * t) * (1.0f - share.pixels[i]);
      shading->SetRgb(x, y, shading->Rgb(x, y) * glm::mix(glm::vec3(1.0f), dark, a));
    }
  });
}

void LayCavityWash(const GBuffer& g, const Camera& camera, const Style& style, float scale,
                   Image* density, Image* a, Image* b) {
  const CavityField cavity(g, camera, style, scale, a, b);
  if (cavity.empty()) return;
  tbb::parallel_for(0, g.height, [&](int y) {
    for (int x = 0; x < g.width; ++x) {
      const size_t i = g.Index(x, y);
      if (g.prim[i] == kNoFace) continue;
      const float c = cavity.At(g, x, y);
      if (c <= 0.0f) continue;
      float& d = density->pixels[i];
      d += (1.0f - d) * c;
    }
  });
}

namespace {

// WashOverPaper at one pixel: the pigment multiplied over the paper.
glm::vec3 WashedPaper(float density, const glm::vec3& paper, const glm::vec3& absorb) {
  return paper * (glm::vec3(1.0f) - density * absorb);
}

}  // namespace

void PoolWashAtContour(const GBuffer& g, const Style& style, float scale, Image* density,
                       Image* mask, Image* blurred) {
  const WashStyle& w = style.wash;
  if (w.contour_pool <= 0.0f || density->pixels.empty()) return;
  const float sigma = std::max(w.contour_pool_px * scale, 0.7f);
  mask->Resize(g.width, g.height, 1);
  tbb::parallel_for(size_t(0), mask->pixels.size(),
                    [&](size_t i) { mask->pixels[i] = g.prim[i] == kNoFace ? 0.0f : 1.0f; });
  // Read on the figure only: the mask's blur within the covered pixels' box.
  const PixelRect box = g.CoveredBox();
  GaussianBlurWindow(*mask, sigma, box, blurred);
  tbb::parallel_for(box.y0, box.y1, [&](int y) {
    for (int x = box.x0; x < box.x1; ++x) {
      const size_t i = g.Index(x, y);
      const float d = density->pixels[i];
      if (g.prim[i] == kNoFace || d <= 0.0f) continue;
      // The blurred mask is 1/2 at a straight contour and 1 deep inside.
      const float rim = std::clamp(2.0f * (1.0f - blurred->pixels[i]), 0.0f, 1.0f);
      const float shade = Smoothstep(0.45f, 0.75f, d);
      density->pixels[i] = std::min(1.0f, d + w.contour_pool * rim * rim * shade * d);
    }
  });
}

void WorkWash(const GBuffer& g, const Style& style, float scale, const Image& texture,
              Image* density, Image* a, Image* over_paper) {
  const WashStyle& w = style.wash;
  // The inner edge of each pass: where the density exceeds its neighbourhood's.
  const bool edges = w.edge_darkening > 0;
  // Read on the figure only: blurred within the covered pixels' box (bit for bit the whole blur).
  // Beyond the box every pixel is background: the paper, written without reading it.
  const PixelRect box = g.CoveredBox();
  if (edges) GaussianBlurWindow(*density, std::max(2.0f * scale, 0.7f), box, a);
  if (over_paper) over_paper->Resize(g.width, g.height, 3);
  const glm::vec3 absorb = glm::vec3(1.0f) - w.color;
  tbb::parallel_for(0, g.height, [&](int y) {
    int x0, x1;
    box.RowSpan(y, g.width, &x0, &x1);
    if (over_paper) {
      for (int x = 0; x < x0; ++x) over_paper->SetRgb(x, y, style.paper.background);
      for (int x = x1; x < g.width; ++x) over_paper->SetRgb(x, y, style.paper.background);
    }
    for (int x = x0; x < x1; ++x) {
      const size_t i = g.Index(x, y);
      float d = density->pixels[i];
      if (g.prim[i] == kNoFace) {
        if (over_paper) over_paper->SetRgb(x, y, style.paper.background);
        continue;
      }
      if (d > 0.0f) {
        if (edges) d += 2.0f * w.edge_darkening * std::max(d - a->pixels[i], 0.0f);
        d = density->pixels[i] = std::clamp(d * texture.pixels[i], 0.0f, 1.0f);
      }
      if (over_paper) over_paper->SetRgb(x, y, WashedPaper(d, style.paper.color, absorb));
    }
  });
}

void WashOverPaper(const GBuffer& g, const Image& density, const Style& style, Image* out) {
  out->Resize(g.width, g.height, 3);
  const glm::vec3 absorb = glm::vec3(1.0f) - style.wash.color;
  tbb::parallel_for(0, g.height, [&](int y) {
    for (int x = 0; x < g.width; ++x) {
      const size_t i = g.Index(x, y);
      out->SetRgb(x, y,
                  g.prim[i] == kNoFace ? style.paper.background
                                       : WashedPaper(density.pixels[i], style.paper.color, absorb));
    }
  });
}

}  // namespace campelo
