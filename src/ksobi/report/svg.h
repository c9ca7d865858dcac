#pragma once
/// Small self-contained SVG plots (line, scatter, reference lines) with "nice" axes.
/// No external resources: the output is plain inline SVG text.

#include <string>
#include <string_view>
#include <vector>

namespace ksobi::report {

/// Escapes & < > " ' for XML/HTML text and attribute values.
std::string XmlEscape(std::string_view text);

/// The i-th colour of the fixed palette (cycles; 10 colours, CSS hex).
const std::string& PaletteColor(int i);

/// A 1-2-5 step near span / target_ticks (span > 0, finite; returns 1 otherwise).
double NiceStep(double span, int target_ticks = 5);

/// An axis range with its tick positions.
struct Axis {
  double lo = 0;              ///< lower end of the axis (data units)
  double hi = 1;              ///< upper end of the axis (data units)
  double step = 0.2;          ///< tick spacing (data units, 1-2-5 times a power of ten)
  std::vector<double> ticks;  ///< tick positions in [lo, hi], ascending
};

/// The multiples of `step` in [lo, hi] (at most 100; values near zero snapped to 0).
std::vector<double> TicksIn(double lo, double hi, double step);

/// A nice axis covering [lo, hi]: ends rounded out to multiples of a 1-2-5 step, about
/// target_ticks ticks (never more than 2 * target_ticks + 1). Degenerate or non-finite input
/// gives a small range around the value (or 0..1).
Axis NiceAxis(double lo, double hi, int target_ticks = 5);

/// A tick label for v with as many decimals as `step` needs ("15", "0.5", "1e+07").
std::string FormatTick(double v, double step);
/// `v` printed by the printf format `fmt` (one double conversion, e.g. "%+.3f").
std::string FormatNumber(const char* fmt, double v);

/// Scatter marker shapes.
enum class Marker { kCircle, kCross, kSquare };

/// A 2-D plot rendered as one <svg> element: series in data units, axes, ticks, labels,
/// legend and title. Non-finite points (and |v| > 1e100) are skipped; a plot without any
/// finite series point renders "no data".
class Plot {
 public:
  /// Size of the whole SVG in pixels; labels are plain text (escaped on output).
  Plot(int width_px, int height_px, std::string title, std::string x_label, std::string y_label);

  /// A polyline through (xs[i], ys[i]); broken at non-finite points. Empty label: no legend.
  void Line(const std::vector<double>& xs, const std::vector<double>& ys, const std::string& color,
            const std::string& label, bool dashed = false);
  /// Markers at (xs[i], ys[i]). Empty label: no legend entry.
  void Scatter(const std::vector<double>& xs, const std::vector<double>& ys,
               const std::string& color, const std::string& label, Marker marker = Marker::kCircle);
  /// A dashed grey horizontal reference line across the plot at y, labelled at its right end.
  void HLine(double y, const std::string& label);
  /// A straight segment between two data points (included in the axis ranges).
  void Segment(double x0, double y0, double x1, double y1, const std::string& color,
               bool dashed = false);
  /// A small text annotation at a data point.
  void Label(double x, double y, const std::string& text);
  /// Makes sure the axis ranges contain (x, y) (e.g. the origin); non-finite ignored.
  void Include(double x, double y);
  /// One metre in x is as many pixels as one metre in y (the shorter range is widened).
  void EqualAspect();

  /// The <svg> element (width/height attributes plus a viewBox, so CSS can scale it).
  std::string Svg() const;

 private:
  struct Series {
    enum class Kind { kLine, kScatter } kind;
    std::vector<double> xs, ys;
    std::string color, label;
    bool dashed = false;
    Marker marker = Marker::kCircle;
  };
  struct Ref {
    double x0, y0, x1, y1;
    std::string color, label;
    bool dashed, horizontal;
  };
  struct Note {
    double x, y;
    std::string text;
  };
  struct Frame;  // the plot rectangle in pixels and its axes (svg.cc)

  // the data ranges, the margins and the axes; has_data false when no series has a point
  Frame Arrange() const;
  // grid, frame, ticks and axis labels
  void AxesSvg(const Frame& f, std::string& out) const;
  void RefsSvg(const Frame& f, std::string& out) const;
  void SeriesSvg(const Frame& f, std::string& out) const;
  static void LineSvg(const Frame& f, const Series& s, std::string& out);
  void LegendSvg(const Frame& f, std::string& out) const;

  int width_, height_;
  std::string title_, x_label_, y_label_;
  std::vector<Series> series_;
  std::vector<Ref> refs_;
  std::vector<Note> notes_;
  std::vector<double> extra_x_, extra_y_;
  bool equal_aspect_ = false;
};

/// A heatmap: a grid of nx x ny cells over [x0, x1] x [y0, y1], each coloured by its value in
/// [0, 1] (red 0, yellow 0.5, green 1; NaN: an empty cell) and labelled with it in percent and
/// the count of samples it holds. Cells are row-major from (x0, y0).
struct Heatmap {
  std::string title, x_label, y_label;
  double x0 = 0, x1 = 1, y0 = 0, y1 = 1;
  int nx = 1, ny = 1;
  std::vector<double> value;  ///< nx x ny, NaN where no sample fell
  std::vector<int> count;     ///< nx x ny
};
/// Bins (xs[i], ys[i]) with success ok[i] into `h`'s grid (points outside are left out):
/// value = the share of successes in each cell.
void BinRates(const std::vector<double>& xs, const std::vector<double>& ys,
              const std::vector<bool>& ok, Heatmap* h);
/// The heatmap as one <svg> element (with a viewBox, so CSS can scale it).
std::string HeatmapSvg(const Heatmap& h, int width_px, int height_px);

}  // namespace ksobi::report
