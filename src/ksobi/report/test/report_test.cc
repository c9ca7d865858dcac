#include "ksobi/report/report.h"

#include <gtest/gtest.h>
#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <functional>
#include <limits>
#include <regex>
#include <set>
#include <sstream>
#include <string>
#include <vector>

#include "ksobi/common/error.h"
#include "ksobi/common/rng.h"
#include "ksobi/report/svg.h"

namespace ksobi::report {
namespace {

namespace fs = std::filesystem;
constexpr double kInf = std::numeric_limits<double>::infinity();

// ---------------------------------------------------------------------------------------------
// helpers

// "" when every tag is closed in order, quotes in tags are paired and every '&' starts an
// entity; otherwise what is wrong. With html, void elements need no closing tag and the
// contents of <style> are skipped.
std::string CheckWellFormed(const std::string& s, bool html) {
  static const std::set<std::string> kVoid = {"meta", "br", "hr", "img", "input", "link", "wbr"};
  std::vector<std::string> stack;
  size_t i = 0;
  while (i < s.size()) {
    if (s[i] == '&') {
      static const std::regex kEntity("^&(#[0-9]+|[a-zA-Z]+);");
      if (!std::regex_search(s.substr(i, 12), kEntity)) return "bare & at " + std::to_string(i);
      ++i;
      continue;
    }
    if (s[i] != '<') {
      if (s[i] == '>') return "bare > at " + std::to_string(i);
      ++i;
      continue;
    }
    if (s.compare(i, 4, "<!--") == 0) {
      const size_t e = s.find("-->", i);
      if (e == std::string::npos) return "unterminated comment";
      i = e + 3;
      continue;
    }
    const size_t j = s.find('>', i);
    if (j == std::string::npos) return "unterminated tag at " + std::to_string(i);
    const std::string tag = s.substr(i + 1, j - i - 1);
    i = j + 1;
    if (tag.empty()) return "empty tag";
    if (tag[0] == '!' || tag[0] == '?') continue;  // doctype, xml declaration
    if (std::count(tag.begin(), tag.end(), '"') % 2 != 0) return "unpaired quote in <" + tag + ">";
    const bool closing = tag[0] == '/';
    const bool self = tag.back() == '/';
    size_t k = closing ? 1 : 0;
    std::string name;
    while (k < tag.size() &&
           (std::isalnum(static_cast<unsigned char>(tag[k])) || tag[k] == '-' || tag[k] == ':')) {
      name += tag[k++];
    }
    if (name.empty()) return "bad tag <" + tag + ">";
    if (closing) {
      if (stack.empty() || stack.back() != name) {
        return "</" + name + "> closes " + (stack.empty() ? std::string("nothing") : stack.back());
      }
      stack.pop_back();
    } else if (!self && !(html && kVoid.count(name))) {
      stack.push_back(name);
      if (html && name == "style") {
        const size_t e = s.find("</style>", i);
        if (e == std::string::npos) return "unterminated style";
        i = e;
      }
    }
  }
  if (!stack.empty()) return "unclosed <" + stack.back() + ">";
  return "";
}

size_t Count(const std::string& s, const std::string& what) {
  size_t n = 0;
  for (size_t p = s.find(what); p != std::string::npos; p = s.find(what, p + 1)) ++n;
  return n;
}

std::string ErrorOf(const std::function<void()>& f) {
  try {
    f();
  } catch (const InputError& e) {
    return e.what();
  }
  return "(no InputError)";
}

struct TempDir {
  fs::path path;
  TempDir() {
    path = fs::temp_directory_path() /
           ("ksobi_report_test_" + std::to_string(::getpid()) + "_" +
            ::testing::UnitTest::GetInstance()->current_test_info()->name());
    fs::remove_all(path);
    fs::create_directories(path);
  }
  ~TempDir() {
    std::error_code ec;
    fs::remove_all(path, ec);
  }
  void Write(const std::string& rel, const std::string& text) const {
    const fs::path p = path / rel;
    fs::create_directories(p.parent_path());
    std::ofstream(p) << text;
  }
};

std::string ReadAll(const fs::path& p) {
  std::ifstream in(p);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

// ---------------------------------------------------------------------------------------------
// axes

TEST(NiceAxisTest, ZeroToSeventeen) {
  const Axis a = NiceAxis(0, 17.3, 5);
  EXPECT_TRUE(a.step == 5 || a.step == 2) << a.step;
  EXPECT_LE(a.lo, 0);
  EXPECT_GE(a.hi, 17.3);
  EXPECT_LE(a.ticks.size(), 10u);
  ASSERT_GE(a.ticks.size(), 4u);
  EXPECT_EQ(a.ticks[0], 0);
  for (double t : {0.0, 10.0}) {
    EXPECT_NE(std::find(a.ticks.begin(), a.ticks.end(), t), a.ticks.end()) << t;
  }
  for (size_t i = 1; i < a.ticks.size(); ++i)
    EXPECT_NEAR(a.ticks[i] - a.ticks[i - 1], a.step, 1e-12);
}

TEST(NiceAxisTest, StepsAreOneTwoFiveAndTickCountsBounded) {
  Rng rng(7);
  for (int i = 0; i < 20000; ++i) {
    const double scale = std::pow(10.0, rng.Uniform(-6, 8));
    double lo = rng.Uniform(-1, 1) * scale, hi = rng.Uniform(-1, 1) * scale;
    const int target = 2 + static_cast<int>(rng.Uniform(0, 7));
    const Axis a = NiceAxis(lo, hi, target);
    if (lo > hi) std::swap(lo, hi);
    ASSERT_LE(a.lo, lo) << lo << " " << hi;
    ASSERT_GE(a.hi, hi) << lo << " " << hi;
    ASSERT_GE(a.ticks.size(), 2u);
    ASSERT_LE(a.ticks.size(), static_cast<size_t>(2 * target + 1))
        << lo << " " << hi << " " << target;
    const double mant = a.step / std::pow(10.0, std::floor(std::log10(a.step) + 1e-9));
    ASSERT_TRUE(std::abs(mant - 1) < 1e-9 || std::abs(mant - 2) < 1e-9 || std::abs(mant - 5) < 1e-9)
        << a.step;
  }
}

TEST(NiceAxisTest, DegenerateInput) {
  const Axis one = NiceAxis(3, 3);
  EXPECT_LT(one.lo, 3);
  EXPECT_GT(one.hi, 3);
  const Axis zero = NiceAxis(0, 0);
  EXPECT_LT(zero.lo, 0);
  EXPECT_GT(zero.hi, 0);
  const Axis bad = NiceAxis(std::nan(""), kInf);
  EXPECT_EQ(bad.lo, 0);
  EXPECT_EQ(bad.hi, 1);
  const Axis swapped = NiceAxis(10, -10);
  EXPECT_LE(swapped.lo, -10);
  EXPECT_GE(swapped.hi, 10);
  EXPECT_EQ(NiceStep(0), 1);
  EXPECT_EQ(NiceStep(-3), 1);
}

TEST(NiceAxisTest, TicksAndLabels) {
  const auto t = TicksIn(-1, 1, 0.5);
  ASSERT_EQ(t.size(), 5u);
  EXPECT_EQ(t[2], 0.0);
  EXPECT_FALSE(std::signbit(t[2]));
  EXPECT_EQ(FormatTick(15, 5), "15");
  EXPECT_EQ(FormatTick(0.5, 0.5), "0.5");
  EXPECT_EQ(FormatTick(0.3000000000000004, 0.1), "0.3");
  EXPECT_EQ(FormatTick(-1e-17, 0.2), "0.0");
  EXPECT_NE(FormatTick(2e7, 1e7).find('e'), std::string::npos);
  EXPECT_TRUE(TicksIn(0, 1, 0).empty());
}

// ---------------------------------------------------------------------------------------------
// svg

TEST(SvgTest, EscapesText) {
  EXPECT_EQ(XmlEscape("a<b & \"c\" 'd'>"), "a&lt;b &amp; &quot;c&quot; &#39;d&#39;&gt;");
}

TEST(SvgTest, LineAndScatterAreWellFormed) {
  Plot p(600, 300, "fit <ness> & \"more\"", "gen", "f");
  p.Line({0, 1, 2, 3}, {1, 2, 3, 4}, PaletteColor(0), "best <1>");
  p.Scatter({0, 1}, {2, 1}, PaletteColor(1), "pts", Marker::kCircle);
  p.Scatter({0.5}, {1.5}, PaletteColor(2), "", Marker::kCross);
  p.HLine(2.5, "ref & line");
  const std::string svg = p.Svg();
  EXPECT_EQ(CheckWellFormed(svg, false), "") << svg;
  EXPECT_EQ(Count(svg, "<svg"), 1u);
  EXPECT_EQ(Count(svg, "<polyline"), 1u);
  EXPECT_GE(Count(svg, "<circle"), 2u);
  EXPECT_NE(svg.find("fit &lt;ness&gt; &amp; &quot;more&quot;"), std::string::npos);
  EXPECT_EQ(svg.find("<ness>"), std::string::npos);
  EXPECT_NE(svg.find("best &lt;1&gt;"), std::string::npos);
  EXPECT_NE(svg.find("ref &amp; line"), std::string::npos);
  EXPECT_NE(svg.find("stroke-dasharray"), std::string::npos);
}

TEST(SvgTest, SkipsNonFinitePoints) {
  const double nan = std::nan("");
  Plot p(600, 300, "t", "x", "y");
  // a gap splits the line in two; -inf early (best so far) is dropped
  p.Line({0, 1, 2, 3, 4, 5, 6}, {-kInf, 1, 2, nan, 4, 5, 1e300}, "#000000", "a");
  p.Scatter({nan, 1, kInf}, {0, 1, 2}, "#ff0000", "b");
  const std::string svg = p.Svg();
  EXPECT_EQ(CheckWellFormed(svg, false), "");
  EXPECT_EQ(Count(svg, "<polyline"), 2u);
  EXPECT_EQ(svg.find("nan"), std::string::npos);
  EXPECT_EQ(svg.find("inf"), std::string::npos);
  EXPECT_EQ(svg.find("no data"), std::string::npos);
  // the scatter's one finite point plus the legend marker
  EXPECT_EQ(Count(svg, "fill=\"#ff0000\""), 2u);
}

TEST(SvgTest, EmptyPlotSaysNoData) {
  Plot empty(400, 200, "empty", "x", "y");
  EXPECT_NE(empty.Svg().find("no data"), std::string::npos);
  EXPECT_EQ(CheckWellFormed(empty.Svg(), false), "");
  Plot only_nan(400, 200, "nan", "x", "y");
  only_nan.Line({std::nan("")}, {1}, "#000", "a");
  only_nan.HLine(0.5, "h");
  only_nan.EqualAspect();
  EXPECT_NE(only_nan.Svg().find("no data"), std::string::npos);
  Plot tiny(1, 1, "", "", "");
  tiny.Line({1, 1}, {2, 2}, "#000", "");
  EXPECT_EQ(CheckWellFormed(tiny.Svg(), false), "");
}

TEST(SvgTest, EqualAspectGivesSquareGrid) {
  Plot p(700, 400, "top", "x (m)", "y (m)");
  p.Scatter({15, 18, 21}, {-1, 0.5, 2}, "#000000", "k");
  p.Segment(0, 0, 15, 0, "#555555", true);
  p.EqualAspect();
  const std::string svg = p.Svg();
  ASSERT_EQ(CheckWellFormed(svg, false), "");
  // grid lines: vertical ones have x1 == x2, horizontal ones y1 == y2
  const size_t g0 = svg.find("<g class=\"grid\"");
  const size_t g1 = svg.find("</g>", g0);
  const std::string grid = svg.substr(g0, g1 - g0);
  std::regex line("x1=\"([-0-9.]+)\" y1=\"([-0-9.]+)\" x2=\"([-0-9.]+)\" y2=\"([-0-9.]+)\"");
  std::vector<double> xs, ys;
  for (auto it = std::sregex_iterator(grid.begin(), grid.end(), line); it != std::sregex_iterator();
       ++it) {
    const double x1 = std::stod((*it)[1]), y1 = std::stod((*it)[2]);
    const double x2 = std::stod((*it)[3]), y2 = std::stod((*it)[4]);
    if (x1 == x2) xs.push_back(x1);
    if (y1 == y2) ys.push_back(y1);
  }
  ASSERT_GE(xs.size(), 3u);
  ASSERT_GE(ys.size(), 2u);
  EXPECT_NEAR(xs[1] - xs[0], ys[0] - ys[1], 0.25);
}

// ---------------------------------------------------------------------------------------------
// parsing

TEST(ParseTest, ConfigIsFlattened) {
  const auto c = ParseConfig(
      R"({"budget": {"generations": 400, "population": 200}, "seeds": [1, 2], "name": "demo",
          "runs": [{"a": true}]})",
      "config.json");
  auto find = [&](const std::string& k) {
    for (const auto& [key, v] : c) {
      if (key == k) return v;
    }
    return std::string("(missing)");
  };
  ASSERT_EQ(c.size(), 5u);
  EXPECT_EQ(c[0].first, "budget.generations");  // file order, not sorted
  EXPECT_EQ(c[2].first, "seeds");
  EXPECT_EQ(find("budget.generations"), "400");
  EXPECT_EQ(find("seeds"), "[1,2]");
  EXPECT_EQ(find("name"), "demo");
  EXPECT_EQ(find("runs[0].a"), "true");
}

// ---------------------------------------------------------------------------------------------
// end to end

void WriteDemoRun(const TempDir& d) {
  d.Write("summary.json", R"({
    "teacher": {"name": "FCP <kick> & \"x\"", "mean_distance": 17.12, "stderr": 0.21,
                "ci95": [16.71, 17.53], "fall_rate": 0.0, "trials": 100},
    "learned": {"name": "learned", "mean_distance": 20.04, "stderr": 0.12,
                "ci95": [19.80, 20.28], "fall_rate": 0.02, "trials": 100, "fitness": 20.0},
    "accuracy": {"name": "accuracy", "mean_distance": 18.81, "stderr": 0.29,
                 "ci95": [18.24, 19.38], "fall_rate": 0.01, "trials": 100,
                 "angle_error_deg": 1.3, "angle_error_sd_deg": 1.78},
    "air": {"name": "air", "mean_distance": 19.23, "stderr": 0.38, "ci95": [18.49, 19.97],
            "fall_rate": 0.05, "trials": 100, "air_distance": 11.4, "air_distance_sd": 0.25}
  })");
  d.Write("config.json",
          R"({"name": "demo <run>", "date": "2024-05-01", "budget": {"generations": 3},
              "machine": {"threads": 8}})");
  d.Write("reduction.txt", "kept 42 of 300 parameters\nfused < 0.5 deg\n");
  d.Write("opt_initial/stats.csv", results::StatsCsvHeader() +
                                       "1,-1,-1,-1,-inf,0.5,1,200,200,1.5,133.3\n"
                                       "2,10.5,4.5,5,10.5,0.45,1.4,400,50,3.0,133.3\n"
                                       "3,14.25,8.5,9,14.25,0.41,1.9,600,12,4.5,133.3\n");
  d.Write("eval/learned.json", R"({"name": "learned", "trials": [
      {"ball_final": [20.1, 0.4], "angle_offset_deg": 1.1, "air_distance": 7.0, "max_height": 1.9,
       "failure": null},
      {"ball_final": [19.7, -0.8], "angle_offset_deg": -2.3, "air_distance": 6.5,
       "max_height": 1.8, "failure": null},
      {"ball_final": [0.3, 0.1], "angle_offset_deg": null, "air_distance": 0, "max_height": 0.04,
       "failure": "fell"}],
    "trajectory": [[0, 0, 0.04], [1, 0, 0.5], [4, 0, 1.5], [8, 0, 1.9], [12, 0, 0.9], [15, 0, 0.04]]})");
  d.Write("eval/air.json", R"({"name": "air", "trials": [
      {"ball_final": [19.0, 1.2], "angle_offset_deg": 3.6, "air_distance": 11.4,
       "max_height": 2.8, "failure": null}],
    "trajectory": [[0, 0, 0.04], [3, 0, 1.8], [8, 0, 2.8], [13, 0, 0.6], [16, 0, 0.04]]})");
}

