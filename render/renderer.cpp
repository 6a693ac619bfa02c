#include "render/renderer.h"

#include <tbb/parallel_for.h>
#include <tbb/task_group.h>

#include <cmath>

#include "core/error.h"
#include "core/timer.h"
#include "render/composite.h"
#include "render/hatching.h"
#include "render/image_lines.h"
#include "render/paper_texture.h"
#include "render/pen_strokes.h"
#include "render/shading.h"
#include "render/tone_table.h"
#include "render/wash.h"

namespace campelo {
namespace {

using StageClock = Stopwatch;

}  // namespace

float ScaledLineWidth(const LineStyle& style, int image_height) {
  return style.width_px * float(image_height) / style.reference_height_px;
}

glm::vec3 LightToWorld(const Style& style, const Camera& reference) {
  return glm::normalize(reference.CameraToWorld(style.light.direction));
}

Renderer::Renderer(const Mesh& mesh)
    : mesh_(mesh), bounds_(mesh.Bounds()), scene_(mesh), feature_finder_(mesh) {}

const ShadowMap& Renderer::ShadowMapFor(const glm::vec3& to_light, const Camera& camera,
                                        const ShadowStyle& style, double* ms) {
  StageClock clock;
  // Made for the whole sheet: every window of it shares one map.
  const int sheet_w = camera.SheetWidth(), sheet_h = camera.SheetHeight();
  if (!shadow_valid_ || !shadow_map_ || to_light != shadow_light_ || sheet_w != shadow_w_ ||
      sheet_h != shadow_h_ || style.map_scale != shadow_scale_) {
    if (!shadow_map_) shadow_map_.emplace();
    BuildShadowMap(scene_, bounds_, to_light, sheet_w, sheet_h, style, &*shadow_map_);
    shadow_valid_ = true;
    shadow_light_ = to_light;
    shadow_w_ = sheet_w;
    shadow_h_ = sheet_h;
    shadow_scale_ = style.map_scale;
  }
  *ms = clock.LapMs();
  return *shadow_map_;
}

const RenderPasses& Renderer::Render(const Camera& camera, const glm::vec3& to_light,
                                     const Style& style, const Camera* reference) {
  RenderPasses& passes = passes_;
  StageTimings& t = passes.timings;
  t = StageTimings{};
  StageClock total, clock;
  const int w = camera.width, h = camera.height;
  // Sizes in the style are given at lines.reference_height_px of the whole sheet; a window of
  // it draws at the sheet's scale, with its textures at the sheet's coordinates.
  const int sheet_h = camera.SheetHeight();
  const SheetWindow window{camera.window_x, camera.window_y, camera.SheetWidth(), sheet_h};
  const float scale = float(sheet_h) / style.lines.reference_height_px;
  const bool media = style.shading.model == ShadingModel::kMedia;

  // N·L, read by the media and by the pen's light rule alike, is made with the G-buffer.
  if (media || (style.lines.enabled && style.pen.enabled))
    RenderGBuffer(scene_, mesh_, camera, style.shading.smooth_angle_deg, &passes.gbuffer, to_light,
                  &light_);
  else
    RenderGBuffer(scene_, mesh_, camera, style.shading.smooth_angle_deg, &passes.gbuffer);
  const GBuffer& g = passes.gbuffer;
  t.gbuffer_ms = clock.LapMs();

  // The shading (shadow, wash, white, hatching) and the lines depend only on the G-buffer and
  // the light, so they run side by side: each stage is parallel within itself, and the lines'
  // serial steps (chaining, the strokes' density) fill the other core. Each branch has its own
  // buffers; the lines use their two output passes as scratch until they write them.
  auto shade = [&] {
    StageClock clock;
    passes.shadow.Resize(w, h, 1);
    if (style.shadows.enabled) {
      const ShadowMap& map = ShadowMapFor(to_light, camera, style.shadows, &t.shadow_map_ms);
      clock.LapMs();
      FilteredShadow(g, map, style.shadows, &passes.shadow.pixels);
      t.pcf_ms = clock.LapMs();
    } else {
      passes.shadow.Reset(w, h, 1, 0.0f);
    }
    if (!media) {
      ShadeImage(g, camera, to_light, style, &passes.shading);
      ApplyShadows(g, passes.shadow.pixels, style, &passes.shading);
      for (Image* unused :
           {&passes.wash, &passes.heightening_share, &passes.heightening, &passes.hatching})
        *unused = Image();
      passes.heightening_strokes.clear();
      t.shading_ms = clock.LapMs();
      return;
    }
    // The softened shadow and the recesses' neighbourhoods are read per pixel as the tone is
    // laid: one pass over the figure for the three. Their low-resolution blocks and blurs live
    // in the hatching and heightening passes, which are filled afresh after the tone: the
    // full-resolution scratches then keep one size from frame to frame (a vector grown back
    // within its capacity is zero-filled: 13 MB a frame at 1024²).
    const SoftShadowField soft_shadow =
        MakeSoftShadow(g, window, style.wash.shadow_soften_px * scale, passes.shadow,
                       &passes.hatching, &passes.heightening);
    const CavityField cavity(g, camera, style, scale, &cavity_means_, &passes.heightening);
    ToneImage(g, light_, soft_shadow, ToneTable(style), &cavity, &passes.wash,
              &passes.heightening_share);
    const WashTextureKey key(style, scale, w, h, window);
    if (!wash_texture_key_ || !(*wash_texture_key_ == key)) {
      MakeWashTexture(style, scale, w, h, window, &wash_texture_);
      wash_texture_key_ = key;
    }
    WorkWash(g, style, scale, wash_texture_, &passes.wash, &blurred_, &passes.shading);
    t.shading_ms = clock.LapMs();
    const float reference_depth = camera.Frame().Project(bounds_.Center()).z;
    LayHeightening(mesh_, g, camera, passes.heightening_share, light_, style, scale,
                   std::max(reference_depth, 1e-6f), &heightening_buffers_, &blurred_, &scratch_,
                   &passes.heightening_strokes, &passes.heightening, &passes.shading);
    t.heightening_ms = clock.LapMs();
    const HatchGeometry hatch =
        MakeHatchGeometry(style.hatching, reference ? *reference : camera, bounds_.Center(),
                          scale * camera.PixelWorldSize(std::max(reference_depth, 1e-6f)));
    LayHatching(g, camera, passes.wash, hatch, style.hatching, HatchRestraintFor(style), scale,
                uint32_t(style.paper.seed), &passes.hatching);
    t.hatching_ms = clock.LapMs();
  };

  auto draw_lines = [&] {
    passes.visible_lines.segments.clear();
    passes.pen_strokes.Clear();
    if (!style.lines.enabled) {
      passes.geometry_coverage.Reset(w, h, 1, 0.0f);
      passes.normal_depth_strength.Reset(w, h, 1, 0.0f);
      return;
    }
    StageClock clock;
    feature_finder_.Find(camera, style.lines, &features_);
    passes.visible_lines = VisibleSegments(mesh_, features_, camera, g, style.lines);
    const double find_ms = clock.LapMs();
    Image* scratch_a = &passes.lines;              // written by the composite, after the join
    Image* scratch_b = &passes.geometry_coverage;  // written below, after its last use here
    const int step = std::max(1, int(std::lround(scale)));
    NormalDepthLines(g, camera, glm::length(bounds_.Extent()), style.lines, step,
                     &passes.normal_depth_strength);
    SuggestiveContours(g, camera, style.lines, scale, &passes.normal_depth_strength, scratch_a,
                       scratch_b);
    if (style.pen.enabled) {
      // The image-space lines under the same light rule as the strokes.
      Image& nd = passes.normal_depth_strength;
      tbb::parallel_for(0, h, [&](int y) {
        for (int x = 0; x < w; ++x) {
          float& v = nd.pixels[size_t(y) * w + x];
          if (v <= 0.0f) continue;
          float l = 0.0f;
          glm::vec3 p;
          const size_t i = g.Index(x, y);
          if (g.prim[i] != kNoFace)
            v = std::min(1.0f, v * InkWeight(style.pen, light_.pixels[i]));
          else if (SurfaceNear(g, light_, glm::vec2(x + 0.5f, y + 0.5f), &l, &p))
            v = std::min(1.0f, v * InkWeight(style.pen, l));
        }
      });
    }
    t.image_lines_ms = clock.LapMs();
    if (!style.pen.enabled) {
      RasterizeLines(passes.visible_lines, w, h, ScaledLineWidth(style.lines, sheet_h),
                     &passes.geometry_coverage);
    } else {
      const float reference_depth = std::max(camera.Frame().Project(bounds_.Center()).z, 1e-6f);
      BuildPenStrokes(ChainSegments(passes.visible_lines), g, light_, camera, style, scale,
                      reference_depth, &passes.pen_strokes);
      ControlLineDensity(style.pen, scale, g, &passes.pen_strokes, &passes.normal_depth_strength,
                         scratch_a, scratch_b);
      passes.geometry_coverage.Reset(w, h, 1, 0.0f);
      RasterizeStrokes(passes.pen_strokes.strokes, &passes.geometry_coverage);
    }
    t.object_lines_ms = find_ms + clock.LapMs();
  };

  {
    tbb::task_group side_by_side;
    side_by_side.run(draw_lines);
    try {
      shade();
    } catch (...) {
      side_by_side.wait();  // the lines still use the G-buffer: let them end first
      throw;
    }
    side_by_side.wait();  // rethrows the lines' exception, if any
  }
  clock.LapMs();

  LineStyle composite = style.lines;
  if (style.pen.enabled) composite.geometry_weight = style.pen.ink;
  // Darkened by the hatching in the same pass, where there is one (the media model's).
  const bool hatched = passes.hatching.pixels.size() == passes.geometry_coverage.pixels.size();
  CompositeLines(passes.geometry_coverage, passes.normal_depth_strength, composite, &blurred_,
                 &scratch_, &passes.lines, hatched ? &passes.hatching : nullptr);
  // The sheet's texture depends only on the paper keys and the size (the scale follows from
  // the height and lines.reference_height_px): kept between frames.
  if (!paper_style_ || !(*paper_style_ == style.paper) || paper_width_ != w || paper_height_ != h ||
      paper_scale_ != scale || !(paper_window_ == window)) {
    MakePaperTexture(style.paper, scale, w, h, window, &passes.paper);
    paper_style_ = style.paper, paper_width_ = w, paper_height_ = h, paper_scale_ = scale;
    paper_window_ = window;
  }
  DarkenByLines(passes.shading, passes.lines, passes.paper, style.lines, &passes.final_image);
  t.composite_ms = clock.LapMs();
  t.total_ms = total.LapMs();
  return passes;
}

Image LineTone(const Image& strength) {
  Image out = strength;
  for (float& v : out.pixels) v = 1.0f - v;
  return out;
}

Image CoverageMask(const GBuffer& g) {
  Image mask(g.width, g.height, 1);
  for (size_t i = 0; i < mask.pixels.size(); ++i) mask.pixels[i] = g.prim[i] != kNoFace;
  return mask;
}

}  // namespace campelo

namespace campelo {

const RenderPasses& Renderer::Render(const View& view, const Style& style) {
  const Camera camera = view.CameraFor(bounds_);
  const Camera reference = view.LightReferenceFor(bounds_);
  return Render(camera, LightToWorld(style, reference), style, &reference);
}

RenderPasses Render(const Mesh& mesh, const Style& style, const View& view) {
  std::string why;
  if (!view.IsValid(&why)) throw InputError(why);
  if (!style.IsValid(&why)) throw InputError("style: " + why);
  Renderer renderer(mesh);
  return renderer.Render(view, style);
}

}  // namespace campelo
