#include "ksobi/report/svg.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <limits>
#include <tuple>
#include <utility>

namespace ksobi::report {

namespace {

constexpr double kMaxAbs = 1e100;  // larger values are treated like non-finite ones
constexpr const char* kFont =
    "system-ui, -apple-system, 'Segoe UI', Roboto, Helvetica, Arial, sans-serif";

bool Plottable(double v) { return std::isfinite(v) && std::abs(v) <= kMaxAbs; }

// pixel coordinate with one decimal
std::string Px(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.1f", v);
  return buf;
}

// rough text width for the label layout (no font metrics offline)
double TextWidth(const std::string& s, double font_px) {
  size_t chars = 0;
  for (unsigned char c : s) chars += (c & 0xC0) != 0x80;  // count UTF-8 code points
  return 0.6 * font_px * static_cast<double>(chars);
}

// shortens a legend label to at most n code points
std::string Shorten(const std::string& s, size_t n) {
  size_t chars = 0;
  for (size_t i = 0; i < s.size(); ++i) {
    if ((static_cast<unsigned char>(s[i]) & 0xC0) != 0x80) {
      if (chars == n) return s.substr(0, i) + "\u2026";
      ++chars;
    }
  }
  return s;
}

// a running range of values
struct Range {
  double lo = INFINITY, hi = -INFINITY;
  void Add(double v) {
    if (!Plottable(v)) return;
    lo = std::min(lo, v);
    hi = std::max(hi, v);
  }
  bool Empty() const { return lo > hi; }
};

void MarkerSvg(std::string& out, Marker m, double x, double y, const std::string& color, double r) {
  const std::string c = XmlEscape(color);
  switch (m) {
    case Marker::kCircle:
      out += "<circle cx=\"" + Px(x) + "\" cy=\"" + Px(y) + "\" r=\"" + Px(r) + "\" fill=\"" + c +
             "\" fill-opacity=\"0.75\"/>";
      break;
    case Marker::kSquare:
      out += "<rect x=\"" + Px(x - r) + "\" y=\"" + Px(y - r) + "\" width=\"" + Px(2 * r) +
             "\" height=\"" + Px(2 * r) + "\" fill=\"" + c + "\"/>";
      break;
    case Marker::kCross:
      out += "<path d=\"M" + Px(x - r) + " " + Px(y - r) + "L" + Px(x + r) + " " + Px(y + r) + "M" +
             Px(x - r) + " " + Px(y + r) + "L" + Px(x + r) + " " + Px(y - r) + "\" stroke=\"" + c +
             "\" stroke-width=\"1.6\" fill=\"none\"/>";
      break;
  }
  out += "\n";
}

std::string Text(double x, double y, const std::string& text, const std::string& attrs) {
  return "<text x=\"" + Px(x) + "\" y=\"" + Px(y) + "\"" + (attrs.empty() ? "" : " " + attrs) +
         ">" + XmlEscape(text) + "</text>\n";
}

// the opening <svg> tag, the title element and the white background
std::string SvgOpen(int width, int height, const std::string& title) {
  std::string out;
  out += "<svg xmlns=\"http://www.w3.org/2000/svg\" class=\"plot\" width=\"" +
         std::to_string(width) + "\" height=\"" + std::to_string(height) + "\" viewBox=\"0 0 " +
         std::to_string(width) + " " + std::to_string(height) + "\" font-family=\"" + kFont +
         "\" font-size=\"12\" role=\"img\">\n";
  out += "<title>" + XmlEscape(title) + "</title>\n";
  out += "<rect x=\"0\" y=\"0\" width=\"" + std::to_string(width) + "\" height=\"" +
         std::to_string(height) + "\" fill=\"#ffffff\"/>\n";
  return out;
}

// an empty grey plot area saying "no data"
void NoDataSvg(std::string& out, double w, double top, double ph) {
  const double left = 16;
  const double pw = std::max(40.0, w - left - 16);
  out += "<rect x=\"" + Px(left) + "\" y=\"" + Px(top) + "\" width=\"" + Px(pw) + "\" height=\"" +
         Px(ph) + "\" fill=\"#fafafa\" stroke=\"#bbbbbb\"/>\n";
  out += Text(left + pw / 2, top + ph / 2, "no data",
              "text-anchor=\"middle\" dy=\"0.35em\" font-size=\"14\" fill=\"#888\"");
}

// the left margin: the widest y tick label plus room for the axis label
double LeftMargin(const Axis& ay, bool y_labelled) {
  const double font = 12;
  double lw = 0;
  for (double t : ay.ticks) lw = std::max(lw, TextWidth(FormatTick(t, ay.step), font));
  return (y_labelled ? 28.0 : 10.0) + lw + 8;
}

// equal aspect: the nice axes widened to the range with fewer units per pixel, centred on the
// data, with a common step so that the grid is square
std::pair<Axis, Axis> SquareAxes(const Axis& ax, const Axis& ay, const Range& rx, const Range& ry,
                                 double pw, double ph) {
  const double u = std::max((ax.hi - ax.lo) / pw, (ay.hi - ay.lo) / ph);
  const double cx = 0.5 * (rx.lo + rx.hi), cy = 0.5 * (ry.lo + ry.hi);
  Axis nx, ny;
  nx.lo = cx - 0.5 * u * pw, nx.hi = cx + 0.5 * u * pw;
  ny.lo = cy - 0.5 * u * ph, ny.hi = cy + 0.5 * u * ph;
  nx.step = ny.step = NiceStep(u * std::max(pw, ph), 6);
  nx.ticks = TicksIn(nx.lo, nx.hi, nx.step);
  ny.ticks = TicksIn(ny.lo, ny.hi, ny.step);
  return {nx, ny};
}

}  // namespace

std::string XmlEscape(std::string_view text) {
  std::string out;
  out.reserve(text.size());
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
      case '\'':
        out += "&#39;";
        break;
      default:
        // control characters other than tab/newline are not allowed in XML
        if (static_cast<unsigned char>(c) < 0x20 && c != '\t' && c != '\n' && c != '\r') {
          out += ' ';
        } else {
          out += c;
        }
    }
  }
  return out;
}