TEST(ReportTest, EndToEnd) {
  TempDir d;
  WriteDemoRun(d);
  const std::string out = WriteReport(d.path.string());
  EXPECT_EQ(fs::path(out), d.path / "report.html");
  const std::string html = ReadAll(out);
  ASSERT_FALSE(html.empty());
  EXPECT_EQ(CheckWellFormed(html, true), "");
  // the learning curve's wall time is the run's: stats.csv's wall_s is per generation
  EXPECT_NE(html.find("wall time 9.0 s"), std::string::npos);

  // table 1: rows in order, with the numbers
  const size_t t0 = html.find("<table class=\"main\"");
  ASSERT_NE(t0, std::string::npos);
  const std::string table = html.substr(t0, html.find("</table>", t0) - t0);
  size_t last = 0;
  for (const char* row : {"Teacher", "Seed (observed)", "Learned", "Accuracy", "Air distance"}) {
    const size_t p = table.find(std::string("</span>") + row);
    ASSERT_NE(p, std::string::npos) << row;
    EXPECT_GT(p, last) << row;
    last = p;
  }
  for (const char* s : {"17.12", "20.04", "\u00b1 0.12", "[19.80, 20.28]", "2.0 %", "18.81",
                        "1.30 \u00b1 1.78", "19.23", "11.40 \u00b1 0.25", ">100<"}) {
    EXPECT_NE(table.find(s), std::string::npos) << s;
  }
  EXPECT_NE(table.find("not available"), std::string::npos);  // the seed row
  EXPECT_NE(table.find("FCP &lt;kick&gt; &amp; &quot;x&quot;"), std::string::npos);
  EXPECT_EQ(html.find("FCP <kick>"), std::string::npos);
  // thesis reference
  EXPECT_NE(html.find("20.0 (\u00b1 0.12)"), std::string::npos);
  EXPECT_NE(html.find("11.4 m (\u00b1 0.25 m)"), std::string::npos);

  // plots: learning curve, side view, top view
  EXPECT_GE(Count(html, "<svg"), 3u);
  EXPECT_NE(html.find("air distance height"), std::string::npos);
  EXPECT_NE(html.find("goal posts"), std::string::npos);
  EXPECT_NE(html.find("failed trial"), std::string::npos);
  EXPECT_NE(html.find("opt_accuracy/stats.csv</code>: not available"), std::string::npos);

  // header, config, reduction
  EXPECT_NE(html.find("<h1>demo &lt;run&gt;</h1>"), std::string::npos);
  EXPECT_NE(html.find("2024-05-01"), std::string::npos);
  EXPECT_NE(html.find("budget.generations"), std::string::npos);
  EXPECT_NE(html.find("fused &lt; 0.5 deg"), std::string::npos);

  // self-contained: no external scripts, styles, fonts or images
  for (const char* s : {"<script", "<link", "<img", "src=", "@import", "url(", "href=\"http",
                        "href='http", "@font-face"}) {
    EXPECT_EQ(html.find(s), std::string::npos) << s;
  }
  // the only "http" is the SVG namespace name
  EXPECT_EQ(Count(html, "http"), Count(html, "xmlns=\"http://www.w3.org/2000/svg\""));
}

