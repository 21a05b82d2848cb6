// A small SVG writer for bdpgo's plots: shapes and text in pixel coordinates, and panels that map
// data coordinates (metres) into a box with equal aspect, with axes and ticks.
#pragma once

#include <filesystem>
#include <string>
#include <utility>
#include <vector>

#include <bdpgo/core/status.hpp>

namespace bdpgo::cli {

// Colours that stay distinct for 20 parts (Tableau 20 order: dark shades first).
const char* PartColour(std::size_t part);

class Svg {
 public:
  Svg(double width, double height);
  void Line(double x1,
            double y1,
            double x2,
            double y2,
            const std::string& stroke,
            double width,
            double opacity = 1.0);
  void Circle(double x, double y, double radius, const std::string& fill);
  void Polyline(const std::vector<std::pair<double, double>>& points,
                const std::string& stroke,
                double width);
  void Rect(double x,
            double y,
            double width,
            double height,
            const std::string& fill,
            const std::string& stroke = "none");
  // anchor: "start", "middle" or "end".
  void Text(double x,
            double y,
            const std::string& text,
            double size,
            const std::string& anchor = "start",
            bool bold = false);
  // Text read bottom to top, centred on (x, y): a y-axis label.
  void VerticalText(double x, double y, const std::string& text, double size);
  [[nodiscard]] std::string Document() const;
  // .svg as is; .png through rsvg-convert (Debian librsvg2-bin). Errors name the file or tool.
  Status Write(const std::filesystem::path& path) const;

 private:
  double width_;
  double height_;
  std::string body_;
};

// Data box [min_x, max_x] × [min_y, max_y] drawn into the pixel box (left, top, width, height),
// y up: with equal scale on both axes (maps), or filling the box (charts). Axes draws the frame,
// ticks and labels.
class Panel {
 public:
  enum class Aspect { kEqual, kFill };
  Panel(double left,
        double top,
        double width,
        double height,
        double min_x,
        double max_x,
        double min_y,
        double max_y,
        Aspect aspect = Aspect::kEqual);
  [[nodiscard]] double X(double x) const { return origin_x_ + scale_x_ * (x - min_x_); }
  [[nodiscard]] double Y(double y) const { return origin_y_ - scale_y_ * (y - min_y_); }
  void Axes(Svg* svg, const std::string& x_label, const std::string& y_label) const;

 private:
  double left_, top_, width_, height_;
  double min_x_, min_y_;
  double scale_x_ = 1.0, scale_y_ = 1.0, origin_x_ = 0.0, origin_y_ = 0.0;
};

}  // namespace bdpgo::cli