const std::string& PaletteColor(int i) {
  // colour-blind friendly, distinct on white
  static const std::array<std::string, 10> kPalette = {"#1f77b4", "#ff7f0e", "#2ca02c", "#d62728",
                                                       "#9467bd", "#8c564b", "#e377c2", "#7f7f7f",
                                                       "#bcbd22", "#17becf"};
  const int n = static_cast<int>(kPalette.size());
  return kPalette[static_cast<size_t>(((i % n) + n) % n)];
}

double NiceStep(double span, int target_ticks) {
  if (!std::isfinite(span) || span <= 0) return 1;
  target_ticks = std::clamp(target_ticks, 1, 50);
  const double raw = span / target_ticks;
  const double mag = std::pow(10.0, std::floor(std::log10(raw)));
  const double frac = raw / mag;
  double nice;
  if (frac < 1.5)
    nice = 1;
  else if (frac < 3)
    nice = 2;
  else if (frac < 7)
    nice = 5;
  else
    nice = 10;
  const double step = nice * mag;
  return std::isfinite(step) && step > 0 ? step : 1;
}

std::vector<double> TicksIn(double lo, double hi, double step) {
  std::vector<double> ticks;
  if (!std::isfinite(lo) || !std::isfinite(hi) || !std::isfinite(step) || step <= 0 || lo > hi) {
    return ticks;
  }
  const double k0 = std::ceil(lo / step - 1e-9);
  const double k1 = std::floor(hi / step + 1e-9);
  for (double k = k0; k <= k1 && ticks.size() <= 100; k += 1) {
    double v = k * step;
    if (std::abs(v) < step * 1e-9) v = 0;
    ticks.push_back(v);
  }
  return ticks;
}

