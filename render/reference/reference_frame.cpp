#include "render/reference/reference_frame.h"

#include <algorithm>

#include "core/timer.h"
#include "render/composite/composite.h"
#include "render/lines/image_lines.h"
#include "render/lines/object_lines.h"
#include "render/lines/pen_strokes.h"
#include "render/lines/suggestive_contours.h"
#include "render/media/hatching.h"
#include "render/media/heightening.h"
#include "render/media/shading.h"
#include "render/media/shadow_map.h"
#include "render/media/tone_table.h"
#include "render/media/wash.h"
#include "render/reference/plain_stages.h"
#include "render/sheet/paper_texture.h"
#include "render/sheet/stroke_raster.h"

namespace campelo::reference {
namespace {

struct Frame {
  const Mesh& mesh;
  const RayScene& scene;
  const Camera& camera;
  glm::vec3 to_light;
  const Style& style;
  const Camera& hatch_reference;
  Bounds3 bounds;
  SheetWindow window;
  float scale = 1, reference_depth = 1;
  int w = 0, h = 0;
};

void Shade(const Frame& f, const GBuffer& g, const Image& light, RenderPasses* p) {
  const Style& style = f.style;
  p->shadow.Reset(f.w, f.h, 1, 0.0f);
  if (style.shadows.enabled) {
    ShadowMap map;
    BuildShadowMap(f.scene, f.bounds, f.to_light, f.camera.SheetWidth(), f.camera.SheetHeight(),
                   style.shadows, &map);
    reference::FilteredShadow(g, map, style.shadows, &p->shadow.pixels);
  }
  if (style.shading.model != ShadingModel::kMedia) {
    ShadeImage(g, f.camera, f.to_light, style, &p->shading);
    ApplyShadows(g, p->shadow.pixels, style, &p->shading);
    for (Image* unused : {&p->wash, &p->heightening_share, &p->heightening, &p->hatching})
      *unused = Image();
    p->heightening_strokes.clear();
    return;
  }
  Image soft, a, b;
  SoftenShadow(g, f.window, style.wash.shadow_soften_px * f.scale, p->shadow, &soft, &a, &b);
  ToneImage(g, light, soft, ToneTable(style), &p->wash, &p->heightening_share);
  LayCavityWash(g, f.camera, style, f.scale, &p->wash, &a, &b);
  Image texture;
  MakeWashTexture(style, f.scale, f.w, f.h, f.window, &texture);
  PoolWashAtContour(g, style, f.scale, &p->wash, &a, &b);
  WorkWash(g, style, f.scale, texture, &p->wash, &a);
  WashOverPaper(g, p->wash, style, &p->shading);
  LayDarkAccents(g, CavityField(g, f.camera, style, f.scale, &a, &b), p->heightening_share, style,
                 &p->shading);
  SeedCandidates candidates;
  std::vector<StrokeSeed> seeds;
  const float pixel_world = f.scale * f.camera.PixelWorldSize(f.reference_depth);
  const uint32_t seed = uint32_t(style.paper.seed);
  HatchPatches white_patches, pen_patches;
  BuildHatchPatches(f.mesh, HatchPatchCell(WhiteHatchingStyle(style.heightening), pixel_world),
                    f.bounds.Center(), seed, &white_patches);
  BuildHatchPatches(f.mesh, HatchPatchCell(style.hatching, pixel_world), f.bounds.Center(), seed,
                    &pen_patches);
  Image white_hatching;
  LayWhiteHatching(g, f.camera, p->heightening_share, f.hatch_reference, f.bounds.Center(),
                   pixel_world, style, f.scale, &white_patches, &white_hatching);
  LayHeightening({f.mesh, g, f.camera, p->heightening_share, light, style, f.scale,
                  f.reference_depth, &white_hatching},
                 &candidates, {&seeds, &a, &b}, {&p->heightening_strokes, &p->heightening});
  LayWhite(p->heightening, style.heightening.color, &p->shading);
  const HatchGeometry hatch = MakeHatchGeometry(style.hatching, f.hatch_reference,
                                                f.bounds.Center(), pixel_world, &pen_patches);
  LayHatching(g, f.camera, p->wash, hatch, style.hatching, HatchRestraintFor(style), f.scale, seed,
              &p->hatching);
}

void DrawLines(const Frame& f, const GBuffer& g, const Image& light, RenderPasses* p) {
  const Style& style = f.style;
  p->visible_lines.segments.clear();
  p->pen_strokes.Clear();
  if (!style.lines.enabled) {
    p->geometry_coverage.Reset(f.w, f.h, 1, 0.0f);
    p->normal_depth_strength.Reset(f.w, f.h, 1, 0.0f);
    return;
  }
  const std::vector<FeatureEdge> features =
      reference::FindFeatureEdges(f.mesh, f.camera, style.lines);
  p->visible_lines = VisibleSegments(f.mesh, features, f.camera, g, style.lines);
  const int step = std::max(1, int(std::lround(f.scale)));
  Image a, b;
  NormalDepthLines(g, f.camera, glm::length(f.bounds.Extent()), style.lines, step,
                   &p->normal_depth_strength);
  SuggestiveContours(g, f.camera, style.lines, f.scale, &p->normal_depth_strength, &a, &b);
  if (style.pen.enabled) WeighImageLinesByLight(style.pen, g, light, &p->normal_depth_strength);
  if (!style.pen.enabled) {
    RasterizeLines(p->visible_lines, f.w, f.h, ScaledLineWidth(style.lines, f.camera.SheetHeight()),
                   &p->geometry_coverage);
    return;
  }
  BuildPenStrokes(ChainSegments(p->visible_lines), g, light, f.camera, style, f.scale,
                  f.reference_depth, &p->pen_strokes);
  ControlLineDensity(style.pen, f.scale, g, &p->pen_strokes, &p->normal_depth_strength, &a, &b);
  p->geometry_coverage.Reset(f.w, f.h, 1, 0.0f);
  RasterizeStrokes(p->pen_strokes.strokes, &p->geometry_coverage);
}

}  // namespace

void RenderFrame(const Mesh& mesh, const RayScene& scene, const Camera& camera,
                 const glm::vec3& to_light, const Style& given, const Camera* hatch_reference,
                 RenderPasses* p) {
  const Style style = WithAgedSheet(given);
  Stopwatch total;
  p->timings = StageTimings{};
  const Bounds3 bounds = mesh.Bounds();
  const int sheet_h = camera.SheetHeight();
  const Frame f{mesh,
                scene,
                camera,
                to_light,
                style,
                hatch_reference ? *hatch_reference : camera,
                bounds,
                SheetWindow{camera.window_x, camera.window_y, camera.SheetWidth(), sheet_h},
                float(sheet_h) / style.lines.reference_height_px,
                std::max(camera.Frame().Project(bounds.Center()).z, 1e-6f),
                camera.width,
                camera.height};
  RenderGBuffer(scene, mesh, camera, style.shading.smooth_angle_deg, &p->gbuffer);
  // The stages see the whole image; the pass keeps the box, as the fast G-buffer does.
  const GBuffer g = WithoutCoveredBox(p->gbuffer);
  Image light;
  LightImage(g, to_light, &light);
  Shade(f, g, light, p);
  DrawLines(f, g, light, p);
  LineStyle composite = style.lines;
  if (style.pen.enabled) composite.geometry_weight = style.pen.ink;
  Image blurred, scratch;
  CompositeLines(p->geometry_coverage, p->normal_depth_strength, composite, &blurred, &scratch,
                 &p->lines);
  if (p->hatching.pixels.size() == p->geometry_coverage.pixels.size())
    DarkenLinesByHatching(p->hatching, composite.brightness_dark, &p->lines);
  MakePaperTexture(style.paper, f.scale, f.w, f.h, f.window, &p->paper);
  DarkenByLines(p->shading, p->lines, p->paper, style.lines, &p->final_image);
  p->timings.total_ms = total.LapMs();
}

}  // namespace campelo::reference
