#include "svg.hpp"

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <fstream>

#include <fmt/format.h>

namespace bdpgo::cli {
namespace {

constexpr const char* kColours[20] = {"#1f77b4", "#ff7f0e", "#2ca02c", "#d62728", "#9467bd",
                                      "#8c564b", "#e377c2", "#7f7f7f", "#bcbd22", "#17becf",
                                      "#aec7e8", "#ffbb78", "#98df8a", "#ff9896", "#c5b0d5",
                                      "#c49c94", "#f7b6d2", "#c7c7c7", "#dbdb8d", "#9edae5"};

std::string Escape(const std::string& text) {
  std::string out;
  for (char c : text) {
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

// A tick step of 1, 2 or 5 × 10^k giving about `ticks` ticks over `span`.
double NiceStep(double span, int ticks) {
  const double raw = span / ticks;
  const double power = std::pow(10.0, std::floor(std::log10(raw)));
  for (double m : {1.0, 2.0, 5.0}) {
    if (m * power >= raw) return m * power;
  }
  return 10.0 * power;
}

}  // namespace

const char* PartColour(std::size_t part) { return kColours[part % 20]; }

Svg::Svg(double width, double height) : width_(width), height_(height) {}

void Svg::Line(double x1,
               double y1,
               double x2,
               double y2,
               const std::string& stroke,
               double width,
               double opacity) {
  body_ += fmt::format(
      "<line x1=\"{:.2f}\" y1=\"{:.2f}\" x2=\"{:.2f}\" y2=\"{:.2f}\" stroke=\"{}\" "
      "stroke-width=\"{:.2f}\" stroke-opacity=\"{:.2f}\"/>\n",
      x1,
      y1,
      x2,
      y2,
      stroke,
      width,
      opacity);
}

void Svg::Circle(double x, double y, double radius, const std::string& fill) {
  body_ += fmt::format(
      "<circle cx=\"{:.2f}\" cy=\"{:.2f}\" r=\"{:.2f}\" fill=\"{}\"/>\n", x, y, radius, fill);
}

void Svg::Polyline(const std::vector<std::pair<double, double>>& points,
                   const std::string& stroke,
                   double width) {
  std::string coordinates;
  for (const auto& [x, y] : points) coordinates += fmt::format("{:.2f},{:.2f} ", x, y);
  body_ +=
      fmt::format("<polyline points=\"{}\" fill=\"none\" stroke=\"{}\" stroke-width=\"{:.2f}\"/>\n",
                  coordinates,
                  stroke,
                  width);
}

void Svg::Rect(double x,
               double y,
               double width,
               double height,
               const std::string& fill,
               const std::string& stroke) {
  body_ += fmt::format(
      "<rect x=\"{:.2f}\" y=\"{:.2f}\" width=\"{:.2f}\" height=\"{:.2f}\" fill=\"{}\" "
      "stroke=\"{}\"/>\n",
      x,
      y,
      width,
      height,
      fill,
      stroke);
}

void Svg::Text(double x,
               double y,
               const std::string& text,
               double size,
               const std::string& anchor,
               bool bold) {
  body_ += fmt::format(
      "<text x=\"{:.2f}\" y=\"{:.2f}\" font-size=\"{:.1f}\" text-anchor=\"{}\"{}>{}</text>\n",
      x,
      y,
      size,
      anchor,
      bold ? " font-weight=\"bold\"" : "",
      Escape(text));
}

void Svg::VerticalText(double x, double y, const std::string& text, double size) {
  body_ += fmt::format(
      "<text x=\"{0:.2f}\" y=\"{1:.2f}\" font-size=\"{2:.1f}\" text-anchor=\"middle\" "
      "transform=\"rotate(-90 {0:.2f} {1:.2f})\">{3}</text>\n",
      x,
      y,
      size,
      Escape(text));
}

std::string Svg::Document() const {
  return fmt::format(
      "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"{:.0f}\" height=\"{:.0f}\" "
      "viewBox=\"0 0 {:.0f} {:.0f}\" font-family=\"DejaVu Sans, Arial, sans-serif\">\n"
      "<rect width=\"100%\" height=\"100%\" fill=\"white\"/>\n{}</svg>\n",
      width_,
      height_,
      width_,
      height_,
      body_);
}

Status Svg::Write(const std::filesystem::path& path) const {
  const std::string extension = path.extension().string();
  if (extension != ".svg" && extension != ".png")
    return Status::InvalidArgument(fmt::format("-o {}: the plot is .svg or .png", path.string()));
  const std::filesystem::path svg_path =
      extension == ".svg" ? path : std::filesystem::path(path.string() + ".tmp.svg");
  {
    std::ofstream out(svg_path);
    out << Document();
    if (!out) return Status::IoError(fmt::format("{}: cannot write", svg_path.string()));
  }
  if (extension == ".svg") return Status::Ok();
  const std::string command =
      fmt::format("rsvg-convert -o '{}' '{}' 2>&1", path.string(), svg_path.string());
  const int rc = std::system(command.c_str());
  std::filesystem::remove(svg_path);
  if (rc != 0) {
    return Status::FailedPrecondition(fmt::format(
        "{}: rsvg-convert failed (install librsvg2-bin, or write .svg)", path.string()));
  }
  return Status::Ok();
}

Panel::Panel(double left,
             double top,
             double width,
             double height,
             double min_x,
             double max_x,
             double min_y,
             double max_y,
             Aspect aspect)
    : left_(left), top_(top), width_(width), height_(height), min_x_(min_x), min_y_(min_y) {
  const double span_x = std::max(max_x - min_x, 1e-9);
  const double span_y = std::max(max_y - min_y, 1e-9);
  scale_x_ = width / span_x;
  scale_y_ = height / span_y;
  if (aspect == Aspect::kEqual) scale_x_ = scale_y_ = std::min(scale_x_, scale_y_);
  origin_x_ = left + 0.5 * (width - scale_x_ * span_x);
  origin_y_ = top + height - 0.5 * (height - scale_y_ * span_y);
}

void Panel::Axes(Svg* svg, const std::string& x_label, const std::string& y_label) const {
  svg->Rect(left_, top_, width_, height_, "none", "#444444");
  const auto ticks = [&](double lo, double hi, bool horizontal) {
    const double step = NiceStep(hi - lo, 5);
    for (double t = std::ceil(lo / step) * step; t <= hi + 1e-9; t += step) {
      const std::string label = fmt::format("{:g}", std::abs(t) < 1e-9 ? 0.0 : t);
      if (horizontal) {
        const double x = X(t);
        if (x < left_ || x > left_ + width_) continue;
        svg->Line(x, top_ + height_, x, top_ + height_ + 4, "#444444", 1);
        svg->Text(x, top_ + height_ + 16, label, 10, "middle");
      } else {
        const double y = Y(t);
        if (y < top_ || y > top_ + height_) continue;
        svg->Line(left_ - 4, y, left_, y, "#444444", 1);
        svg->Text(left_ - 6, y + 3.5, label, 10, "end");
      }
    }
  };
  ticks(min_x_ - (X(min_x_) - left_) / scale_x_,
        min_x_ + (left_ + width_ - X(min_x_)) / scale_x_,
        true);
  ticks(min_y_ - (top_ + height_ - Y(min_y_)) / scale_y_,
        min_y_ + (Y(min_y_) - top_) / scale_y_,
        false);
  svg->Text(left_ + width_ / 2, top_ + height_ + 32, x_label, 11, "middle");
  svg->VerticalText(left_ - 34, top_ + height_ / 2, y_label, 11);
}

}  // namespace bdpgo::cli