Axis NiceAxis(double lo, double hi, int target_ticks) {
  target_ticks = std::clamp(target_ticks, 2, 20);
  if (!Plottable(lo) && !Plottable(hi)) {
    lo = 0;
    hi = 1;
  } else if (!Plottable(lo)) {
    lo = hi;
  } else if (!Plottable(hi)) {
    hi = lo;
  }
  if (lo > hi) std::swap(lo, hi);
  // a single value: a small range around it
  if (hi - lo <= 1e-12 * std::max(std::abs(lo), std::abs(hi))) {
    const double pad = lo == 0 ? 1 : 0.1 * std::abs(lo);
    lo -= pad;
    hi += pad;
  }
  Axis a;
  a.step = NiceStep(hi - lo, target_ticks);
  a.lo = std::floor(lo / a.step + 1e-9) * a.step;
  a.hi = std::ceil(hi / a.step - 1e-9) * a.step;
  if (!(a.hi > a.lo)) a.hi = a.lo + a.step;
  a.ticks = TicksIn(a.lo, a.hi, a.step);
  return a;
}

std::string FormatTick(double v, double step) {
  if (std::abs(v) < std::abs(step) * 1e-9) v = 0;
  char buf[48];
  const double mag = std::max(std::abs(v), std::abs(step));
  if (mag >= 1e6 || (step > 0 && step < 1e-5)) {
    std::snprintf(buf, sizeof buf, "%g", v);
  } else {
    const int decimals =
        step > 0 ? std::clamp(static_cast<int>(-std::floor(std::log10(step) + 1e-9)), 0, 6) : 2;
    std::snprintf(buf, sizeof buf, "%.*f", decimals, v);
  }
  std::string s = buf;
  if (s[0] == '-' && s.find_first_not_of("-0.") == std::string::npos) {
    s.erase(0, 1);  // no negative zero
  }
  return s;
}

Plot::Plot(int width_px, int height_px, std::string title, std::string x_label, std::string y_label)
    : width_(std::max(width_px, 160)),
      height_(std::max(height_px, 120)),
      title_(std::move(title)),
      x_label_(std::move(x_label)),
      y_label_(std::move(y_label)) {}

void Plot::Line(const std::vector<double>& xs, const std::vector<double>& ys,
                const std::string& color, const std::string& label, bool dashed) {
  Series s{Series::Kind::kLine, xs, ys, color, label, dashed, Marker::kCircle};
  const size_t n = std::min(xs.size(), ys.size());
  s.xs.resize(n);
  s.ys.resize(n);
  series_.push_back(std::move(s));
}

void Plot::Scatter(const std::vector<double>& xs, const std::vector<double>& ys,
                   const std::string& color, const std::string& label, Marker marker) {
  Series s{Series::Kind::kScatter, xs, ys, color, label, false, marker};
  const size_t n = std::min(xs.size(), ys.size());
  s.xs.resize(n);
  s.ys.resize(n);
  series_.push_back(std::move(s));
}

void Plot::HLine(double y, const std::string& label) {
  if (!Plottable(y)) return;
  refs_.push_back({0, y, 0, y, "#555555", label, true, true});
}

void Plot::Segment(double x0, double y0, double x1, double y1, const std::string& color,
                   bool dashed) {
  if (!Plottable(x0) || !Plottable(y0) || !Plottable(x1) || !Plottable(y1)) return;
  refs_.push_back({x0, y0, x1, y1, color, "", dashed, false});
}

void Plot::Label(double x, double y, const std::string& text) {
  if (!Plottable(x) || !Plottable(y)) return;
  notes_.push_back({x, y, text});
}

void Plot::Include(double x, double y) {
  if (Plottable(x)) extra_x_.push_back(x);
  if (Plottable(y)) extra_y_.push_back(y);
}

void Plot::EqualAspect() { equal_aspect_ = true; }

