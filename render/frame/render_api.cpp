// The public Render and RenderSession (include/campelo/render.h) over the frame owner
// (render/frame/renderer.h): the view checked and chosen, the frame rendered into passes of the
// call's own, and those passes moved into the public Frame (no pixel copied but the G-buffer's,
// which the Frame gives as images).
#include <campelo/render.h>

#include <algorithm>
#include <mutex>
#include <utility>

#include "core/error.h"
#include "render/exemplar/by_example.h"
#include "render/frame/renderer.h"
#include "render/frame/view_choice.h"
#include "render/view/camera.h"

namespace campelo {
namespace {

Frame FrameFrom(RenderPasses&& p, const View& view) {
  Frame frame;
  frame.final_image = std::move(p.final_image);
  frame.lines = std::move(p.lines);
  frame.lines_geometry = std::move(p.geometry_coverage);
  frame.lines_normal_depth = std::move(p.normal_depth_strength);
  frame.shading = std::move(p.shading);
  frame.shadow = std::move(p.shadow);
  frame.wash = std::move(p.wash);
  frame.heightening = std::move(p.heightening);
  frame.hatching = std::move(p.hatching);
  frame.paper = std::move(p.paper);
  const GBuffer& g = p.gbuffer;
  frame.mask = CoverageMask(g);
  frame.depth = Image(g.width, g.height, 1);
  std::copy(g.depth.begin(), g.depth.end(), frame.depth.pixels.begin());
  frame.normal = Image(g.width, g.height, 3);
  for (size_t i = 0; i < g.normal.size(); ++i)
    for (int c = 0; c < 3; ++c)
      frame.normal.pixels[3 * i + c] = g.prim[i] != kNoFace ? g.normal[i][c] : 0.0f;
  frame.view = view;
  frame.total_ms = p.timings.total_ms;
  return frame;
}

void CheckInputs(const View& view, const Style& style, const RenderOptions& options) {
  std::string why;
  if (!options.IsValid(&why)) throw InputError(why);
  if (!view.IsValid(&why)) throw InputError(why);
  if (!style.IsValid(&why)) throw InputError("style: " + why);
}

Frame RenderWith(Renderer& renderer, View view, const Style& style, const RenderOptions& options) {
  CheckInputs(view, style, options);
  if (options.view_choice == "auto" && !view.azimuth_deg) {
    const AutoView chosen = ChooseAutoView(renderer, view);
    if (!chosen.front_kept)  // light and view chosen together
      view.azimuth_deg = view.light_azimuth_deg = chosen.azimuth_deg;
  }
  renderer.UseReferenceStages(options.reference);
  const Camera camera = view.CameraFor(renderer.bounds());
  const Camera reference = view.LightReferenceFor(renderer.bounds());
  RenderPasses passes;
  renderer.Render(camera, LightToWorld(style, reference), style, &reference, &passes);
  std::optional<ByExampleResult> by_example;
  if (options.exemplar) {
    Exemplar exemplar = *options.exemplar;
    CheckExemplar(&exemplar);
    by_example = RenderByExample(passes, style, exemplar);
  }
  Frame frame = FrameFrom(std::move(passes), view);
  if (by_example) {
    frame.procedural = std::move(frame.final_image);
    frame.final_image = std::move(by_example->image);
    frame.total_ms += by_example->total_ms;
  }
  return frame;
}

}  // namespace

bool RenderOptions::IsValid(std::string* why) const {
  if (view_choice == "front" || view_choice == "auto") return true;
  *why = "view: 'auto' or 'front', not '" + view_choice + "'";
  return false;
}

Frame Render(const Mesh& mesh, const Style& style, const View& view, const RenderOptions& options) {
  CheckInputs(view, style, options);  // before the BVH is built
  Renderer renderer(mesh);
  return RenderWith(renderer, view, style, options);
}

struct RenderSession::Impl {
  std::shared_ptr<const Mesh> mesh;
  // One frame at a time: the renderer's buffers and caches are the frame's scratch, so a second
  // thread waits rather than writing into them (two Python threads on one Renderer freed its
  // buffers twice).
  std::mutex frame_mutex;
  Renderer renderer;
  explicit Impl(std::shared_ptr<const Mesh> m) : mesh(std::move(m)), renderer(*mesh) {}
};

RenderSession::RenderSession(std::shared_ptr<const Mesh> mesh) {
  if (!mesh) throw InputError("RenderSession: no mesh");
  impl_ = std::make_unique<Impl>(std::move(mesh));
}
RenderSession::RenderSession(RenderSession&&) noexcept = default;
RenderSession& RenderSession::operator=(RenderSession&&) noexcept = default;
RenderSession::~RenderSession() = default;

Frame RenderSession::Render(const View& view, const Style& style, const RenderOptions& options) {
  const std::lock_guard<std::mutex> one_frame_at_a_time(impl_->frame_mutex);
  return RenderWith(impl_->renderer, view, style, options);
}

const Mesh& RenderSession::mesh() const { return *impl_->mesh; }

}  // namespace campelo
