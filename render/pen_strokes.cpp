#include "render/pen_strokes.h"

#include <tbb/parallel_for.h>

#include <algorithm>
#include <cmath>
#include <map>
#include <opencv2/imgproc.hpp>
#include <tuple>

#include "core/noise.h"

namespace campelo {
namespace {

using PointKey = std::tuple<int, long long, long long>;

PointKey Key(LineKind kind, const glm::vec2& p) {
  return {int(kind), std::llround(p.x * 100.0), std::llround(p.y * 100.0)};
}

}  // namespace

std::vector<Polyline> ChainSegments(const LineSet& lines) {
  const auto& segs = lines.segments;
  std::multimap<PointKey, size_t> ends;  // endpoint → segment index
  for (size_t i = 0; i < segs.size(); ++i) {
    ends.emplace(Key(segs[i].kind, segs[i].a), i);
    ends.emplace(Key(segs[i].kind, segs[i].b), i);
  }
  std::vector<bool> used(segs.size(), false);
  auto take_next = [&](LineKind kind, const glm::vec2& at, glm::vec2* other) {
    auto range = ends.equal_range(Key(kind, at));
    for (auto it = range.first; it != range.second; ++it) {
      if (used[it->second]) continue;
      used[it->second] = true;
      const LineSegment& s = segs[it->second];
      *other = Key(kind, s.a) == Key(kind, at) ? s.b : s.a;
      return true;
    }
    return false;
  };
  std::vector<Polyline> polylines;
  for (size_t i = 0; i < segs.size(); ++i) {
    if (used[i]) continue;
    used[i] = true;
    Polyline line{segs[i].kind, {segs[i].a, segs[i].b}};
    glm::vec2 next;
    while (take_next(line.kind, line.points.back(), &next)) line.points.push_back(next);
    std::vector<glm::vec2> head;
    glm::vec2 front = line.points.front();
    while (take_next(line.kind, front, &next)) head.push_back(front = next);
    line.points.insert(line.points.begin(), head.rbegin(), head.rend());
    polylines.push_back(std::move(line));
  }
  return polylines;
}

namespace {

// Smooth 3-D value noise in [-1, 1] (the waver fixed to the surface).
float ValueNoise3(const glm::vec3& p, uint32_t seed) {
  const glm::vec3 f = glm::floor(p);
  const glm::vec3 t = p - f;
  const glm::vec3 s = t * t * (3.0f - 2.0f * t);
  const int x = int(f.x), y = int(f.y), z = int(f.z);
  auto h = [&](int i, int j, int k) {
    return LatticeHash(x + i, y + j, seed + uint32_t(z + k) * 0x9e3779b1u);
  };
  auto lerp = [](float a, float b, float u) { return a + u * (b - a); };
  const float a = lerp(lerp(h(0, 0, 0), h(1, 0, 0), s.x), lerp(h(0, 1, 0), h(1, 1, 0), s.x), s.y);
  const float b = lerp(lerp(h(0, 0, 1), h(1, 0, 1), s.x), lerp(h(0, 1, 1), h(1, 1, 1), s.x), s.y);
  return lerp(a, b, s.z);
}

// The chain with every link cut into equal steps of at most a pixel. Each link's steps depend on
// its own ends only (not on the arc length from the chain's start), so the same line seen whole
// or in part, or walked the other way, is sampled at the same points.
std::vector<glm::vec2> Resample(const std::vector<glm::vec2>& points) {
  std::vector<glm::vec2> out;
  if (points.empty()) return out;
  for (size_t i = 1; i < points.size(); ++i) {
    const glm::vec2 a = points[i - 1], b = points[i];
    const int steps = std::max(1, int(std::ceil(glm::length(b - a))));
    for (int k = 0; k < steps; ++k) out.push_back(a + (b - a) * (float(k) / float(steps)));
  }
  out.push_back(points.back());
  return out;
}

}  // namespace

float InkWeight(const PenStyle& pen, float n_dot_l) {
  return pen.shade_weight +
         (pen.light_weight - pen.shade_weight) * Smoothstep(0.0f, pen.lost_light, n_dot_l);
}

bool SurfaceNear(const GBuffer& g, const Image& light, glm::vec2 p, float* n_dot_l,
                 glm::vec3* position) {
  const int cx = int(std::floor(p.x)), cy = int(std::floor(p.y));
  float sum = 0.0f, best = 1e30f;
  int count = 0;
  for (int dy = -2; dy <= 2; ++dy)
    for (int dx = -2; dx <= 2; ++dx) {
      const int x = cx + dx, y = cy + dy;
      if (x < 0 || y < 0 || x >= g.width || y >= g.height) continue;
      const size_t i = g.Index(x, y);
      if (g.prim[i] == kNoFace) continue;
      sum += light.pixels[i], ++count;
      const float d = float(dx * dx + dy * dy);
      if (d < best) best = d, *position = g.position[i];
    }
  if (!count) return false;
  *n_dot_l = sum / float(count);
  return true;
}

void BuildPenStrokes(const std::vector<Polyline>& chains, const GBuffer& g, const Image& light,
                     const Camera& camera, const Style& style, float scale, float reference_depth,
                     PenStrokes* out) {
  out->Clear();
  const PenStyle& pen = style.pen;
  const uint32_t seed = uint32_t(style.paper.seed);
  const float width = style.lines.width_px * pen.width_scale * scale;
  const float wavelength_world =
      std::max(pen.wobble_scale_px * scale, 1.0f) * camera.PixelWorldSize(reference_depth);
  const float cos_split = std::cos(glm::radians(pen.split_angle_deg));
  // The noise whose lows place the cuts: value noise has about one low in three lattice cells
  // along a line, so cells of a third of the stroke length give a cut about every stroke length.
  const float split_wavelength_world =
      std::max(pen.max_length_px * scale / 3.0f, 1.0f) * camera.PixelWorldSize(reference_depth);
  std::vector<std::vector<Stroke>> per_chain(chains.size());
  tbb::parallel_for(size_t(0), chains.size(), [&](size_t c) {
    const std::vector<glm::vec2> points = Resample(chains[c].points);
    const size_t n = points.size();
    if (n < 2) return;
    // Light, position and direction at every point.
    std::vector<float> weight(n, pen.shade_weight);
    std::vector<glm::vec3> world(n, glm::vec3(0.0f));
    bool any = false;
    for (size_t i = 0; i < n; ++i) {
      float l = 0.0f;
      if (SurfaceNear(g, light, points[i], &l, &world[i])) {
        weight[i] = InkWeight(pen, l), any = true;
      } else if (i > 0) {
        weight[i] = weight[i - 1], world[i] = world[i - 1];
      }
    }
    if (!any) return;
    // Smoothed along the chain, so a line fades rather than flickers.
    std::vector<float> smooth(n);
    for (size_t i = 0; i < n; ++i) {
      float sum = 0.0f;
      int count = 0;
      for (size_t j = i >= 3 ? i - 3 : 0; j <= std::min(n - 1, i + 3); ++j)
        sum += weight[j], ++count;
      smooth[i] = sum / float(count);
    }
    auto direction = [&](size_t i) {
      const glm::vec2 d = points[std::min(n - 1, i + 2)] - points[i >= 2 ? i - 2 : 0];
      const float len = glm::length(d);
      return len > 1e-6f ? d / len : glm::vec2(1.0f, 0.0f);
    };
    // Split: lost in the light, sharp turns, and about every pen.max_length_px where a noise
    // fixed to the surface is lowest. Each cut is decided by the points around it alone, never
    // by where the chain began, so a stroke breaks at the same place on the surface whichever
    // part of the line is in view: an orbit does not move the breaks, and a tile of a sheet
    // (render/tiled_render.h) breaks its strokes where the whole render does.
    std::vector<uint8_t> lost(n), cut(n, 0);
    for (size_t i = 0; i < n; ++i) lost[i] = smooth[i] < 0.25f * std::max(pen.shade_weight, 0.25f);
    const float target = pen.max_length_px * scale;
    const int reach = std::max(1, int(0.3f * target));  // a cut is the lowest within this
    std::vector<float> phase(n);
    for (size_t i = 0; i < n; ++i)
      phase[i] = ValueNoise3(world[i] / split_wavelength_world, seed + 71);
    for (size_t i = 1; i + 1 < n; ++i) {
      if (i >= 2 && i + 2 < n && glm::dot(direction(i - 2), direction(i + 2)) < cos_split) {
        cut[i] = 1;
        continue;
      }
      bool lowest = true;
      for (size_t j = i >= size_t(reach) ? i - reach : 0; j <= std::min(n - 1, i + reach) && lowest;
           ++j)
        lowest = j == i || (j < i ? phase[j] > phase[i] : phase[j] >= phase[i]);
      cut[i] = lowest ? 1 : 0;
    }
    // Runs of ink between cuts; one longer than 1.35 × the length is shared out evenly.
    std::vector<std::pair<size_t, size_t>> pieces;
    auto add = [&](size_t first, size_t last) {
      if (last <= first) return;
      const size_t parts = size_t(std::ceil(float(last - first) / (1.35f * target)));
      for (size_t k = 0; k < parts; ++k)
        pieces.emplace_back(first + (last - first) * k / parts,
                            first + (last - first) * (k + 1) / parts);
    };
    size_t start = n;
    for (size_t i = 0; i < n; ++i) {
      if (lost[i]) {
        if (start != n) add(start, i - 1);
        start = n;
      } else if (start == n) {
        start = i;
      } else if (cut[i] || i + 1 == n) {
        add(start, i);
        start = i;
      }
    }
    for (const auto& [a, b] : pieces) {
      Stroke s;
      std::vector<float> arc;
      for (size_t i = a; i <= b; ++i) {
        glm::vec2 p = points[i];
        if (pen.wobble_px > 0) {
          // Sideways by the part of a noise vector fixed to the surface across the line: the
          // same whichever way the chain runs.
          const glm::vec2 d = direction(i), across(-d.y, d.x);
          const glm::vec3 q = world[i] / wavelength_world;
          const glm::vec2 waver(ValueNoise3(q, seed + 17), ValueNoise3(q, seed + 19));
          p += across * (pen.wobble_px * scale * glm::dot(waver, across));
        }
        arc.push_back(s.points.empty() ? 0.0f : arc.back() + glm::length(p - s.points.back()));
        s.points.push_back(p);
      }
      TaperWidths(arc, width, pen.taper, &s.widths);
      for (size_t k = 0; k < s.widths.size(); ++k)
        s.widths[k] *= std::clamp(0.25f + 0.75f * smooth[a + k], 0.0f, 2.0f);
      s.opacity = 1.0f;
      per_chain[c].push_back(std::move(s));
    }
  });
  for (size_t c = 0; c < chains.size(); ++c)
    for (Stroke& s : per_chain[c]) {
      out->strokes.push_back(std::move(s));
      out->kinds.push_back(chains[c].kind);
    }
}

bool IsExteriorContour(const Stroke& stroke, const GBuffer& g) {
  auto background = [&](glm::vec2 p) {
    const int x = int(std::floor(p.x)), y = int(std::floor(p.y));
    return x < 0 || y < 0 || x >= g.width || y >= g.height || g.prim[g.Index(x, y)] == kNoFace;
  };
  const size_t n = stroke.points.size();
  size_t outer = 0;
  for (size_t i = 0; i < n; ++i) {
    const glm::vec2 d = stroke.points[std::min(n - 1, i + 1)] - stroke.points[i > 0 ? i - 1 : 0];
    const float len = glm::length(d);
    const glm::vec2 normal = len > 1e-6f ? glm::vec2(-d.y, d.x) / len : glm::vec2(0.0f, 1.0f);
    outer += background(stroke.points[i] + 2.5f * normal) ||
             background(stroke.points[i] - 2.5f * normal);
  }
  return 2 * outer >= n;
}

void ControlLineDensity(const PenStyle& pen, float scale, const GBuffer& g, PenStrokes* strokes,
                        Image* normal_depth, Image* a, Image* b) {
  if (pen.density_target <= 0) return;
  std::vector<uint8_t> exterior(strokes->strokes.size());
  tbb::parallel_for(size_t(0), exterior.size(),
                    [&](size_t s) { exterior[s] = IsExteriorContour(strokes->strokes[s], g); });
  const int w = normal_depth->width, h = normal_depth->height;
  // a: the lines' ink — each stroke point splats its width into its pixel, the normal-depth
  // lines add their strength — then its mean over a 13 × 13 px window (at the reference
  // height): a box, because a density measure is a count in a window (Grabli et al.) and
  // OpenCV's box filter costs the same at any size. b: pixels within 3 px of the exterior
  // contour, where the normal-depth lines are never weakened.
  a->Reset(w, h, 1, 0.0f);
  b->Reset(w, h, 1, 0.0f);
  for (size_t s = 0; s < strokes->strokes.size(); ++s) {
    const Stroke& stroke = strokes->strokes[s];
    for (size_t k = 0; k < stroke.points.size(); ++k) {
      const int x = int(stroke.points[k].x), y = int(stroke.points[k].y);
      if (x < 0 || y < 0 || x >= w || y >= h) continue;
      a->pixels[size_t(y) * w + x] += stroke.widths[k] * stroke.opacity;
      if (exterior[s]) b->pixels[size_t(y) * w + x] = 1.0f;
    }
  }
  tbb::parallel_for(size_t(0), a->pixels.size(),
                    [&](size_t i) { a->pixels[i] += normal_depth->pixels[i]; });
  {
    const int k = 2 * std::max(1, int(std::lround(6.0f * scale))) + 1;
    cv::Mat m(h, w, CV_32FC1, a->pixels.data());
    cv::boxFilter(m, m, -1, cv::Size(k, k), cv::Point(-1, -1), true, cv::BORDER_REPLICATE);
    const int r = std::max(1, int(std::lround(3.0f * scale)));
    cv::Mat c(h, w, CV_32FC1, b->pixels.data());
    cv::dilate(c, c, cv::getStructuringElement(cv::MORPH_RECT, cv::Size(2 * r + 1, 2 * r + 1)));
  }
  const Image& contour_coverage = *b;
  const Image& density = *a;
  auto density_at = [&](glm::vec2 p) {
    const int x = std::clamp(int(p.x), 0, w - 1), y = std::clamp(int(p.y), 0, h - 1);
    return density.pixels[size_t(y) * w + x];
  };
  PenStrokes kept;
  for (size_t s = 0; s < strokes->strokes.size(); ++s) {
    Stroke& stroke = strokes->strokes[s];
    if (!exterior[s]) {
      float mean = 0.0f, length = 0.0f;
      for (size_t k = 0; k < stroke.points.size(); ++k) {
        mean += density_at(stroke.points[k]);
        if (k) length += glm::length(stroke.points[k] - stroke.points[k - 1]);
      }
      mean /= float(stroke.points.size());
      if (mean > pen.density_target) {
        if (length < pen.min_length_px * scale) continue;
        const float thin = std::clamp(pen.density_target / mean, 0.35f, 1.0f);
        for (float& width : stroke.widths) width *= thin;
      }
    }
    kept.strokes.push_back(std::move(stroke));
    kept.kinds.push_back(strokes->kinds[s]);
  }
  *strokes = std::move(kept);
  // The normal-depth lines where crowded, away from the contour.
  tbb::parallel_for(0, h, [&](int y) {
    for (int x = 0; x < w; ++x) {
      const size_t i = size_t(y) * w + x;
      float& v = normal_depth->pixels[i];
      if (v <= 0.0f || contour_coverage.pixels[i] > 0.05f) continue;
      const float d = density.pixels[i];
      if (d > pen.density_target) v *= std::clamp(pen.density_target / d, 0.3f, 1.0f);
    }
  });
}

}  // namespace campelo