// the plot rectangle in pixels and the axes along its sides
struct Plot::Frame {
  bool has_data = false;                     // some series has a plottable point
  double left = 0, top = 0, pw = 0, ph = 0;  // the rectangle (px)
  Axis ax, ay;
  // data units to pixels
  double X(double x) const { return left + (x - ax.lo) / (ax.hi - ax.lo) * pw; }
  double Y(double y) const { return top + ph - (y - ay.lo) / (ay.hi - ay.lo) * ph; }
};

Plot::Frame Plot::Arrange() const {
  const double w = width_, h = height_;
  Frame f;
  // data ranges over everything drawn
  Range rx, ry;
  for (const auto& s : series_) {
    for (size_t i = 0; i < s.xs.size(); ++i) {
      if (!Plottable(s.xs[i]) || !Plottable(s.ys[i])) continue;
      rx.Add(s.xs[i]);
      ry.Add(s.ys[i]);
      f.has_data = true;
    }
  }
  for (const auto& r : refs_) {
    if (!r.horizontal) rx.Add(r.x0), rx.Add(r.x1);
    ry.Add(r.y0);
    ry.Add(r.y1);
  }
  for (const auto& n : notes_) rx.Add(n.x), ry.Add(n.y);
  for (double v : extra_x_) rx.Add(v);
  for (double v : extra_y_) ry.Add(v);

  // the legend's column on the right
  double legend_w = 0;
  bool legend = false;
  for (const auto& s : series_) {
    if (s.label.empty()) continue;
    legend = true;
    legend_w = std::max(legend_w, TextWidth(Shorten(s.label, 32), 11));
  }
  if (legend) legend_w = std::min(legend_w + 40, 0.4 * w);

  f.top = title_.empty() ? 14 : 34;
  const double bottom = x_label_.empty() ? 30 : 46;
  const double right = 16 + legend_w;
  f.ph = std::max(40.0, h - f.top - bottom);
  if (!f.has_data) return f;

  // y axis first: its tick labels set the left margin, which sets the plot width
  const int ty = std::clamp(static_cast<int>(f.ph / 60), 3, 5);
  f.ay = NiceAxis(ry.lo, ry.hi, ty);
  f.left = LeftMargin(f.ay, !y_label_.empty());
  f.pw = std::max(40.0, w - f.left - right);
  const int tx = std::clamp(static_cast<int>(f.pw / 100), 3, 5);
  f.ax = NiceAxis(rx.lo, rx.hi, tx);
  if (equal_aspect_) {
    // the new y ticks may need another margin; widen once more for the final width
    f.left = LeftMargin(SquareAxes(f.ax, f.ay, rx, ry, f.pw, f.ph).second, !y_label_.empty());
    f.pw = std::max(40.0, w - f.left - right);
    std::tie(f.ax, f.ay) = SquareAxes(f.ax, f.ay, rx, ry, f.pw, f.ph);
  }
  return f;
}

