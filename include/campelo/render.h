// campelo's public tier: a mesh drawn in a style from a view (paper §3, Fig. 7) — every pass of
// the frame as an image. One frame: Render. Many frames of one mesh (an orbit, a parameter
// sweep): a RenderSession, which builds the mesh's BVH once and keeps what frames share.
#pragma once

#include <campelo/image.h>
#include <campelo/mesh.h>
#include <campelo/style.h>
#include <campelo/view.h>

#include <array>
#include <memory>
#include <optional>
#include <string>
#include <vector>

namespace campelo {

// Drawing by example (`campelo render --exemplar`): a crop of a drawing's scan whose marks the
// frame is drawn in, where the procedural render puts wash, white and line
// (render/exemplar/by_example.h; keys exemplar.* of the style).
struct DrawingExemplar {
  std::string source = "exemplar";  // the scan's name, for messages
  Image rgb;                        // the crop, RGB, encoded [0, 1]
  std::vector<glm::vec2> figure;    // the figure polygon in crop pixels; empty: the whole crop
  Image paper;                      // blank paper (RGB) of the same sheet; optional when the crop
                                    // has bare sheet around its figure
  std::vector<std::string> notes;   // what the checks changed (a huge crop scaled down)
};

// A crop of a scan file: rect and paper x, y, w, h in scan pixels (no rect: the whole scan), the
// polygon in scan pixels. Throws InputError naming the file and the flag for a crop under 64 px,
// one leaving the scan, a polygon outside it, a figure of blank paper, or no blank paper at all.
DrawingExemplar LoadDrawingExemplar(const std::string& scan,
                                    const std::optional<std::array<int, 4>>& rect,
                                    const std::vector<glm::vec2>& polygon,
                                    const std::optional<std::array<int, 4>>& paper);

struct RenderOptions {
  // "front": the view as given. "auto": a view without an azimuth is turned to the mesh's most
  // telling azimuth unless its front is as good (`campelo render --view auto`).
  std::string view_choice = "front";
  // Every stage in its plain form (render/reference/): the same frame bit for bit, about 3.5
  // times slower; for bisecting an artefact.
  bool reference = false;
  // When set, the frame's final image is drawn by example (Frame::procedural keeps the render).
  std::shared_ptr<const DrawingExemplar> exemplar;
  bool IsValid(std::string* why) const;
};

// What a frame leaves behind. Images are H×W (one channel) unless noted; an empty image is a
// pass the style does not make (wash, heightening and hatching belong to the media model).
struct Frame {
  Image final_image;         // H×W×3, the drawing
  Image procedural;          // H×W×3, the render before drawing by example; empty without one
  Image lines;               // the composite line tone, brightness_dark .. 1
  Image lines_geometry;      // anti-aliased coverage of the visible object-space lines
  Image lines_normal_depth;  // the normal-depth line strength, 0 none .. 1 strongest
  Image shading;             // H×W×3, shaded and shadowed, before the lines
  Image shadow;              // the filtered shadow, 0 lit .. 1 shadow
  Image wash;                // wash density, 0 none .. 1 the full colour
  Image heightening;         // white opacity laid
  Image hatching;            // pen hatching ink in the shade, 0 .. 1
  Image paper;               // the sheet's texture factors (H×W×3 when foxed); may be empty
  Image mask;                // 1 on the figure, 0 on the sheet
  Image depth;               // view depth along the camera axis, world units; +inf off the figure
  Image normal;              // H×W×3 unit world-space normal, turned toward the eye; 0 off it
  View view;                 // the view drawn (with the azimuth "auto" chose)
  double total_ms = 0;       // wall time of the frame
};

// One frame from nothing: builds the BVH, renders, returns the passes. Throws InputError for an
// invalid view, style or options.
Frame Render(const Mesh& mesh, const Style& style, const View& view,
             const RenderOptions& options = {});

class RenderSession {
 public:
  explicit RenderSession(std::shared_ptr<const Mesh> mesh);  // builds the BVH
  RenderSession(RenderSession&&) noexcept;
  RenderSession& operator=(RenderSession&&) noexcept;
  ~RenderSession();

  // As Render, on this session's mesh. Frames of one session share the shadow map and the
  // sheet's textures while their keys hold; a session renders one frame at a time (a call from
  // another thread waits for the frame in progress).
  Frame Render(const View& view, const Style& style, const RenderOptions& options = {});
  const Mesh& mesh() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace campelo
