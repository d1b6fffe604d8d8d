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
                       const std::string& dash) {
  if (points.empty()) return;
  std::ostringstream o;
  o << "<polyline fill=\"none\" stroke=\"" << color << "\" stroke-width=\""
    << stroke_width << "\"";
  if (!dash.empty()) o << " stroke-dasharray=\"" << dash << "\"";
  o << " points=\"";
  for (const Vec2& p : points) o << Num(Px(p.x)) << "," << Num(Py(p.y)) << " ";
  o << "\"/>\n";
  body_ += o.str();
}

void SvgPlot::Polygon(const std::vector<Vec2>& points, const std::string& fill,
                      const std::string& stroke) {
  std::ostringstream o;
  o << "<polygon fill=\"" << fill << "\" stroke=\"" << stroke << "\" points=\"";
  for (const Vec2& p : points) o << Num(Px(p.x)) << "," << Num(Py(p.y)) << " ";
  o << "\"/>\n";
  body_ += o.str();
}

void SvgPlot::Rect(double x0, double y0, double x1, double y1,
                   const std::string& fill) {
  std::ostringstream o;
  o << "<rect x=\"" << Num(Px(x0)) << "\" y=\"" << Num(Py(y1)) << "\" width=\""
    << Num(Px(x1) - Px(x0)) << "\" height=\"" << Num(Py(y0) - Py(y1))
    << "\" fill=\"" << fill << "\"/>\n";
  body_ += o.str();
}

void SvgPlot::Circle(const Vec2& c, double r, const std::string& fill,
                     const std::string& stroke) {
  std::ostringstream o;
  o << "<circle cx=\"" << Num(Px(c.x)) << "\" cy=\"" << Num(Py(c.y))
    << "\" r=\"" << Num(std::max(0.5, Px(c.x + r) - Px(c.x))) << "\" fill=\""
    << fill << "\" stroke=\"" << stroke << "\"/>\n";
  body_ += o.str();
}

void SvgPlot::Dot(const Vec2& p, double r_px, const std::string& fill) {
  std::ostringstream o;
  o << "<circle cx=\"" << Num(Px(p.x)) << "\" cy=\"" << Num(Py(p.y))
    << "\" r=\"" << r_px << "\" fill=\"" << fill << "\"/>\n";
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
  legend_.push_back({label, color, dash});
}

std::string SvgPlot::Render(double y) const {
  const double W = options_.width, H = options_.height;
  const double l = left_, r = W - right_, t = top_, b = H - bottom_;
  std::ostringstream o;
  o << "<g transform=\"translate(0," << y << ")\">\n";
  if (!options_.title.empty()) {
    o << "<text x=\"" << Num(0.5 * (l + r)) << "\" y=\"20\" "
      << "text-anchor=\"middle\" font-weight=\"bold\">"
      << XmlEscape(options_.title) << "</text>\n";
  }
  // Grid and ticks.
  const double xs = TickStep(x1_ - x0_), ys = TickStep(y1_ - y0_);
  for (double x = std::ceil(x0_ / xs) * xs; x <= x1_ + 1e-9 * xs; x += xs) {
    const double X = Px(x);
    o << "<line x1=\"" << Num(X) << "\" y1=\"" << t << "\" x2=\"" << Num(X)
      << "\" y2=\"" << b << "\" stroke=\"#e6e6e6\"/>\n";
    char buf[32];
    std::snprintf(buf, sizeof buf, "%g", std::abs(x) < 1e-9 * xs ? 0.0 : x);
    o << "<text x=\"" << Num(X) << "\" y=\"" << b + 16
      << "\" text-anchor=\"middle\">" << buf << "</text>\n";
  }
  for (double v = std::ceil(y0_ / ys) * ys; v <= y1_ + 1e-9 * ys; v += ys) {
    const double Y = Py(v);
    o << "<line x1=\"" << l << "\" y1=\"" << Num(Y) << "\" x2=\"" << r
      << "\" y2=\"" << Num(Y) << "\" stroke=\"#e6e6e6\"/>\n";
    char buf[32];
    std::snprintf(buf, sizeof buf, "%g", std::abs(v) < 1e-9 * ys ? 0.0 : v);
    o << "<text x=\"" << l - 6 << "\" y=\"" << Num(Y + 4)
      << "\" text-anchor=\"end\">" << buf << "</text>\n";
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
  for (size_t k = 0; k < legend_.size(); ++k) {
    const double ly = t + 10 + 18.0 * k;
    o << "<line x1=\"" << r + 12 << "\" y1=\"" << ly << "\" x2=\"" << r + 36
      << "\" y2=\"" << ly << "\" stroke=\"" << legend_[k].color
      << "\" stroke-width=\"3\"";
    if (!legend_[k].dash.empty())
      o << " stroke-dasharray=\"" << legend_[k].dash << "\"";
    o << "/><text x=\"" << r + 42 << "\" y=\"" << ly + 4 << "\">"
      << XmlEscape(legend_[k].label) << "</text>\n";
  }
  o << "</g>\n";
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