TEST(ReportTest, CustomOutputAndMinimalRun) {
  TempDir d;
  d.Write("summary.json", "{}");
  const fs::path out = d.path / "custom.html";
  EXPECT_EQ(WriteReport(d.path.string(), out.string()), out.string());
  const std::string html = ReadAll(out);
  EXPECT_EQ(CheckWellFormed(html, true), "");
  EXPECT_GE(Count(html, "not available"), 10u);
  EXPECT_EQ(Count(html, "<svg"), 0u);
  EXPECT_FALSE(fs::exists(d.path / "report.html"));
}

TEST(ReportTest, MissingInputsGiveInputErrors) {
  TempDir d;
  const std::string missing = (d.path / "nope").string();
  EXPECT_NE(ErrorOf([&] { WriteReport(missing); }).find(missing + ": run directory not found"),
            std::string::npos);
  EXPECT_NE(ErrorOf([&] {
              WriteReport(d.path.string());
            }).find((d.path / "summary.json").string() + ": not found"),
            std::string::npos);
  EXPECT_FALSE(fs::exists(d.path / "report.html"));
}

TEST(ReportTest, MalformedStatsCsvNamesFileAndLine) {
  TempDir d;
  WriteDemoRun(d);
  d.Write("opt_air/stats.csv", results::StatsCsvHeader() + "1,2,3,4,5,6,7,8,9,10,11\n1,2,x\n");
  const std::string e = ErrorOf([&] { WriteReport(d.path.string()); });
  EXPECT_NE(e.find((d.path / "opt_air" / "stats.csv").string() + ":3: expected 11 fields"),
            std::string::npos)
      << e;
  EXPECT_FALSE(fs::exists(d.path / "report.html"));
}

TEST(ReportTest, MalformedEvalJsonNamesFile) {
  TempDir d;
  WriteDemoRun(d);
  d.Write("eval/seed.json", "{\"name\": \"seed\",\n \"trials\": [\n");
  const std::string e = ErrorOf([&] { WriteReport(d.path.string()); });
  EXPECT_NE(e.find((d.path / "eval" / "seed.json").string() + ":"), std::string::npos) << e;
  EXPECT_NE(e.find("malformed JSON"), std::string::npos) << e;
}

}  // namespace
}  // namespace ksobi::report
