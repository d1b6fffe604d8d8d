#include "sim/svg.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <sstream>

namespace tebvs {
namespace {

// A "nice" tick step (1, 2 or 5 times a power of ten) for about 5 ticks.
double TickStep(double range) {
  const double raw = range / 5.0;
  const double p = std::pow(10.0, std::floor(std::log10(raw)));
  for (double m : {1.0, 2.0, 5.0}) {
    if (m * p >= raw) return m * p;
  }
  return 10.0 * p;
}

std::string Num(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.2f", v);
  return buf;
}

// Ticks at the multiples of TickStep in [lo, hi], labelled with %g.
std::vector<std::pair<double, std::string>> AutoTicks(double lo, double hi) {
  std::vector<std::pair<double, std::string>> out;
  const double step = TickStep(hi - lo);
  for (double v = std::ceil(lo / step) * step; v <= hi + 1e-9 * step;
       v += step) {
    char buf[32];
    std::snprintf(buf, sizeof buf, "%g", std::abs(v) < 1e-9 * step ? 0.0 : v);
    // Rounding may leave the last tick a hair beyond hi: draw it at hi.
    out.push_back({std::min(v, hi), buf});
  }
  return out;
}

// Text lines of a title centred at x = `cx`, one per '\n'-separated line
// (the first bold, later ones smaller).
std::string TitleLines(const std::string& title, double cx) {
  std::ostringstream o;
  double ty = 20;
  size_t start = 0;
  while (!title.empty() && start <= title.size()) {
    size_t end = title.find('\n', start);
    if (end == std::string::npos) end = title.size();
    o << "<text x=\"" << Num(cx) << "\" y=\"" << ty << "\" "
      << "text-anchor=\"middle\" "
      << (start == 0 ? "font-weight=\"bold\"" : "font-size=\"11\"") << ">"
      << XmlEscape(title.substr(start, end - start)) << "</text>\n";
    ty += 15, start = end + 1;
  }
  return o.str();
}

}  // namespace

std::string XmlEscape(const std::string& text) {
  std::string out;
  for (char c : text) {
    switch (c) {
      case '&':
        out += "&amp;";
        break;
      case '<':
        out += "&lt;";
        break;
      case '>':
        out += "&gt;";
        break;
      case '"':
        out += "&quot;";
        break;
      default:
        out += c;
    }
  }
  return out;
}

const char* SvgPlot::Color(int i) {
  static const char* kColors[] = {"#1f77b4", "#d62728", "#2ca02c",
                                  "#9467bd", "#ff7f0e", "#8c564b"};
  return kColors[((i % 6) + 6) % 6];
}

SvgPlot::SvgPlot(const Options& options, double x0, double x1, double y0,
                 double y1)
    : options_(options), x0_(x0), x1_(x1), y0_(y0), y1_(y1) {
  // Room for each extra title line.
  top_ += 15.0 * std::count(options_.title.begin(), options_.title.end(), '\n');
  if (!(x0_ < x1_ - 1e-12) || !std::isfinite(x0_) || !std::isfinite(x1_)) {
    const double c = std::isfinite(x0_) ? x0_ : 0.0;
    x0_ = c - 0.5, x1_ = c + 0.5;
  }
  if (!(y0_ < y1_ - 1e-12) || !std::isfinite(y0_) || !std::isfinite(y1_)) {
    const double c = std::isfinite(y0_) ? y0_ : 0.0;
    y0_ = c - 0.5, y1_ = c + 0.5;
  }
  if (options_.equal_aspect) {
    const double w = options_.width - left_ - right_;
    const double h = options_.height - top_ - bottom_;
    const double sx = (x1_ - x0_) / w, sy = (y1_ - y0_) / h;
    const double s = std::max(sx, sy);
    const double cx = 0.5 * (x0_ + x1_), cy = 0.5 * (y0_ + y1_);
    x0_ = cx - 0.5 * s * w, x1_ = cx + 0.5 * s * w;
    y0_ = cy - 0.5 * s * h, y1_ = cy + 0.5 * s * h;
  }
}

double SvgPlot::Px(double x) const {
  return left_ + (x - x0_) / (x1_ - x0_) * (options_.width - left_ - right_);
}
double SvgPlot::Py(double y) const {
  return options_.height - bottom_ -
         (y - y0_) / (y1_ - y0_) * (options_.height - top_ - bottom_);
}

void SvgPlot::Polyline(const std::vector<Vec2>& points,
                       const std::string& color, double stroke_width,
                       const std::string& dash, const std::string& attributes) {
  if (points.empty()) return;
  std::ostringstream o;
  o << "<polyline fill=\"none\" stroke=\"" << color << "\" stroke-width=\""
    << stroke_width << "\"";
  if (!dash.empty()) o << " stroke-dasharray=\"" << dash << "\"";
  if (!attributes.empty()) o << " " << attributes;
  o << " points=\"";
  for (const Vec2& p : points) o << Num(Px(p.x)) << "," << Num(Py(p.y)) << " ";
  o << "\"/>\n";
  body_ += o.str();
}

void SvgPlot::Polygon(const std::vector<Vec2>& points, const std::string& fill,
                      const std::string& stroke,
                      const std::string& attributes) {
  std::ostringstream o;
  o << "<polygon fill=\"" << fill << "\" stroke=\"" << stroke << "\"";
  if (!attributes.empty()) o << " " << attributes;
  o << " points=\"";
  for (const Vec2& p : points) o << Num(Px(p.x)) << "," << Num(Py(p.y)) << " ";
  o << "\"/>\n";
  body_ += o.str();
}

void SvgPlot::Segments(const std::vector<std::pair<Vec2, Vec2>>& segments,
                       const std::string& color, double stroke_width,
                       const std::string& attributes) {
  if (segments.empty()) return;
  std::ostringstream o;
  o << "<path fill=\"none\" stroke=\"" << color << "\" stroke-width=\""
    << stroke_width << "\"";
  if (!attributes.empty()) o << " " << attributes;
  o << " d=\"";
  for (const auto& [a, b] : segments)
    o << "M" << Num(Px(a.x)) << "," << Num(Py(a.y)) << " L" << Num(Px(b.x))
      << "," << Num(Py(b.y)) << " ";
  o << "\"/>\n";
  body_ += o.str();
}

void SvgPlot::Rect(double x0, double y0, double x1, double y1,
                   const std::string& fill, const std::string& attributes) {
  std::ostringstream o;
  o << "<rect x=\"" << Num(Px(x0)) << "\" y=\"" << Num(Py(y1)) << "\" width=\""
    << Num(Px(x1) - Px(x0)) << "\" height=\"" << Num(Py(y0) - Py(y1))
    << "\" fill=\"" << fill << "\"";
  if (!attributes.empty()) o << " " << attributes;
  o << "/>\n";
  body_ += o.str();
}

void SvgPlot::Text(const Vec2& p, const std::string& text,
                   const std::string& attributes) {
  std::ostringstream o;
  o << "<text x=\"" << Num(Px(p.x)) << "\" y=\"" << Num(Py(p.y) + 4)
    << "\" text-anchor=\"middle\"";
  if (!attributes.empty()) o << " " << attributes;
  o << ">" << XmlEscape(text) << "</text>\n";
  body_ += o.str();
}

void SvgPlot::ErrorBar(double x, double lo, double hi,
                       const std::string& color) {
  std::ostringstream o;
  const double X = Px(x);
  o << "<path class=\"error-bar\" fill=\"none\" stroke=\"" << color
    << "\" stroke-width=\"1.2\" d=\"M" << Num(X) << "," << Num(Py(lo)) << " V"
    << Num(Py(hi)) << " M" << Num(X - 4) << "," << Num(Py(lo)) << " h8 M"
    << Num(X - 4) << "," << Num(Py(hi)) << " h8\"/>\n";
  body_ += o.str();
}

void SvgPlot::Circle(const Vec2& c, double r, const std::string& fill,
                     const std::string& stroke, const std::string& attributes) {
  std::ostringstream o;
  o << "<circle cx=\"" << Num(Px(c.x)) << "\" cy=\"" << Num(Py(c.y))
    << "\" r=\"" << Num(std::max(0.5, Px(c.x + r) - Px(c.x))) << "\" fill=\""
    << fill << "\" stroke=\"" << stroke << "\"";
  if (!attributes.empty()) o << " " << attributes;
  o << "/>\n";
  body_ += o.str();
}

void SvgPlot::Dot(const Vec2& p, double r_px, const std::string& fill,
                  const std::string& attributes) {
  std::ostringstream o;
  o << "<circle cx=\"" << Num(Px(p.x)) << "\" cy=\"" << Num(Py(p.y))
    << "\" r=\"" << r_px << "\" fill=\"" << fill << "\"";
  if (!attributes.empty()) o << " " << attributes;
  o << "/>\n";
  body_ += o.str();
}

void SvgPlot::Ring(const Vec2& p, double r_px, const std::string& stroke,
                   const std::string& attributes) {
  std::ostringstream o;
  o << "<circle cx=\"" << Num(Px(p.x)) << "\" cy=\"" << Num(Py(p.y))
    << "\" r=\"" << r_px << "\" fill=\"none\" stroke=\"" << stroke
    << "\" stroke-width=\"2\"";
  if (!attributes.empty()) o << " " << attributes;
  o << "/>\n";
  body_ += o.str();
}

void SvgPlot::Arrow(const Pose2& p, double length, const std::string& color) {
  const Vec2 a = p.position();
  const Vec2 b{a.x + length * std::cos(p.theta()),
               a.y + length * std::sin(p.theta())};
  Polyline({a, b}, color, 1.5);
  Dot(a, 2.5, color);
}

void SvgPlot::Legend(const std::string& label, const std::string& color,
                     const std::string& dash) {
  legend_.push_back({label, color, dash, false});
}

void SvgPlot::LegendBox(const std::string& label, const std::string& fill) {
  legend_.push_back({label, fill, "", true});
}

std::string SvgPlot::Render(double y) const {
  const double W = options_.width, H = options_.height;
  const double l = left_, r = W - right_, t = top_, b = H - bottom_;
  std::ostringstream o;
  o << "<g transform=\"translate(0," << y << ")\">\n";
  o << TitleLines(options_.title, 0.5 * (l + r));
  // Grid and ticks: the given ones, or about five "nice" steps.
  std::vector<std::pair<double, std::string>> xt = options_.x_ticks,
                                              yt = options_.y_ticks;
  if (xt.empty()) xt = AutoTicks(x0_, x1_);
  if (yt.empty()) yt = AutoTicks(y0_, y1_);
  for (const auto& [x, label] : xt) {
    if (x < x0_ || x > x1_) continue;
    const double X = Px(x);
    o << "<line x1=\"" << Num(X) << "\" y1=\"" << t << "\" x2=\"" << Num(X)
      << "\" y2=\"" << b << "\" stroke=\"#e6e6e6\"/>\n";
    o << "<text x=\"" << Num(X) << "\" y=\"" << b + 16
      << "\" text-anchor=\"middle\">" << XmlEscape(label) << "</text>\n";
  }
  for (const auto& [v, label] : yt) {
    if (v < y0_ || v > y1_) continue;
    const double Y = Py(v);
    o << "<line x1=\"" << l << "\" y1=\"" << Num(Y) << "\" x2=\"" << r
      << "\" y2=\"" << Num(Y) << "\" stroke=\"#e6e6e6\"/>\n";
    o << "<text x=\"" << l - 6 << "\" y=\"" << Num(Y + 4)
      << "\" text-anchor=\"end\">" << XmlEscape(label) << "</text>\n";
  }
  // Content, clipped to the axes.
  const std::string clip = "clip" + std::to_string(static_cast<long>(y));
  o << "<clipPath id=\"" << clip << "\"><rect x=\"" << l << "\" y=\"" << t
    << "\" width=\"" << r - l << "\" height=\"" << b - t
    << "\"/></clipPath>\n<g clip-path=\"url(#" << clip << ")\">\n"
    << body_ << "</g>\n";
  o << "<rect x=\"" << l << "\" y=\"" << t << "\" width=\"" << r - l
    << "\" height=\"" << b - t << "\" fill=\"none\" stroke=\"black\"/>\n";
  o << "<text x=\"" << Num(0.5 * (l + r)) << "\" y=\"" << H - 12
    << "\" text-anchor=\"middle\">" << XmlEscape(options_.x_label)
    << "</text>\n";
  const double cy = 0.5 * (t + b);
  o << "<text x=\"16\" y=\"" << Num(cy) << "\" transform=\"rotate(-90 16 "
    << Num(cy) << ")\" text-anchor=\"middle\">" << XmlEscape(options_.y_label)
    << "</text>\n";
  o << RenderLegend(r, t);
  o << "</g>\n";
  return o.str();
}

std::string SvgPlot::RenderLegend(double r, double t) const {
  std::ostringstream o;
  for (size_t k = 0; k < legend_.size(); ++k) {
    const double ly = t + 10 + 18.0 * k;
    if (legend_[k].box) {
      o << "<rect x=\"" << r + 16 << "\" y=\"" << ly - 6
        << "\" width=\"16\" height=\"12\" fill=\"" << legend_[k].color
        << "\" stroke=\"#555\"/>";
    } else {
      o << "<line x1=\"" << r + 12 << "\" y1=\"" << ly << "\" x2=\"" << r + 36
        << "\" y2=\"" << ly << "\" stroke=\"" << legend_[k].color
        << "\" stroke-width=\"3\"";
      if (!legend_[k].dash.empty())
        o << " stroke-dasharray=\"" << legend_[k].dash << "\"";
      o << "/>";
    }
    o << "<text class=\"legend\" x=\"" << r + 42 << "\" y=\"" << ly + 4 << "\">"
      << XmlEscape(legend_[k].label) << "</text>\n";
  }
  return o.str();
}

std::string SvgPlot::Document(const std::vector<const SvgPlot*>& plots) {
  double w = 0, h = 0;
  for (const SvgPlot* p : plots) {
    w = std::max(w, p->options_.width);
    h += p->options_.height;
  }
  std::ostringstream o;
  o << "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"" << w
    << "\" height=\"" << h << "\" viewBox=\"0 0 " << w << " " << h
    << "\" font-family=\"sans-serif\" font-size=\"12\">\n"
    << "<rect width=\"100%\" height=\"100%\" fill=\"white\"/>\n";
  double y = 0;
  for (const SvgPlot* p : plots) {
    o << p->Render(y);
    y += p->options_.height;
  }
  o << "</svg>\n";
  return o.str();
}

}  // namespace tebvs
