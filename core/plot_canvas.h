// A tiny vector canvas for report figures: the same drawing calls produce an SVG file and a PNG
// (rasterised with OpenCV's anti-aliased primitives), so the two never disagree.
#pragma once

#include <glm/glm.hpp>
#include <string>
#include <vector>

namespace cv {
class Mat;
}

namespace campelo {

// A box in canvas pixels: [x0, x1) × [y0, y1).
struct PlotBounds {
  float x0 = 0, y0 = 0, x1 = 0, y1 = 0;
};

class PlotCanvas {
 public:
  PlotCanvas(int width, int height) : width_(width), height_(height) {}

  // Coordinates in pixels, origin top-left; colours RGB in [0, 1].
  void Line(glm::vec2 a, glm::vec2 b, glm::vec3 color, float width = 1.0f, bool dashed = false);
  void Rect(glm::vec2 origin, glm::vec2 size, glm::vec3 fill);
  void Circle(glm::vec2 center, float radius, glm::vec3 fill);
  // anchor: 0 left, 0.5 centre, 1 right. size: font height in pixels.
  void Text(glm::vec2 at, const std::string& text, float size = 12.0f, float anchor = 0.0f,
            glm::vec3 color = glm::vec3(0.1f), bool vertical = false);

  int width() const { return width_; }
  int height() const { return height_; }

  // What the items cover as laid out (text by the raster font's metrics, which run wider than
  // the SVG's DejaVu Sans, so the SVG fits too).
  PlotBounds LayoutBounds() const;
  // Moves everything right or down so that nothing starts within `margin` of the top-left
  // edges, and widens or heightens the canvas so that nothing ends within it of the others: a
  // plot sized for its data (3 questions or 80) never clips its own title or legend.
  void FitToContent(float margin);
  // The box of the pixels the PNG actually inks, found by drawing onto a canvas padded by `pad`
  // on every side: what lies outside [0, width) × [0, height) would be cut from the figure.
  PlotBounds RenderedInkBounds(int pad = 200) const;

  std::string ToSvg() const;
  void WritePng(const std::string& path) const;  // atomically, through OpenImageIO
  void WriteSvg(const std::string& path) const;  // atomically

 private:
  struct Item {
    enum Kind { kLine, kRect, kCircle, kText } kind = kLine;
    glm::vec2 a{0}, b{0};
    glm::vec3 color{0};
    float width = 1.0f;
    bool dashed = false, vertical = false;
    float anchor = 0.0f;
    std::string text;
  };
  // The PNG's pixels (BGR), everything shifted by `pad` onto a canvas that much larger.
  cv::Mat Rasterize(int pad) const;
  int width_, height_;
  std::vector<Item> items_;
};

}  // namespace campelo
