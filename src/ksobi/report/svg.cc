#include "ksobi/report/svg.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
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

std::string Plot::Svg() const {
  const double w = width_, h = height_;
  const double font = 12;
  std::string out;
  out += "<svg xmlns=\"http://www.w3.org/2000/svg\" class=\"plot\" width=\"" +
         std::to_string(width_) + "\" height=\"" + std::to_string(height_) + "\" viewBox=\"0 0 " +
         std::to_string(width_) + " " + std::to_string(height_) + "\" font-family=\"" + kFont +
         "\" font-size=\"12\" role=\"img\">\n";
  out += "<title>" + XmlEscape(title_) + "</title>\n";
  out += "<rect x=\"0\" y=\"0\" width=\"" + std::to_string(width_) + "\" height=\"" +
         std::to_string(height_) + "\" fill=\"#ffffff\"/>\n";

  // data ranges over everything drawn
  Range rx, ry;
  bool has_data = false;
  for (const auto& s : series_) {
    for (size_t i = 0; i < s.xs.size(); ++i) {
      if (!Plottable(s.xs[i]) || !Plottable(s.ys[i])) continue;
      rx.Add(s.xs[i]);
      ry.Add(s.ys[i]);
      has_data = true;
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

  // legend entries and their column on the right
  std::vector<const Series*> legend;
  double legend_w = 0;
  for (const auto& s : series_) {
    if (s.label.empty()) continue;
    legend.push_back(&s);
    legend_w = std::max(legend_w, TextWidth(Shorten(s.label, 32), 11));
  }
  if (!legend.empty()) legend_w = std::min(legend_w + 40, 0.4 * w);

  const double top = title_.empty() ? 14 : 34;
  const double bottom = x_label_.empty() ? 30 : 46;
  const double right = 16 + legend_w;
  const double ph = std::max(40.0, h - top - bottom);
  const int ty = std::clamp(static_cast<int>(ph / 60), 3, 5);

  if (!title_.empty()) {
    out += Text(w / 2, 21, title_,
                "text-anchor=\"middle\" font-size=\"14\" font-weight=\"600\" fill=\"#222\"");
  }
  if (!has_data) {
    const double left = 16;
    const double pw = std::max(40.0, w - left - 16);
    out += "<rect x=\"" + Px(left) + "\" y=\"" + Px(top) + "\" width=\"" + Px(pw) + "\" height=\"" +
           Px(ph) + "\" fill=\"#fafafa\" stroke=\"#bbbbbb\"/>\n";
    out += Text(left + pw / 2, top + ph / 2, "no data",
                "text-anchor=\"middle\" dy=\"0.35em\" font-size=\"14\" fill=\"#888\"");
    out += "</svg>\n";
    return out;
  }

  // y axis first: its tick labels set the left margin, which sets the plot width
  Axis ay = NiceAxis(ry.lo, ry.hi, ty);
  auto left_for = [&](const Axis& a) {
    double lw = 0;
    for (double t : a.ticks) lw = std::max(lw, TextWidth(FormatTick(t, a.step), font));
    return (y_label_.empty() ? 10.0 : 28.0) + lw + 8;
  };
  double left = left_for(ay);
  double pw = std::max(40.0, w - left - right);
  const int tx = std::clamp(static_cast<int>(pw / 100), 3, 5);
  Axis ax = NiceAxis(rx.lo, rx.hi, tx);

  if (equal_aspect_) {
    // widen the range with fewer units per pixel; a common step gives a square grid
    auto widen = [&](double pw_now) {
      // units per pixel from the nice ranges, centred on the data
      const double u = std::max((ax.hi - ax.lo) / pw_now, (ay.hi - ay.lo) / ph);
      const double cx = 0.5 * (rx.lo + rx.hi), cy = 0.5 * (ry.lo + ry.hi);
      Axis nx, ny;
      nx.lo = cx - 0.5 * u * pw_now, nx.hi = cx + 0.5 * u * pw_now;
      ny.lo = cy - 0.5 * u * ph, ny.hi = cy + 0.5 * u * ph;
      nx.step = ny.step = NiceStep(u * std::max(pw_now, ph), 6);
      nx.ticks = TicksIn(nx.lo, nx.hi, nx.step);
      ny.ticks = TicksIn(ny.lo, ny.hi, ny.step);
      return std::pair{nx, ny};
    };
    // the new y ticks may need another margin; widen once more for the final width
    left = left_for(widen(pw).second);
    pw = std::max(40.0, w - left - right);
    std::tie(ax, ay) = widen(pw);
  }

  const double xspan = ax.hi - ax.lo, yspan = ay.hi - ay.lo;
  auto X = [&](double x) { return left + (x - ax.lo) / xspan * pw; };
  auto Y = [&](double y) { return top + ph - (y - ay.lo) / yspan * ph; };

  // grid, frame, ticks and labels
  out += "<g class=\"grid\" stroke=\"#e6e6e6\" stroke-width=\"1\">\n";
  for (double t : ax.ticks) {
    out += "<line x1=\"" + Px(X(t)) + "\" y1=\"" + Px(top) + "\" x2=\"" + Px(X(t)) + "\" y2=\"" +
           Px(top + ph) + "\"/>\n";
  }
  for (double t : ay.ticks) {
    out += "<line x1=\"" + Px(left) + "\" y1=\"" + Px(Y(t)) + "\" x2=\"" + Px(left + pw) +
           "\" y2=\"" + Px(Y(t)) + "\"/>\n";
  }
  out += "</g>\n";
  out += "<rect x=\"" + Px(left) + "\" y=\"" + Px(top) + "\" width=\"" + Px(pw) + "\" height=\"" +
         Px(ph) + "\" fill=\"none\" stroke=\"#999999\"/>\n";
  out += "<g class=\"ticks\" fill=\"#444\">\n";
  for (double t : ax.ticks) {
    out += "<line x1=\"" + Px(X(t)) + "\" y1=\"" + Px(top + ph) + "\" x2=\"" + Px(X(t)) +
           "\" y2=\"" + Px(top + ph + 4) + "\" stroke=\"#999999\"/>\n";
    out += Text(X(t), top + ph + 17, FormatTick(t, ax.step), "text-anchor=\"middle\"");
  }
  for (double t : ay.ticks) {
    out += "<line x1=\"" + Px(left - 4) + "\" y1=\"" + Px(Y(t)) + "\" x2=\"" + Px(left) +
           "\" y2=\"" + Px(Y(t)) + "\" stroke=\"#999999\"/>\n";
    out += Text(left - 7, Y(t), FormatTick(t, ay.step), "text-anchor=\"end\" dy=\"0.32em\"");
  }
  out += "</g>\n";
  if (!x_label_.empty()) {
    out += Text(left + pw / 2, h - 10, x_label_, "text-anchor=\"middle\" fill=\"#222\"");
  }
  if (!y_label_.empty()) {
    const double yx = 14, yy = top + ph / 2;
    out += Text(yx, yy, y_label_,
                "text-anchor=\"middle\" fill=\"#222\" transform=\"rotate(-90 " + Px(yx) + " " +
                    Px(yy) + ")\"");
  }

  // reference lines below the data
  for (const auto& r : refs_) {
    const double x0 = r.horizontal ? left : X(r.x0), x1 = r.horizontal ? left + pw : X(r.x1);
    out += "<line x1=\"" + Px(x0) + "\" y1=\"" + Px(Y(r.y0)) + "\" x2=\"" + Px(x1) + "\" y2=\"" +
           Px(Y(r.y1)) + "\" stroke=\"" + XmlEscape(r.color) + "\" stroke-width=\"1.2\"" +
           (r.dashed ? " stroke-dasharray=\"5 4\"" : "") + "/>\n";
    if (!r.label.empty()) {
      out +=
          Text(x1 - 4, Y(r.y0) - 5, r.label, "text-anchor=\"end\" font-size=\"11\" fill=\"#444\"");
    }
  }

  // series
  for (const auto& s : series_) {
    const std::string color = XmlEscape(s.color);
    out += "<g class=\"series\">\n";
    if (s.kind == Series::Kind::kLine) {
      // one polyline per run of finite points
      size_t i = 0;
      while (i < s.xs.size()) {
        while (i < s.xs.size() && !(Plottable(s.xs[i]) && Plottable(s.ys[i]))) ++i;
        size_t j = i;
        std::string pts;
        while (j < s.xs.size() && Plottable(s.xs[j]) && Plottable(s.ys[j])) {
          if (!pts.empty()) pts += ' ';
          pts += Px(X(s.xs[j])) + "," + Px(Y(s.ys[j]));
          ++j;
        }
        if (j - i == 1) {
          out += "<circle cx=\"" + Px(X(s.xs[i])) + "\" cy=\"" + Px(Y(s.ys[i])) +
                 "\" r=\"1.8\" fill=\"" + color + "\"/>\n";
        } else if (j - i > 1) {
          out += "<polyline points=\"" + pts + "\" fill=\"none\" stroke=\"" + color +
                 "\" stroke-width=\"1.8\" stroke-linejoin=\"round\"" +
                 (s.dashed ? " stroke-dasharray=\"6 4\"" : "") + "/>\n";
        }
        i = j;
      }
    } else {
      for (size_t i = 0; i < s.xs.size(); ++i) {
        if (!Plottable(s.xs[i]) || !Plottable(s.ys[i])) continue;
        MarkerSvg(out, s.marker, X(s.xs[i]), Y(s.ys[i]), s.color,
                  s.marker == Marker::kCross ? 3.2 : 3.5);
      }
    }
    out += "</g>\n";
  }

  for (const auto& n : notes_) {
    out += Text(X(n.x) + 5, Y(n.y) - 5, n.text, "font-size=\"11\" fill=\"#444\"");
  }

  // legend
  if (!legend.empty()) {
    out += "<g class=\"legend\" font-size=\"11\" fill=\"#222\">\n";
    const double lx = left + pw + 14;
    double ly = top + 10;
    for (const Series* s : legend) {
      if (s->kind == Series::Kind::kLine) {
        out += "<line x1=\"" + Px(lx) + "\" y1=\"" + Px(ly) + "\" x2=\"" + Px(lx + 20) +
               "\" y2=\"" + Px(ly) + "\" stroke=\"" + XmlEscape(s->color) +
               "\" stroke-width=\"2\"" + (s->dashed ? " stroke-dasharray=\"6 4\"" : "") + "/>\n";
      } else {
        MarkerSvg(out, s->marker, lx + 10, ly, s->color, 3.5);
      }
      out += Text(lx + 26, ly, Shorten(s->label, 32), "dy=\"0.32em\"");
      ly += 18;
    }
    out += "</g>\n";
  }
  out += "</svg>\n";
  return out;
}

}  // namespace ksobi::report
