// Small SVG plots for reports: axes with ticks and labelled units, a legend,
// optionally equal aspect (maps and paths), data-space shapes. Several plots
// stack vertically into one document.
#ifndef TEBVS_SIM_SVG_H_
#define TEBVS_SIM_SVG_H_

#include <string>
#include <utility>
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
    // Tick positions (data units) with their labels, instead of the automatic
    // ones: categories, or a logarithmic axis drawn on log10 of the values.
    std::vector<std::pair<double, std::string>> x_ticks, y_ticks;
  };
  // The data range shown (widened to keep equal aspect, never degenerate).
  SvgPlot(const Options& options, double x0, double x1, double y0, double y1);

  void Polyline(const std::vector<Vec2>& points, const std::string& color,
                double stroke_width = 2.0, const std::string& dash = "",
                const std::string& attributes = "");
  void Polygon(const std::vector<Vec2>& points, const std::string& fill,
               const std::string& stroke = "none",
               const std::string& attributes = "");
  // Line segments {a, b} as one <path> of "M a L b" pieces.
  void Segments(const std::vector<std::pair<Vec2, Vec2>>& segments,
                const std::string& color, double stroke_width,
                const std::string& attributes = "");
  // `attributes` (raw, e.g. `class="cell"`) are added to the element.
  void Rect(double x0, double y0, double x1, double y1, const std::string& fill,
            const std::string& attributes = "");
  // Text centred at `p` (data units), escaped; `attributes` as for Rect.
  void Text(const Vec2& p, const std::string& text,
            const std::string& attributes = "");
  // A vertical bar from (x, lo) to (x, hi) with short caps.
  void ErrorBar(double x, double lo, double hi, const std::string& color);
  // A circle of radius `r` in data units (x scale).
  void Circle(const Vec2& centre, double r, const std::string& fill,
              const std::string& stroke = "none",
              const std::string& attributes = "");
  // A dot of `r_px` pixels, and a pose arrow `length` data units long.
  void Dot(const Vec2& p, double r_px, const std::string& fill,
           const std::string& attributes = "");
  // An unfilled circle of `r_px` pixels (a marker around a point).
  void Ring(const Vec2& p, double r_px, const std::string& stroke,
            const std::string& attributes = "");
  void Arrow(const Pose2& p, double length, const std::string& color);
  // A legend entry drawn as a line (series, limits), or as a filled box
  // (areas: obstacles, map cells). Legend texts have class="legend".
  void Legend(const std::string& label, const std::string& color,
              const std::string& dash = "");
  void LegendBox(const std::string& label, const std::string& fill);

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
  // The legend entries right of the axes (x = r) from y = t down.
  std::string RenderLegend(double r, double t) const;
  Options options_;
  double x0_, x1_, y0_, y1_;
  double left_ = 70, right_ = 170, top_ = 34, bottom_ = 50;
  std::string body_;
  struct Entry {
    std::string label, color, dash;
    bool box = false;
  };
  std::vector<Entry> legend_;
};

// Escapes &, <, > and quotes for SVG / XML text.
std::string XmlEscape(const std::string& text);

}  // namespace tebvs

#endif  // TEBVS_SIM_SVG_H_