void Plot::AxesSvg(const Frame& f, std::string& out) const {
  const double top = f.top, left = f.left, pw = f.pw, ph = f.ph;
  // grid and frame
  out += "<g class=\"grid\" stroke=\"#e6e6e6\" stroke-width=\"1\">\n";
  for (double t : f.ax.ticks) {
    out += "<line x1=\"" + Px(f.X(t)) + "\" y1=\"" + Px(top) + "\" x2=\"" + Px(f.X(t)) +
           "\" y2=\"" + Px(top + ph) + "\"/>\n";
  }
  for (double t : f.ay.ticks) {
    out += "<line x1=\"" + Px(left) + "\" y1=\"" + Px(f.Y(t)) + "\" x2=\"" + Px(left + pw) +
           "\" y2=\"" + Px(f.Y(t)) + "\"/>\n";
  }
  out += "</g>\n";
  out += "<rect x=\"" + Px(left) + "\" y=\"" + Px(top) + "\" width=\"" + Px(pw) + "\" height=\"" +
         Px(ph) + "\" fill=\"none\" stroke=\"#999999\"/>\n";
  // ticks and their labels
  out += "<g class=\"ticks\" fill=\"#444\">\n";
  for (double t : f.ax.ticks) {
    out += "<line x1=\"" + Px(f.X(t)) + "\" y1=\"" + Px(top + ph) + "\" x2=\"" + Px(f.X(t)) +
           "\" y2=\"" + Px(top + ph + 4) + "\" stroke=\"#999999\"/>\n";
    out += Text(f.X(t), top + ph + 17, FormatTick(t, f.ax.step), "text-anchor=\"middle\"");
  }
  for (double t : f.ay.ticks) {
    out += "<line x1=\"" + Px(left - 4) + "\" y1=\"" + Px(f.Y(t)) + "\" x2=\"" + Px(left) +
           "\" y2=\"" + Px(f.Y(t)) + "\" stroke=\"#999999\"/>\n";
    out += Text(left - 7, f.Y(t), FormatTick(t, f.ay.step), "text-anchor=\"end\" dy=\"0.32em\"");
  }
  out += "</g>\n";
  // axis labels
  if (!x_label_.empty()) {
    out += Text(left + pw / 2, height_ - 10.0, x_label_, "text-anchor=\"middle\" fill=\"#222\"");
  }
  if (!y_label_.empty()) {
    const double yx = 14, yy = top + ph / 2;
    out += Text(yx, yy, y_label_,
                "text-anchor=\"middle\" fill=\"#222\" transform=\"rotate(-90 " + Px(yx) + " " +
                    Px(yy) + ")\"");
  }
}

void Plot::RefsSvg(const Frame& f, std::string& out) const {
  for (const auto& r : refs_) {
    const double x0 = r.horizontal ? f.left : f.X(r.x0);
    const double x1 = r.horizontal ? f.left + f.pw : f.X(r.x1);
    out += "<line x1=\"" + Px(x0) + "\" y1=\"" + Px(f.Y(r.y0)) + "\" x2=\"" + Px(x1) + "\" y2=\"" +
           Px(f.Y(r.y1)) + "\" stroke=\"" + XmlEscape(r.color) + "\" stroke-width=\"1.2\"" +
           (r.dashed ? " stroke-dasharray=\"5 4\"" : "") + "/>\n";
    if (!r.label.empty()) {
      out += Text(x1 - 4, f.Y(r.y0) - 5, r.label,
                  "text-anchor=\"end\" font-size=\"11\" fill=\"#444\"");
    }
  }
}

void Plot::LineSvg(const Frame& f, const Series& s, std::string& out) {
  const std::string color = XmlEscape(s.color);
  // one polyline per run of finite points
  size_t i = 0;
  while (i < s.xs.size()) {
    while (i < s.xs.size() && !(Plottable(s.xs[i]) && Plottable(s.ys[i]))) ++i;
    size_t j = i;
    std::string pts;
    while (j < s.xs.size() && Plottable(s.xs[j]) && Plottable(s.ys[j])) {
      if (!pts.empty()) pts += ' ';
      pts += Px(f.X(s.xs[j])) + "," + Px(f.Y(s.ys[j]));
      ++j;
    }
    if (j - i == 1) {
      out += "<circle cx=\"" + Px(f.X(s.xs[i])) + "\" cy=\"" + Px(f.Y(s.ys[i])) +
             "\" r=\"1.8\" fill=\"" + color + "\"/>\n";
    } else if (j - i > 1) {
      out += "<polyline points=\"" + pts + "\" fill=\"none\" stroke=\"" + color +
             "\" stroke-width=\"1.8\" stroke-linejoin=\"round\"" +
             (s.dashed ? " stroke-dasharray=\"6 4\"" : "") + "/>\n";
    }
    i = j;
  }
}

void Plot::SeriesSvg(const Frame& f, std::string& out) const {
  for (const auto& s : series_) {
    out += "<g class=\"series\">\n";
    if (s.kind == Series::Kind::kLine) {
      LineSvg(f, s, out);
    } else {
      for (size_t i = 0; i < s.xs.size(); ++i) {
        if (!Plottable(s.xs[i]) || !Plottable(s.ys[i])) continue;
        MarkerSvg(out, s.marker, f.X(s.xs[i]), f.Y(s.ys[i]), s.color,
                  s.marker == Marker::kCross ? 3.2 : 3.5);
      }
    }
    out += "</g>\n";
  }
}

