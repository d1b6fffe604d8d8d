// Small SVG plots for reports: axes with ticks and labelled units, a legend,
// optionally equal aspect (maps and paths), data-space shapes. Several plots
// stack vertically into one document.
#ifndef TEBVS_SIM_SVG_H_
#define TEBVS_SIM_SVG_H_

#include <string>
#include <vector>

#include "tebvs/core/se2.h"

namespace tebvs {

class SvgPlot {
 public:
  struct Options {
    double width = 760;  // pixels, including margins and the legend
    double height = 480;
    bool equal_aspect = false;  // one metre is as long in x as in y
    std::string title;
    std::string x_label;  // with the unit, e.g. "x [m]"
    std::string y_label;
  };
  // The data range shown (widened to keep equal aspect, never degenerate).
  SvgPlot(const Options& options, double x0, double x1, double y0, double y1);

  void Polyline(const std::vector<Vec2>& points, const std::string& color,
                double stroke_width = 2.0, const std::string& dash = "");
  void Polygon(const std::vector<Vec2>& points, const std::string& fill,
               const std::string& stroke = "none");
  void Rect(double x0, double y0, double x1, double y1,
            const std::string& fill);
  // A circle of radius `r` in data units (x scale).
  void Circle(const Vec2& centre, double r, const std::string& fill,
              const std::string& stroke = "none");
  // A dot of `r_px` pixels, and a pose arrow `length` data units long.
  void Dot(const Vec2& p, double r_px, const std::string& fill);
  void Arrow(const Pose2& p, double length, const std::string& color);
  void Legend(const std::string& label, const std::string& color,
              const std::string& dash = "");

  // The plot as an SVG group at vertical offset `y` in the document.
  std::string Render(double y) const;
  double height() const { return options_.height; }

  // An SVG document of the plots stacked top to bottom.
  static std::string Document(const std::vector<const SvgPlot*>& plots);

  // Colours for series, cycled.
  static const char* Color(int i);

 private:
  double Px(double x) const;
  double Py(double y) const;
  Options options_;
  double x0_, x1_, y0_, y1_;
  double left_ = 70, right_ = 170, top_ = 34, bottom_ = 50;
  std::string body_;
  struct Entry {
    std::string label, color, dash;
  };
  std::vector<Entry> legend_;
};

// Escapes &, <, > and quotes for SVG / XML text.
std::string XmlEscape(const std::string& text);

}  // namespace tebvs

#endif  // TEBVS_SIM_SVG_H_
