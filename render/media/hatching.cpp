#include "render/media/hatching.h"

#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>

#include <algorithm>
#include <cmath>
#include <vector>

#include "core/color.h"
#include "core/float_to_int.h"
#include "core/hypot.h"
#include "core/noise.h"

namespace campelo {
namespace {

// Salts of the per-stroke random numbers.
enum Salt : uint32_t {
  kOffset = 0x11000,  // where a line's first stroke begins
  kKeep = 0x12000,    // whether a stroke is drawn at all (hatching.density)
  kGap = 0x13000,     // its gap's share of the period
  kShade = 0x14000,   // the wash share it needs to appear
  kWobble = 0x15000,  // its waver
  kCross = 0x16000    // the crossing layer's salt
};

// Overlap of a line of `width` centred `distance` away with the pixel's unit box: the exact
// anti-aliased coverage of a straight edge-on line, right for widths below one pixel too.
float BoxCoverage(float distance, float width) {
  const float d = std::abs(distance), half = 0.5f * width;
  return std::max(0.0f, std::min(d + half, 0.5f) - std::max(d - half, -0.5f));
}

// Lines per patch of strokes laid together.
constexpr int kPatchLines = 5;

int FloorDiv(int a, int b) { return a >= 0 ? a / b : -((-a + b - 1) / b); }

// A line's place 0..1 in the base-2 radical inverse of its index (van der Corput): the lines
// of rank below r are every 1/r-th line, evenly spaced, for any r = 2^-k and any offset.
float LineRank(uint32_t line) {
  uint32_t v = line;
  v = ((v >> 1) & 0x55555555u) | ((v & 0x55555555u) << 1);
  v = ((v >> 2) & 0x33333333u) | ((v & 0x33333333u) << 2);
  v = ((v >> 4) & 0x0f0f0f0fu) | ((v & 0x0f0f0f0fu) << 4);
  v = ((v >> 8) & 0x00ff00ffu) | ((v & 0x00ff00ffu) << 8);
  v = (v >> 16) | (v << 16);
  return float(v >> 8) * (1.0f / 16777216.0f);
}

struct Layer {
  glm::vec3 normal, along;
  uint32_t salt;
  float keep;  // share of its strokes drawn
};

}  // namespace

HatchFrame HatchFrameFor(float angle_deg, const Camera& reference) {
  const float a = glm::radians(angle_deg);
  HatchFrame f;
  f.along = glm::normalize(reference.CameraToWorld(glm::vec3(std::cos(a), std::sin(a), 0.0f)));
  f.normal = glm::normalize(reference.CameraToWorld(glm::vec3(-std::sin(a), std::cos(a), 0.0f)));
  return f;
}

HatchGeometry MakeHatchGeometry(const HatchingStyle& style, const Camera& reference,
                                const glm::vec3& origin, float pixel_world,
                                const HatchPatches* patches) {
  HatchGeometry geo;
  geo.layer = HatchFrameFor(style.angle_deg, reference);
  geo.cross = HatchFrameFor(style.cross_angle_deg, reference);
  geo.origin = origin;
  geo.spacing_world = style.spacing_px * pixel_world;
  geo.period_world = style.length_px * pixel_world / std::max(1.0f - style.gap, 0.1f);
  if (patches && !patches->Empty() && style.patch_px > 0) {
    geo.patches = patches;
    PatchFrames(*patches, geo.layer.normal, style.form, style.patch_jitter_deg, 0.0f,
                &geo.patch_layer);
    PatchFrames(*patches, geo.layer.normal, style.form, style.patch_jitter_deg,
                style.cross_angle_deg - style.angle_deg, &geo.patch_cross);
    // Two sets overlap by a couple of their lines where they meet, as a hand's sets do.
    geo.seam_world = std::min(0.25f * patches->cell_world, 2.0f * geo.spacing_world);
  }
  return geo;
}

void LayHatching(const GBuffer& g, const Camera& camera, const Image& wash,
                 const HatchGeometry& geo, const HatchingStyle& style,
                 const HatchRestraint& restraint, float scale, uint32_t seed, Image* out) {
  const int w = g.width, h = g.height;
  out->Reset(w, h, 1, 0.0f);
  if (style.density <= 0 || style.opacity <= 0 || !(geo.spacing_world > 0) ||
      !(geo.period_world > 0))
    return;
  const CameraFrame frame = camera.Frame();
  const float inv_spacing = 1.0f / geo.spacing_world, inv_period = 1.0f / geo.period_world;
  const float full_width = std::max(style.width_px * scale, 0.3f);
  const float wobble_px = style.wobble_px * scale;
  // A line lays no ink on a pixel farther (px) from it than this: half the widest stroke, its
  // waver (the noise is within [-1, 1]; 1.01 covers its rounding) and half the pixel's box.
  const float reach = 0.5f + 0.5f * full_width + 1.01f * wobble_px + 1e-3f;
  const Layer layers[2] = {
      {geo.layer.normal, geo.layer.along, 0u, style.density},
      {geo.cross.normal, geo.cross.along, kCross, style.density * style.cross}};
  const int layer_count = style.cross > 0 ? 2 : 1;
  const HatchPatches* patches = geo.UsesPatches() ? geo.patches : nullptr;
  // Lines less than about three pixels apart cannot be drawn as lines (a thumbnail, a zoomed-out
  // orbit): they give way to their mean tone, which is what the eye sees of them.
  const float as_lines = Smoothstep(1.5f, 3.0f, style.spacing_px * scale);
  const float stroke_share = (1.0f - style.gap) * (1.0f - style.taper);
  const float inv_opacity = 1.0f / style.opacity;
  // The share of a stroke's ink the restraint leaves over wash density d (all of it without one).
  const bool restrained = restraint.restraint > 0.0f;
  auto allowed = [&](float d) {
    return restrained ? std::min(1.0f, restraint.MaxInk(d) * inv_opacity) : 1.0f;
  };

  // The ink of one family of lines (the planes of `normal` through `site`, split into strokes
  // along `along`) at pixel (x, y), hit point p (less geo.origin), screen derivatives dpdx and
  // dpdy; reach_share (0..1] thins the strokes where a patch's family runs past its edge.
  // *most: the largest restrained weight of the strokes laid here.
  auto family_ink = [&](int x, int y, size_t i, const glm::vec3& p, const glm::vec3& dpdx,
                        const glm::vec3& dpdy, const glm::vec3& normal, const glm::vec3& along,
                        uint32_t salt, float keep, float layer_share, float reach_share,
                        float* most) {
    const float phi = glm::dot(p, normal) * inv_spacing;
    const float gradient =
        Hypot(glm::dot(dpdx, normal), glm::dot(dpdy, normal)) * inv_spacing;  // lines per pixel
    if (!(gradient > 1e-6f)) return 0.0f;
    // Where the surface turns away the lines crowd together; they fade before they merge.
    const float crowding = Smoothstep(1.5f * full_width, 3.0f * full_width, 1.0f / gradient);
    if (crowding <= 0.0f) return 0.0f;
    float tone = 0.0f;
    if (as_lines < 1.0f) {
      // The mean over the strokes: their share of the line times the share of them that
      // appear at this shade (the thresholds are uniform on 0..0.8, each fading over 0.2).
      const float appear = std::clamp((layer_share - 0.1f) / 0.8f, 0.0f, 1.0f);
      const float weight = allowed(wash.pixels[i]);
      *most = std::max(*most, weight);
      tone = std::min(1.0f, full_width * gradient) * stroke_share * keep * appear * crowding *
             weight * reach_share;
    }
    if (as_lines <= 0.0f) return tone;
    const float psi = glm::dot(p, along) * inv_period;
    // psi's screen gradient: how far (pixels) the stroke's middle lies from this pixel.
    const float psi_x = glm::dot(dpdx, along) * inv_period,
                psi_y = glm::dot(dpdy, along) * inv_period;
    const float psi_g2 = psi_x * psi_x + psi_y * psi_y;
    float line_ink = 0.0f;
    const int first = FloorToInt(phi);
    for (int line = first; line <= first + 1; ++line) {
      if (std::abs(phi - float(line)) > reach * gradient) continue;  // out of its reach
      const uint32_t li = uint32_t(line) + salt;
      // The hand lays strokes in patches of neighbouring lines that start and end nearly
      // together; each line is off its patch by a little.
      const uint32_t group = uint32_t(FloorDiv(line, kPatchLines)) + salt;
      const float along_line =
          psi + HashUnit(group, kOffset, seed) + 0.12f * (HashUnit(li, kOffset + 1, seed) - 0.5f);
      const int stroke = FloorToInt(along_line);
      const uint32_t si = uint32_t(stroke);
      if (HashUnit(li, si + kKeep, seed) >= keep) continue;
      const float gap = std::min(0.9f, style.gap * (0.4f + 1.2f * HashUnit(li, si + kGap, seed)));
      const float t = (along_line - float(stroke)) / (1.0f - gap);  // 0..1 over the stroke
      if (t >= 1.0f) continue;
      // The stroke appears where the shade passes its line's threshold, and the lines' thresholds
      // are nested (the line's rank in the base-2 radical inverse, Praun et al.'s tonal art map):
      // a lighter tone keeps every other line, then every fourth, so tone goes by spacing; a
      // quarter of each threshold is the stroke's own, so the sets' ends are not ruled.
      const float need = 0.8f * (0.75f * LineRank(li) + 0.25f * HashUnit(li, si + kShade, seed));
      const float presence = Smoothstep(need, need + 0.2f, layer_share) * reach_share;
      if (presence <= 0.0f) continue;
      const float taper =
          style.taper > 0 ? std::min({1.0f, t / style.taper, (1.0f - t) / style.taper}) : 1.0f;
      const float waver =
          wobble_px * gradient *
          ValueNoise(2.0f * along_line, float(line & 0xffff), seed ^ (kWobble + li));
      const float distance_px = (phi - float(line) - waver) / gradient;
      const float c = BoxCoverage(distance_px, full_width * taper * presence);
      if (c <= 0.0f) continue;
      float weight = 1.0f;
      if (restrained) {
        // The wash under the stroke's middle (this pixel's where the surface ends first).
        float under = wash.pixels[i];
        if (psi_g2 > 1e-12f) {
          const float to_middle = (0.5f - t) * (1.0f - gap);  // in psi
          const int mx = RoundToInt(float(x) + to_middle * psi_x / psi_g2);
          const int my = RoundToInt(float(y) + to_middle * psi_y / psi_g2);
          if (mx >= 0 && my >= 0 && mx < w && my < h && g.prim[g.Index(mx, my)] != kNoFace)
            under = wash.pixels[g.Index(mx, my)];
        }
        weight = allowed(under);
      }
      *most = std::max(*most, weight);
      line_ink = std::max(line_ink, c * crowding * weight);
    }
    return as_lines * line_ink + (1.0f - as_lines) * tone;
  };

  // One row of the box: `here`, `above` and `below` hold the hit points (less geo.origin) of
  // rows y, y - 1 and y + 1 from box.x0 on, read only where those pixels are covered.
  const PixelRect box = g.CoveredBox();
  auto hatch_row = [&](int y, const glm::vec3* here, const glm::vec3* above,
                       const glm::vec3* below) {
    for (int x = box.x0; x < box.x1; ++x) {
      const size_t i = g.Index(x, y);
      if (g.prim[i] == kNoFace) continue;
      const float share =
          Smoothstep(style.threshold, style.threshold + style.softness, wash.pixels[i]);
      if (share <= 0.0f) continue;
      const int bx = x - box.x0;
      const glm::vec3 p = here[bx];
      const float depth = g.depth[i];
      // A neighbour counts for the screen gradient only on the same surface.
      const float jump = 3.0f * frame.PixelWorldSize(depth);
      auto same = [&](int nx, int ny) {
        if (nx < 0 || ny < 0 || nx >= w || ny >= h) return false;
        const size_t j = g.Index(nx, ny);
        return g.prim[j] != kNoFace && std::abs(g.depth[j] - depth) < jump;
      };
      const bool l = same(x - 1, y), r = same(x + 1, y), u = same(x, y - 1), d = same(x, y + 1);
      if (!(l || r) || !(u || d)) continue;  // a single pixel of surface: no direction to hatch
      const glm::vec3 px0 = l ? here[bx - 1] : p;
      const glm::vec3 px1 = r ? here[bx + 1] : p;
      const glm::vec3 py0 = u ? above[bx] : p;
      const glm::vec3 py1 = d ? below[bx] : p;
      const glm::vec3 dpdx = (px1 - px0) / float(int(l) + int(r));
      const glm::vec3 dpdy = (py1 - py0) / float(int(u) + int(d));

      // The patches this pixel's strokes come from: its own (the nearest site) and, within
      // geo.seam_world of the edge, its neighbour's, whose strokes run on past the edge and thin
      // out, so two sets cross where they meet.
      uint32_t patch_of[2] = {0, 0};
      float patch_reach[2] = {1.0f, 0.0f};
      int patch_count = 1;
      if (patches) {
        const glm::uvec2 two = patches->face_patches[g.prim[i]];
        const glm::vec3 a = patches->patches[two.x].site - geo.origin,
                        b = patches->patches[two.y].site - geo.origin;
        const float da = glm::dot(p - a, p - a), db = glm::dot(p - b, p - b);
        const bool a_nearer = da <= db;
        patch_of[0] = a_nearer ? two.x : two.y;
        patch_of[1] = a_nearer ? two.y : two.x;
        const float apart = glm::length(a - b);
        const float to_edge = apart > 0.0f ? std::abs(db - da) / (2.0f * apart) : 0.0f;
        patch_reach[1] = 1.0f - Smoothstep(0.0f, geo.seam_world, to_edge);
        patch_count = patch_reach[1] > 0.0f && two.x != two.y ? 2 : 1;
      }

      float ink = 0.0f;
      float most = 0.0f;  // the largest restrained weight of the strokes laid here
      for (int k = 0; k < layer_count; ++k) {
        const Layer& layer = layers[k];
        // The crossing layer only in the deepest shade.
        const float layer_share = k == 0 ? share : Smoothstep(0.7f, 1.0f, share);
        if (layer_share <= 0.0f) continue;
        for (int q = 0; q < patch_count; ++q) {
          float family;
          if (patches) {
            const HatchPatches::Patch& patch = patches->patches[patch_of[q]];
            const PatchFrame& pf = (k == 0 ? geo.patch_layer : geo.patch_cross)[patch_of[q]];
            family = family_ink(x, y, i, p - (patch.site - geo.origin), dpdx, dpdy, pf.normal,
                                pf.along, layer.salt + patch.salt * 0x9e3779b1u, layer.keep,
                                layer_share, patch_reach[q], &most);
          } else {
            family = family_ink(x, y, i, p, dpdx, dpdy, layer.normal, layer.along, layer.salt,
                                layer.keep, layer_share, 1.0f, &most);
          }
          // Ink over ink: a crossing stroke darkens what it crosses.
          ink = 1.0f - (1.0f - ink) * (1.0f - family);
        }
      }
      // Ink over ink darkens a crossing, but not past what the restraint allows one stroke.
      out->pixels[i] = style.opacity * std::min(ink, most);
    }
  };
  // A pixel reads its own hit point and its four neighbours': each row's points
  // are made once, in a ring of three rows, rather than up to five times per pixel.
  const size_t box_w = size_t(box.x1 - box.x0);
  const tbb::blocked_range<int> box_rows(box.y0, box.y1);
  tbb::parallel_for(box_rows, [&](const tbb::blocked_range<int>& rows) {
    std::vector<glm::vec3> ring(3 * box_w);
    auto row_points = [&](int y) { return &ring[size_t((y + 3) % 3) * box_w]; };
    auto make_points = [&](int y) {
      glm::vec3* points = row_points(y);
      for (int x = box.x0; x < box.x1; ++x) points[x - box.x0] = g.Position(x, y) - geo.origin;
    };
    if (rows.begin() > box.y0) make_points(rows.begin() - 1);
    make_points(rows.begin());
    for (int y = rows.begin(); y < rows.end(); ++y) {
      if (y + 1 < box.y1) make_points(y + 1);
      hatch_row(y, row_points(y), row_points(y - 1), row_points(y + 1));
    }
  });
}

float HatchPatchCell(const HatchingStyle& style, float pixel_world) {
  const float cell = style.patch_px * pixel_world;
  if (!(style.patch_px > 0) || !(cell > 0) || !std::isfinite(cell)) return 0.0f;
  return std::exp2(std::round(8.0f * std::log2(cell)) / 8.0f);
}

float HatchRestraint::MaxInk(float d) const {
  const float most = 1.0f - floor;
  if (restraint <= 0.0f) return most;
  d = std::clamp(d, 0.0f, 1.0f);
  const float bound = (1.0f - (1.0f - absorbed) / (1.0f - d * absorbed)) / ink;
  return most - restraint * std::max(0.0f, most - bound);
}

HatchRestraint HatchRestraintFor(const Style& style) {
  HatchRestraint r;
  r.restraint = style.hatching.restraint;
  r.floor = style.lines.brightness_dark;
  const glm::vec3 paper = style.paper.color;
  const float paper_luma = std::max(Luma(paper), 1e-4f);
  r.absorbed =
      std::clamp(Luma(paper * (glm::vec3(1.0f) - style.wash.color)) / paper_luma, 0.0f, 0.999f);
  r.ink = std::max(Luma(paper * style.lines.ink_color) / paper_luma, 1e-3f);
  return r;
}

void DarkenLinesByHatching(const Image& hatching, float floor, Image* lines) {
  if (hatching.pixels.size() != lines->pixels.size()) return;
  tbb::parallel_for(size_t(0), lines->pixels.size(), [&](size_t i) {
    lines->pixels[i] = LineUnderHatching(lines->pixels[i], hatching.pixels[i], floor);
  });
}

}  // namespace campelo