void Plot::LegendSvg(const Frame& f, std::string& out) const {
  const bool any =
      std::any_of(series_.begin(), series_.end(), [](const Series& s) { return !s.label.empty(); });
  if (!any) return;
  out += "<g class=\"legend\" font-size=\"11\" fill=\"#222\">\n";
  const double lx = f.left + f.pw + 14;
  double ly = f.top + 10;
  for (const Series& s : series_) {
    if (s.label.empty()) continue;
    if (s.kind == Series::Kind::kLine) {
      out += "<line x1=\"" + Px(lx) + "\" y1=\"" + Px(ly) + "\" x2=\"" + Px(lx + 20) + "\" y2=\"" +
             Px(ly) + "\" stroke=\"" + XmlEscape(s.color) + "\" stroke-width=\"2\"" +
             (s.dashed ? " stroke-dasharray=\"6 4\"" : "") + "/>\n";
    } else {
      MarkerSvg(out, s.marker, lx + 10, ly, s.color, 3.5);
    }
    out += Text(lx + 26, ly, Shorten(s.label, 32), "dy=\"0.32em\"");
    ly += 18;
  }
  out += "</g>\n";
}

std::string Plot::Svg() const {
  std::string out = SvgOpen(width_, height_, title_);
  const Frame f = Arrange();
  if (!title_.empty()) {
    out += Text(width_ / 2.0, 21, title_,
                "text-anchor=\"middle\" font-size=\"14\" font-weight=\"600\" fill=\"#222\"");
  }
  if (!f.has_data) {
    NoDataSvg(out, width_, f.top, f.ph);
    out += "</svg>\n";
    return out;
  }
  AxesSvg(f, out);
  RefsSvg(f, out);  // reference lines below the data
  SeriesSvg(f, out);
  for (const auto& n : notes_) {
    out += Text(f.X(n.x) + 5, f.Y(n.y) - 5, n.text, "font-size=\"11\" fill=\"#444\"");
  }
  LegendSvg(f, out);
  out += "</svg>\n";
  return out;
}

void BinRates(const std::vector<double>& xs, const std::vector<double>& ys,
              const std::vector<bool>& ok, Heatmap* h) {
  const int n = h->nx * h->ny;
  h->value.assign(n, std::numeric_limits<double>::quiet_NaN());
  h->count.assign(n, 0);
  std::vector<int> good(n, 0);
  for (size_t i = 0; i < xs.size() && i < ys.size() && i < ok.size(); ++i) {
    const double fx = (xs[i] - h->x0) / (h->x1 - h->x0), fy = (ys[i] - h->y0) / (h->y1 - h->y0);
    if (!(fx >= 0 && fx <= 1 && fy >= 0 && fy <= 1)) continue;
    const int cx = std::min(h->nx - 1, static_cast<int>(fx * h->nx));
    const int cy = std::min(h->ny - 1, static_cast<int>(fy * h->ny));
    ++h->count[cy * h->nx + cx];
    good[cy * h->nx + cx] += ok[i];
  }
  for (int c = 0; c < n; ++c)
    if (h->count[c] > 0) h->value[c] = static_cast<double>(good[c]) / h->count[c];
}

namespace {
// red (0) - yellow (0.5) - green (1)
std::string RateColor(double v) {
  v = std::clamp(v, 0.0, 1.0);
  const double r0[3] = {215, 48, 39}, y[3] = {254, 224, 139}, g[3] = {26, 152, 80};
  double c[3];
  for (int k = 0; k < 3; ++k)
    c[k] = v < 0.5 ? r0[k] + (y[k] - r0[k]) * v * 2 : y[k] + (g[k] - y[k]) * (v - 0.5) * 2;
  char b[16];
  std::snprintf(b, sizeof b, "#%02x%02x%02x", static_cast<int>(c[0]), static_cast<int>(c[1]),
                static_cast<int>(c[2]));
  return b;
}
}  // namespace

