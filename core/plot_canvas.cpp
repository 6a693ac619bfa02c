#include "core/plot_canvas.h"

#include <cmath>
#include <opencv2/core.hpp>
#include <opencv2/imgproc.hpp>
#include <sstream>

#include "core/file_util.h"
#include "core/image.h"

namespace campelo {
namespace {

std::string Hex(glm::vec3 c) {
  char buffer[8];
  auto byte = [](float v) { return int(std::lround(std::clamp(v, 0.0f, 1.0f) * 255.0f)); };
  std::snprintf(buffer, sizeof(buffer), "#%02x%02x%02x", byte(c.r), byte(c.g), byte(c.b));
  return buffer;
}

std::string Escape(const std::string& s) {
  std::string out;
  for (char c : s) {
    if (c == '<')
      out += "&lt;";
    else if (c == '>')
      out += "&gt;";
    else if (c == '&')
      out += "&amp;";
    else
      out += c;
  }
  return out;
}

cv::Scalar Bgr(glm::vec3 c) { return cv::Scalar(c.b * 255.0, c.g * 255.0, c.r * 255.0); }

}  // namespace

void PlotCanvas::Line(glm::vec2 a, glm::vec2 b, glm::vec3 color, float width, bool dashed) {
  Item item;
  item.kind = Item::kLine, item.a = a, item.b = b, item.color = color, item.width = width;
  item.dashed = dashed;
  items_.push_back(item);
}
void PlotCanvas::Rect(glm::vec2 origin, glm::vec2 size, glm::vec3 fill) {
  Item item;
  item.kind = Item::kRect, item.a = origin, item.b = size, item.color = fill;
  items_.push_back(item);
}
void PlotCanvas::Circle(glm::vec2 center, float radius, glm::vec3 fill) {
  Item item;
  item.kind = Item::kCircle, item.a = center, item.b = glm::vec2(radius), item.color = fill;
  items_.push_back(item);
}
void PlotCanvas::Text(glm::vec2 at, const std::string& text, float size, float anchor,
                      glm::vec3 color, bool vertical) {
  Item item;
  item.kind = Item::kText, item.a = at, item.b = glm::vec2(size), item.color = color;
  item.text = text;
  item.anchor = anchor;
  item.vertical = vertical;
  items_.push_back(item);
}

std::string PlotCanvas::ToSvg() const {
  std::ostringstream svg;
  svg << "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"" << width_ << "\" height=\"" << height_
      << "\" viewBox=\"0 0 " << width_ << " " << height_
      << "\" font-family=\"DejaVu Sans, sans-serif\">\n";
  svg << "<rect width=\"100%\" height=\"100%\" fill=\"#ffffff\"/>\n";
  for (const Item& it : items_) {
    switch (it.kind) {
      case Item::kLine:
        svg << "<line x1=\"" << it.a.x << "\" y1=\"" << it.a.y << "\" x2=\"" << it.b.x << "\" y2=\""
            << it.b.y << "\" stroke=\"" << Hex(it.color) << "\" stroke-width=\"" << it.width << "\""
            << (it.dashed ? " stroke-dasharray=\"6,4\"" : "") << "/>\n";
        break;
      case Item::kRect:
        svg << "<rect x=\"" << it.a.x << "\" y=\"" << it.a.y << "\" width=\"" << it.b.x
            << "\" height=\"" << it.b.y << "\" fill=\"" << Hex(it.color) << "\"/>\n";
        break;
      case Item::kCircle:
        svg << "<circle cx=\"" << it.a.x << "\" cy=\"" << it.a.y << "\" r=\"" << it.b.x
            << "\" fill=\"" << Hex(it.color) << "\"/>\n";
        break;
      case Item::kText: {
        const char* anchor = it.anchor < 0.25f ? "start" : it.anchor > 0.75f ? "end" : "middle";
        svg << "<text x=\"" << it.a.x << "\" y=\"" << it.a.y << "\" font-size=\"" << it.b.x
            << "\" fill=\"" << Hex(it.color) << "\" text-anchor=\"" << anchor << "\"";
        if (it.vertical) svg << " transform=\"rotate(-90 " << it.a.x << " " << it.a.y << ")\"";
        svg << ">" << Escape(it.text) << "</text>\n";
        break;
      }
    }
  }
  svg << "</svg>\n";
  return svg.str();
}

void PlotCanvas::WriteSvg(const std::string& path) const { WriteTextAtomically(path, ToSvg()); }

namespace {

double TextScale(float size) { return size / 22.0; }  // Hershey simplex is ~22 px tall at 1

}  // namespace

PlotBounds PlotCanvas::LayoutBounds() const {
  PlotBounds b{1e30f, 1e30f, -1e30f, -1e30f};
  auto cover = [&](float x0, float y0, float x1, float y1) {
    b.x0 = std::min(b.x0, std::min(x0, x1)), b.y0 = std::min(b.y0, std::min(y0, y1));
    b.x1 = std::max(b.x1, std::max(x0, x1)), b.y1 = std::max(b.y1, std::max(y0, y1));
  };
  for (const Item& it : items_) {
    switch (it.kind) {
      case Item::kLine: {
        const float h = it.width * 0.5f + 1.0f;  // anti-aliasing spills a pixel
        cover(std::min(it.a.x, it.b.x) - h, std::min(it.a.y, it.b.y) - h,
              std::max(it.a.x, it.b.x) + h, std::max(it.a.y, it.b.y) + h);
        break;
      }
      case Item::kRect:
        cover(it.a.x, it.a.y, it.a.x + it.b.x, it.a.y + it.b.y);
        break;
      case Item::kCircle:
        cover(it.a.x - it.b.x - 1, it.a.y - it.b.x - 1, it.a.x + it.b.x + 1, it.a.y + it.b.x + 1);
        break;
      case Item::kText: {
        int baseline = 0;
        const cv::Size size =
            cv::getTextSize(it.text, cv::FONT_HERSHEY_SIMPLEX, TextScale(it.b.x), 1, &baseline);
        if (it.vertical) {
          const float cols = float(size.height + baseline + 2), rows = float(size.width + 2);
          const float x = std::floor(it.a.x) - cols + 2, y = std::floor(it.a.y - it.anchor * rows);
          cover(x, y, x + cols, y + rows);
        } else {
          const float x = it.a.x - it.anchor * float(size.width);
          cover(x - 1, it.a.y - float(size.height) - 1, x + float(size.width) + 1,
                it.a.y + float(baseline) + 1);
        }
        break;
      }
    }
  }
  return b;
}

void PlotCanvas::FitToContent(float margin) {
  if (items_.empty()) return;
  const PlotBounds b = LayoutBounds();
  const glm::vec2 shift(std::ceil(std::max(0.0f, margin - b.x0)),
                        std::ceil(std::max(0.0f, margin - b.y0)));
  for (Item& it : items_) {
    it.a += shift;
    if (it.kind == Item::kLine) it.b += shift;  // the other end; for the rest b is a size
  }
  width_ = std::max(width_ + int(shift.x), int(std::ceil(b.x1 + shift.x + margin)));
  height_ = std::max(height_ + int(shift.y), int(std::ceil(b.y1 + shift.y + margin)));
}

PlotBounds PlotCanvas::RenderedInkBounds(int pad) const {
  const cv::Mat pixels = Rasterize(pad);
  cv::Mat gray, ink;
  cv::cvtColor(pixels, gray, cv::COLOR_BGR2GRAY);
  cv::compare(gray, 250, ink, cv::CMP_LT);
  const cv::Rect box = cv::boundingRect(ink);
  return {float(box.x - pad), float(box.y - pad), float(box.x + box.width - pad),
          float(box.y + box.height - pad)};
}

void PlotCanvas::WritePng(const std::string& path) const {
  const cv::Mat canvas = Rasterize(0);
  Image image(width_, height_, 3);
  for (int y = 0; y < height_; ++y)
    for (int x = 0; x < width_; ++x) {
      const cv::Vec3b p = canvas.at<cv::Vec3b>(y, x);
      image.SetRgb(x, y, glm::vec3(p[2], p[1], p[0]) / 255.0f);
    }
  WriteImage(image, path);
}

cv::Mat PlotCanvas::Rasterize(int pad) const {
  const int width = width_ + 2 * pad, height = height_ + 2 * pad;
  cv::Mat canvas(height, width, CV_8UC3, cv::Scalar(255, 255, 255));
  for (Item it : items_) {
    it.a += glm::vec2(float(pad));
    if (it.kind == Item::kLine) it.b += glm::vec2(float(pad));
    switch (it.kind) {
      case Item::kLine: {
        const int thickness = std::max(1, int(std::lround(it.width)));
        if (!it.dashed) {
          cv::line(canvas, cv::Point2f(it.a.x, it.a.y), cv::Point2f(it.b.x, it.b.y), Bgr(it.color),
                   thickness, cv::LINE_AA);
          break;
        }
        const glm::vec2 d = it.b - it.a;
        const float length = glm::length(d);
        for (float s = 0.0f; s < length; s += 10.0f) {
          const glm::vec2 p = it.a + d * (s / length),
                          q = it.a + d * (std::min(s + 6.0f, length) / length);
          cv::line(canvas, cv::Point2f(p.x, p.y), cv::Point2f(q.x, q.y), Bgr(it.color), thickness,
                   cv::LINE_AA);
        }
        break;
      }
      case Item::kRect:
        cv::rectangle(canvas, cv::Rect2f(it.a.x, it.a.y, it.b.x, it.b.y), Bgr(it.color),
                      cv::FILLED);
        break;
      case Item::kCircle:
        cv::circle(canvas, cv::Point2f(it.a.x, it.a.y), int(std::lround(it.b.x)), Bgr(it.color),
                   cv::FILLED, cv::LINE_AA);
        break;
      case Item::kText: {
        const double scale = TextScale(it.b.x);
        int baseline = 0;
        const cv::Size size =
            cv::getTextSize(it.text, cv::FONT_HERSHEY_SIMPLEX, scale, 1, &baseline);
        if (it.vertical) {
          cv::Mat label(size.height + baseline + 2, size.width + 2, CV_8UC3,
                        cv::Scalar(255, 255, 255));
          cv::putText(label, it.text, cv::Point(1, size.height + 1), cv::FONT_HERSHEY_SIMPLEX,
                      scale, Bgr(it.color), 1, cv::LINE_AA);
          cv::Mat rotated;
          cv::rotate(label, rotated, cv::ROTATE_90_COUNTERCLOCKWISE);
          const int x = int(it.a.x) - rotated.cols + 2, y = int(it.a.y - it.anchor * rotated.rows);
          const cv::Rect roi =
              cv::Rect(x, y, rotated.cols, rotated.rows) & cv::Rect(0, 0, width, height);
          if (roi.area() > 0)
            rotated(cv::Rect(roi.x - x, roi.y - y, roi.width, roi.height)).copyTo(canvas(roi));
          break;
        }
        cv::putText(canvas, it.text, cv::Point(int(it.a.x - it.anchor * size.width), int(it.a.y)),
                    cv::FONT_HERSHEY_SIMPLEX, scale, Bgr(it.color), 1, cv::LINE_AA);
        break;
      }
    }
  }
  return canvas;
}

}  // namespace campelo