std::string HeatmapSvg(const Heatmap& h, int width, int height) {
  const double left = 64, right = 16, top = 34, bottom = 48;
  const double pw = width - left - right, ph = height - top - bottom;
  const double cw = pw / h.nx, ch = ph / h.ny;
  std::string o;
  char b[512];
  std::snprintf(b, sizeof b,
                "<svg class=\"plot\" xmlns=\"http://www.w3.org/2000/svg\" width=\"%d\" "
                "height=\"%d\" viewBox=\"0 0 %d %d\" font-family=\"sans-serif\" "
                "font-size=\"12\">\n<rect width=\"%d\" height=\"%d\" fill=\"white\"/>\n"
                "<text x=\"%g\" y=\"20\" font-size=\"14\" font-weight=\"600\" "
                "text-anchor=\"middle\">%s</text>\n",
                width, height, width, height, width, height, width / 2.0,
                XmlEscape(h.title).c_str());
  o += b;
  for (int cy = 0; cy < h.ny; ++cy) {
    for (int cx = 0; cx < h.nx; ++cx) {
      const int c = cy * h.nx + cx;
      const double v = c < static_cast<int>(h.value.size()) ? h.value[c] : NAN;
      const double x = left + cx * cw, y = top + (h.ny - 1 - cy) * ch;  // y up
      const bool empty = !std::isfinite(v);
      std::snprintf(b, sizeof b,
                    "<rect x=\"%.1f\" y=\"%.1f\" width=\"%.1f\" height=\"%.1f\" fill=\"%s\" "
                    "stroke=\"white\"/>\n",
                    x, y, cw, ch, empty ? "#eeeeee" : RateColor(v).c_str());
      o += b;
      if (!empty) {
        std::snprintf(b, sizeof b,
                      "<text x=\"%.1f\" y=\"%.1f\" text-anchor=\"middle\" font-size=\"11\">"
                      "%.0f%% (%d)</text>\n",
                      x + cw / 2, y + ch / 2 + 4, 100 * v,
                      c < static_cast<int>(h.count.size()) ? h.count[c] : 0);
        o += b;
      }
    }
  }
  // axes: the range ends and the labels
  std::snprintf(b, sizeof b,
                "<text x=\"%g\" y=\"%g\" text-anchor=\"start\">%s</text>\n"
                "<text x=\"%g\" y=\"%g\" text-anchor=\"end\">%s</text>\n"
                "<text x=\"%g\" y=\"%g\" text-anchor=\"middle\">%s</text>\n",
                left, top + ph + 16, FormatTick(h.x0, (h.x1 - h.x0) / 10).c_str(), left + pw,
                top + ph + 16, FormatTick(h.x1, (h.x1 - h.x0) / 10).c_str(), left + pw / 2,
                top + ph + 36, XmlEscape(h.x_label).c_str());
  o += b;
  std::snprintf(b, sizeof b,
                "<text x=\"%g\" y=\"%g\" text-anchor=\"end\">%s</text>\n"
                "<text x=\"%g\" y=\"%g\" text-anchor=\"end\">%s</text>\n"
                "<text x=\"14\" y=\"%g\" text-anchor=\"middle\" transform=\"rotate(-90 14 %g)\">"
                "%s</text>\n</svg>",
                left - 4, top + ph, FormatTick(h.y0, (h.y1 - h.y0) / 10).c_str(), left - 4,
                top + 10, FormatTick(h.y1, (h.y1 - h.y0) / 10).c_str(), top + ph / 2, top + ph / 2,
                XmlEscape(h.y_label).c_str());
  o += b;
  return o;
}

std::string FormatNumber(const char* fmt, double v) {
  char b[64];
  std::snprintf(b, sizeof b, fmt, v);
  return b;
}

}  // namespace ksobi::report
