#include "quatviz/viz/layout.hpp"

#include "quatviz/text_format.hpp"
#include "clip.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <numeric>

namespace quatviz::viz {

namespace {

/// Text sizes in pixels of the 1200 x 900 reference canvas. The smallest is 1.94 % of the page
/// height: readable from the back of a lecture hall at any canvas size.
constexpr double kTitleSize = 36, kBodySize = 22, kLegendSize = 21, kTickSize = 17.5;
constexpr double kMinTextShare = 0.018;
/// The largest share of the page height the notes under the title take.
constexpr double kMaxNotesShare = 0.25;
/// With a text size given (the window's), the title is this much larger than the body text.
constexpr double kTitleOverBody = 1.3;
/// The least share of a view's height its picture keeps in the window, the text shortened if need be.
constexpr double kLeastPlotShare = 0.55, kLeastChartsShare = 0.45;

/// The layout's running state: the page, its unit and the text placed so far.
struct Page {
  FigureLayout out;
  /// Pixels per reference pixel of the drawing (`u`) and of the text and the room around it (`tu`):
  /// the same for a figure on its own page, the window's text size in a view.
  double u = 1, tu = 1, minText = 0, margin = 0;
  /// The text at the window's size (a view in the window), not a share of the page.
  bool windowText = false;
  const Theme* theme = nullptr;

  double size(double reference) const { return std::max(reference * tu, minText); }

  PageText text(double x, double y, const std::string& s, double size, const Rgb& colour, bool bold = false,
                Anchor anchor = Anchor::Left, bool backed = false) const {
    PageText t{x, y, s, size, colour, bold, anchor, {}, backed};
    const double w = textWidth(s, size, bold);
    const double left = anchor == Anchor::Left ? x : anchor == Anchor::Centre ? x - w / 2 : x - w;
    // DejaVu Sans: the font's box reaches 0.93 of the size above the baseline and 0.24 below
    // (the extent PDF readers give its words).
    t.box = {left, y - 0.93 * size, w, 1.17 * size};
    return t;
  }
  void add(PageText t) { out.texts.push_back(std::move(t)); }
  void line(std::vector<std::array<double, 2>> points, const Rgb& colour, double width, Dash dash = Dash::Solid,
            std::optional<Rect> clip = std::nullopt, int method = -1, double opacity = 1) {
    out.lines.push_back({std::move(points), colour, width, dash, 4 * u * std::max(width / (2.5 * u), 0.6), opacity, clip, method});
  }
};

std::vector<std::string> wrap(const std::string& text, double size, double width, bool bold = false) {
  std::vector<std::string> lines;
  std::string line, word;
  auto flushWord = [&] {
    if (word.empty()) return;
    const std::string candidate = line.empty() ? word : line + " " + word;
    if (!line.empty() && textWidth(candidate, size, bold) > width) {
      lines.push_back(line);
      line = word;
    } else {
      line = candidate;
    }
    word.clear();
  };
  for (char c : text) {
    if (c == '\n') {
      flushWord();
      if (!line.empty()) lines.push_back(line);
      line.clear();
    } else if (c == ' ') {
      flushWord();
    } else {
      word += c;
    }
  }
  flushWord();
  if (!line.empty()) lines.push_back(line);
  return lines;
}

/// Lines cut to at most `count`, the last one ending in an ellipsis when some were cut; the lines
/// cut are added to `dropped`.
std::vector<std::string> cutLines(std::vector<std::string> lines, std::size_t count, double size, double width, bool bold,
                                  std::vector<std::string>& dropped) {
  if (lines.size() <= count) return lines;
  for (std::size_t i = count; i < lines.size(); ++i) dropped.push_back(lines[i]);
  lines.resize(count);
  if (!lines.empty()) {
    std::string& last = lines.back();
    while (!last.empty() && textWidth(last + " …", size, bold) > width) {
      const auto space = last.find_last_of(' ');
      last.erase(space == std::string::npos ? 0 : space);
    }
    last += last.empty() ? "…" : " …";
  }
  return lines;
}

/// Tick values covering [lo, hi]: 1, 2 or 5 times a power of ten apart, about `count` of them.
double niceStep(double lo, double hi, int count) {
  const double raw = std::max((hi - lo) / count, 1e-300);
  const double power = std::pow(10, std::floor(std::log10(raw)));
  for (double m : {1.0, 2.0, 2.5, 5.0, 10.0}) {
    if (m * power >= raw * 0.999) return m * power;
  }
  return 10 * power;
}

std::string tickText(double v, double step) {
  if (std::abs(v) < step * 1e-6) v = 0;
  if (v != 0 && (std::abs(step) >= 1e6 || std::abs(step) < 1e-6)) {
    // Scientific notation: as many digits as tell the ticks apart.
    char text[48];
    std::snprintf(text, sizeof text, "%.3g", v);
    std::string s = text;
    if (s[0] == '-') s = "−" + s.substr(1);
    return s;
  }
  // As many decimals as the step needs (0.25 needs two).
  int decimals = 0;
  while (decimals < 8 && std::abs(step * std::pow(10, decimals) - std::round(step * std::pow(10, decimals))) > 1e-6 * step * std::pow(10, decimals)) ++decimals;
  char text[48];
  std::snprintf(text, sizeof text, "%.*f", decimals, v);
  std::string s = text;
  if (s[0] == '-') s = "−" + s.substr(1);  // a true minus sign
  return s;
}

/// The swatch of a legend entry: a short line in the entry's pattern and its glyph in the middle.
void addSwatch(Page& page, double x, double y, double length, const LegendEntry& e) {
  const double u = page.u;
  page.line({{{x, y}}, {{x + length, y}}}, e.colour, 3 * u, e.dash, std::nullopt, -1, e.opacity);
  if (e.shape) page.out.glyphs.push_back({x + length / 2, y, *e.shape, e.colour, page.theme->foreground, 12 * page.tu, 1.2 * u});
}

struct LegendBlock {
  double width = 0, height = 0;
};

/// The legend as one column at (x, top); returns its size. With `draw` false it only measures.
LegendBlock legendColumn(Page& page, const Figure& f, const std::vector<LegendEntry>& legend, double x, double top, bool draw) {
  const double size = page.size(kLegendSize), swatch = 42 * page.tu, gap = 10 * page.tu;
  LegendBlock block;
  double y = top + 0.93 * size;
  for (const auto& e : legend) {
    if (draw) {
      addSwatch(page, x, y - 0.3 * size, swatch, e);
      PageText text = page.text(x + swatch + gap, y, e.text, size, f.theme.foreground);
      text.method = e.method;
      page.add(text);
    }
    block.width = std::max(block.width, swatch + gap + textWidth(e.text, size));
    y += size * 1.45;
  }
  block.height = y - top - 0.93 * size;
  return block;
}

/// The legend as rows at the bottom, entries side by side; returns its height.
double legendRows(Page& page, const Figure& f, const std::vector<LegendEntry>& legend, double left, double right, double bottom, bool draw) {
  const double size = page.size(kLegendSize), swatch = 42 * page.tu, gap = 10 * page.tu, spacing = 28 * page.tu;
  // An entry wider than a row is cut to it with an ellipsis.
  std::vector<std::string> texts;
  for (const auto& e : legend) {
    std::vector<std::string> dropped;
    const auto lines = cutLines(wrap(e.text, size, right - left - swatch - gap), 1, size, right - left - swatch - gap, false, dropped);
    texts.push_back(lines.empty() ? e.text : lines.front());
    if (draw && !dropped.empty()) page.out.dropped.push_back(e.text);
  }
  std::vector<std::vector<std::size_t>> rows(1);
  double x = left;
  for (std::size_t i = 0; i < legend.size(); ++i) {
    const double w = swatch + gap + textWidth(texts[i], size);
    if (x > left && x + w > right) rows.emplace_back(), x = left;
    rows.back().push_back(i);
    x += w + spacing;
  }
  const double rowHeight = size * 1.45, height = rowHeight * double(rows.size());
  if (draw) {
    double y = bottom - height + 0.93 * size + 0.05 * size;
    for (const auto& row : rows) {
      x = left;
      for (std::size_t i : row) {
        addSwatch(page, x, y - 0.3 * size, swatch, legend[i]);
        PageText text = page.text(x + swatch + gap, y, texts[i], size, f.theme.foreground);
        text.method = legend[i].method;
        page.add(text);
        x += swatch + gap + textWidth(texts[i], size) + spacing;
      }
      y += rowHeight;
    }
  }
  return height;
}

/// The colour bar in a column at (x, top) no taller than `maxHeight`; returns its width.
double colourBar(Page& page, const Figure& f, double x, double top, double maxHeight, double maxWidth) {
  const ColourBar& bar = *f.colourBar;
  const double size = page.size(kTickSize), u = page.u;
  double y = top;
  for (const auto& line : wrap(bar.title, size, maxWidth)) {
    y += size * 1.2;
    page.add(page.text(x, y, line, size, f.theme.foreground));
  }
  const double barTop = y + 1.0 * size, barW = 18 * u;
  const double barH = std::clamp(maxHeight - (barTop - top) - size, 40 * u, 260 * u);
  page.out.rects.push_back({{x, barTop, barW, barH}, f.theme.foreground, 1, true, bar.scale});
  // As many ticks as stand apart on the bar.
  const double step = niceStep(bar.minimum, bar.maximum, std::clamp(static_cast<int>(barH / (1.5 * size)), 1, 4));
  double width = barW;
  for (double v = std::ceil(bar.minimum / step - 1e-9) * step; v <= bar.maximum + step * 1e-9; v += step) {
    const double ty = barTop + barH * (1 - (v - bar.minimum) / std::max(bar.maximum - bar.minimum, 1e-300));
    page.line({{{x + barW, ty}}, {{x + barW + 6 * u, ty}}}, f.theme.foreground, 1.5 * u);
    const PageText t = page.text(x + barW + 10 * u, ty + 0.3 * size, tickText(v, step), size, f.theme.foreground);
    width = std::max(width, t.box.right() - x);
    page.add(t);
  }
  return width;
}

/// The least height of a chart's data area: a few of its text lines, so that a small view still
/// shows the curves.
double leastChartDataHeight(double tick) { return 5 * tick; }

/// The height a chart's cell needs beside its title and notes: the y label, the data area at its
/// least, the x ticks and the x label.
double chartFrameHeight(double tick, double pad) { return tick * 2.1 + leastChartDataHeight(tick) + tick * 3.4 + pad; }

/// The charts in a grid over the plot area.
void layoutCharts(Page& page, const Figure& f) {
  const Rect& area = page.out.plot;
  const std::size_t n = f.charts.size();
  const double u = page.u, tick = page.size(kTickSize), titleSize = page.size(kBodySize);
  const double pad = 14 * page.tu;
  // Two charts side by side on a wide area, or where stacked they would be too low to show
  // their curves and side by side each still has room for its ticks.
  const double leastCell = chartFrameHeight(tick, pad) + 2 * titleSize * 1.2;
  const bool sideBySide = area.width > 1.1 * area.height || (area.height / 2 < leastCell && area.width / 2 >= 14 * tick);
  const int columns = n == 1 ? 1 : n == 2 ? (sideBySide ? 2 : 1) : 2;
  const int rows = static_cast<int>((n + static_cast<std::size_t>(columns) - 1) / static_cast<std::size_t>(columns));
  const Rgb& fg = f.theme.foreground;
  const Rgb muted = fade(fg, f.theme, 0.3);
  bool firstBox = true;
  for (std::size_t k = 0; k < n; ++k) {
    const Chart& c = f.charts[k];
    const double cw = area.width / columns, ch = area.height / rows;
    const Rect cell{area.x + cw * double(k % static_cast<std::size_t>(columns)), area.y + ch * double(k / static_cast<std::size_t>(columns)), cw, ch};
    // The title and notes take what the frame and the least data area leave: notes first, then
    // the title's later lines, give way (cut with an ellipsis), so that no chart's text reaches
    // past its cell.
    // In the window a chart's curves keep 40 % of its cell: its notes, then its title's later
    // lines, are cut first (two lines of title kept where the least data area leaves room).
    const double leastData = page.windowText ? std::max(leastChartDataHeight(tick), 0.4 * cell.height) : leastChartDataHeight(tick);
    const double textRoom = std::max(cell.height - chartFrameHeight(tick, pad) + leastChartDataHeight(tick) - leastData, 0.0);
    const double hardRoom = std::max(cell.height - chartFrameHeight(tick, pad), 0.0);
    const auto titleCount = std::max(static_cast<std::size_t>(textRoom / (titleSize * 1.2)), std::min<std::size_t>(2, static_cast<std::size_t>(hardRoom / (titleSize * 1.2))));
    std::vector<std::string> titleLines = wrap(c.title, titleSize, cell.width - 2 * pad, true);
    titleLines = cutLines(std::move(titleLines), titleCount, titleSize, cell.width - 2 * pad, true, page.out.dropped);
    std::vector<std::string> noteLines;
    for (const auto& note : c.notes) {
      for (auto& line : wrap(note, tick, cell.width - 2 * pad)) noteLines.push_back(std::move(line));
    }
    const double noteRoom = textRoom - titleSize * 1.2 * double(titleLines.size());
    noteLines = cutLines(std::move(noteLines), static_cast<std::size_t>(std::max(noteRoom, 0.0) / (tick * 1.3)), tick, cell.width - 2 * pad, false,
                         page.out.dropped);
    double top = cell.y;
    for (const auto& line : titleLines) {
      top += titleSize * 1.2;
      page.add(page.text(cell.x + pad, top, line, titleSize, fg, true));
    }
    for (const auto& line : noteLines) {
      top += tick * 1.3;
      page.add(page.text(cell.x + pad, top, line, tick, muted));
    }

    // Ranges: fitted to the data, then widened to whole ticks.
    double xLo = 1e300, xHi = -1e300, yLo = 1e300, yHi = -1e300;
    for (const auto& s : c.series) {
      for (std::size_t i = 0; i < s.x.size(); ++i) {
        if (!std::isfinite(s.x[i]) || !std::isfinite(s.y[i])) continue;
        if (c.logY && !(s.y[i] > 0)) continue;
        xLo = std::min(xLo, s.x[i]), xHi = std::max(xHi, s.x[i]);
        yLo = std::min(yLo, s.y[i]), yHi = std::max(yHi, s.y[i]);
      }
    }
    if (c.xRange) xLo = c.xRange->first, xHi = c.xRange->second;
    // A y range given is the range shown: a series beyond it is cut at the box (the chart's notes
    // say how far it goes).
    if (c.yRange && c.yRange->first < c.yRange->second) yLo = c.yRange->first, yHi = c.yRange->second;
    if (!(xLo < xHi)) xLo = (xLo < 1e299 ? xLo : 0) - 0.5, xHi = xLo + 1;
    std::vector<std::pair<double, std::string>> yTicks, xTicks;
    // The data area's top and height, known before the ticks: as many ticks as have room.
    top += tick * 1.5;
    const double yLabelBaseline = top;
    const double dataTop = top + 0.6 * tick;
    // Never past the cell: the figure's text gives way so that the cell holds the least data area.
    const double dataHeight = std::max(cell.bottom() - pad - tick * 3.4 - dataTop, 10.0);
    // Tick labels at least this far apart, baseline to baseline.
    const double yTickSpacing = 1.6 * tick;
    if (c.logY) {
      if (!(yLo <= yHi)) yLo = 1e-3, yHi = 1;
      int first = static_cast<int>(std::floor(std::log10(yLo) + 1e-9)), last = static_cast<int>(std::ceil(std::log10(yHi) - 1e-9));
      if (last <= first) last = first + 1;
      const int room = std::max(1, static_cast<int>(dataHeight / yTickSpacing));
      const int stride = std::max({1, (last - first + 4) / 5, (last - first + room - 1) / room});
      first = (first / stride) * stride - (first % stride < 0 ? stride : 0) * (first % stride != 0);
      yLo = std::pow(10, first), yHi = std::pow(10, last);
      for (int e = first; e <= last; e += stride) yTicks.push_back({std::pow(10, e), e == 0 ? "1" : "10" + superscript(e)});
    } else {
      if (!(yLo <= yHi)) yLo = 0, yHi = 1;
      if (yHi - yLo < 1e-9 * std::max(std::abs(yHi), 1e-12)) {
        const double half = std::max(std::abs(yHi) * 0.1, 1e-6);
        yLo -= half, yHi += half;
      }
      const double headroom = 0.05 * (yHi - yLo);
      yLo -= yLo >= 0 && yLo - headroom < 0 ? yLo : headroom;  // a range of positive values stops at 0
      yHi += headroom;
      const double fittedLo = yLo, fittedHi = yHi;
      for (int count = 5; count >= 1; --count) {
        const double step = niceStep(fittedLo, fittedHi, count);
        yLo = std::floor(fittedLo / step + 1e-9) * step, yHi = std::ceil(fittedHi / step - 1e-9) * step;
        if (dataHeight * step / (yHi - yLo) >= yTickSpacing || count == 1) {
          for (double v = yLo; v <= yHi + step * 1e-6; v += step) yTicks.push_back({v, tickText(v, step)});
          break;
        }
      }
    }
    double yTickWidth = 0;
    for (const auto& [v, s] : yTicks) yTickWidth = std::max(yTickWidth, textWidth(s, tick));
    const double dataLeft = cell.x + pad + yTickWidth + 10 * page.tu;
    // As many x ticks as leave their labels apart (a narrow chart has fewer).
    double dataWidth = 10;
    for (int count = columns == 1 ? 8 : 5; count >= 1; --count) {
      const double xStep = niceStep(xLo, xHi, count);
      std::vector<std::pair<double, std::string>> candidate;
      double widest = 0;
      for (double v = std::ceil(xLo / xStep - 1e-9) * xStep; v <= xHi + xStep * 1e-6; v += xStep) {
        candidate.push_back({v, tickText(v, xStep)});
        widest = std::max(widest, textWidth(candidate.back().second, tick));
      }
      dataWidth = std::max(cell.right() - pad - dataLeft - 0.5 * textWidth(candidate.empty() ? "" : candidate.back().second, tick), 10.0);
      xTicks = std::move(candidate);
      if (dataWidth * xStep / (xHi - xLo) >= widest + 0.8 * tick) break;
    }
    Rect data{dataLeft, dataTop, dataWidth, dataHeight};
    // The y label within its cell (cut with an ellipsis in a narrow one).
    const auto yLabel = cutLines(wrap(c.yLabel, tick, cell.right() - pad - data.x), 1, tick, cell.right() - pad - data.x, false, page.out.dropped);
    if (!yLabel.empty()) page.add(page.text(data.x, yLabelBaseline, yLabel.front(), tick, fg));
    if (firstBox) page.out.dataBox = data, firstBox = false;
    else {
      Rect& d = page.out.dataBox;
      const double r = std::max(d.right(), data.right()), b = std::max(d.bottom(), data.bottom());
      d.x = std::min(d.x, data.x), d.y = std::min(d.y, data.y), d.width = r - d.x, d.height = b - d.y;
    }

    page.out.charts.push_back({data, xLo, xHi, c.time});
    auto X = [&](double x) { return data.x + (x - xLo) / (xHi - xLo) * data.width; };
    auto Y = [&](double y) {
      const double fr = c.logY ? (std::log10(std::max(y, yLo * 1e-3)) - std::log10(yLo)) / (std::log10(yHi) - std::log10(yLo))
                               : (y - yLo) / (yHi - yLo);
      return data.y + (1 - fr) * data.height;
    };
    for (const auto& [v, s] : yTicks) {
      page.line({{{data.x, Y(v)}}, {{data.right(), Y(v)}}}, f.theme.faint, 1 * u);
      page.add(page.text(data.x - 8 * page.tu, Y(v) + 0.3 * tick, s, tick, fg, false, Anchor::Right));
    }
    for (const auto& [v, s] : xTicks) {
      page.line({{{X(v), data.y}}, {{X(v), data.bottom()}}}, f.theme.faint, 1 * u);
      page.add(page.text(X(v), data.bottom() + 1.65 * tick, s, tick, fg, false, Anchor::Centre));
    }
    page.add(page.text(data.x + data.width / 2, data.bottom() + 3.05 * tick, c.xLabel, tick, fg, false, Anchor::Centre));
    page.line({{{data.x, data.y}}, {{data.x, data.bottom()}}, {{data.right(), data.bottom()}}}, fg, 1.5 * u);

    // Key times and phases: faint lines, their names along the top where they do not collide.
    std::vector<Rect> markBoxes;
    for (const auto& m : c.marks) {
      if (m.x < xLo || m.x > xHi) continue;
      page.line({{{X(m.x), data.y}}, {{X(m.x), data.bottom()}}}, fade(fg, f.theme, 0.45), 1.5 * u, Dash::Dashed);
      if (m.text.empty()) continue;
      PageText t = page.text(X(m.x), data.y + 1.0 * tick, m.text, tick, muted, false, Anchor::Centre, true);
      if (t.box.x < data.x) t = page.text(data.x + 2 * u, t.y, m.text, tick, muted, false, Anchor::Left, true);
      if (t.box.right() > data.right()) t = page.text(data.right() - 2 * u, t.y, m.text, tick, muted, false, Anchor::Right, true);
      if (std::any_of(markBoxes.begin(), markBoxes.end(), [&](const Rect& r) { return r.overlaps(t.box, 4 * u); })) continue;
      markBoxes.push_back(t.box);
      page.add(t);
    }
    for (const auto& s : c.series) {
      std::vector<std::array<double, 2>> points;
      for (std::size_t i = 0; i < s.x.size(); ++i) {
        if (std::isfinite(s.x[i]) && std::isfinite(s.y[i])) points.push_back({X(s.x[i]), Y(s.y[i])});
      }
      if (points.size() >= 2) page.line(std::move(points), s.colour, s.width * u, s.dash, data, s.method);
    }
    if (c.cursor && *c.cursor >= xLo && *c.cursor <= xHi) {
      page.line({{{X(*c.cursor), data.y}}, {{X(*c.cursor), data.bottom()}}}, fg, 2 * u, Dash::Solid, data);
    }
  }
}

/// Cells of the page covered by drawing, for placing labels where they hide the least.
class Occupancy {
 public:
  Occupancy(const Rect& area, double cell) : area_(area), cell_(cell) {
    columns_ = std::max(1, static_cast<int>(std::ceil(area.width / cell)));
    rows_ = std::max(1, static_cast<int>(std::ceil(area.height / cell)));
    cells_.assign(static_cast<std::size_t>(columns_ * rows_), 0);
  }
  void mark(double x, double y, double radius = 0) {
    const int c0 = col(x - radius), c1 = col(x + radius), r0 = row(y - radius), r1 = row(y + radius);
    for (int r = std::max(r0, 0); r <= std::min(r1, rows_ - 1); ++r)
      for (int c = std::max(c0, 0); c <= std::min(c1, columns_ - 1); ++c) cells_[static_cast<std::size_t>(r * columns_ + c)] = 1;
  }
  /// Marks the part of the segment inside the area: the work is bounded by the area's cells,
  /// however far off the page (or how far apart) the ends are projected.
  void segment(double x0, double y0, double x1, double y1) {
    const auto clipped = clip(x0, y0, x1, y1);
    if (!clipped) return;
    const auto [a, b] = *clipped;
    const int steps = std::max(1, static_cast<int>(std::hypot(b.first - a.first, b.second - a.second) / (cell_ * 0.5)));
    for (int i = 0; i <= steps; ++i) mark(a.first + (b.first - a.first) * i / steps, a.second + (b.second - a.second) * i / steps);
  }
  int covered(const Rect& r) const {
    int n = 0;
    for (int row = std::max(this->row(r.y), 0); row <= std::min(this->row(r.bottom()), rows_ - 1); ++row)
      for (int c = std::max(col(r.x), 0); c <= std::min(col(r.right()), columns_ - 1); ++c) n += cells_[static_cast<std::size_t>(row * columns_ + c)];
    return n;
  }

 private:
  using XY = std::pair<double, double>;
  /// Liang-Barsky: the segment's part inside the area, if any (non-finite ends: none).
  std::optional<std::pair<XY, XY>> clip(double x0, double y0, double x1, double y1) const {
    if (!std::isfinite(x0) || !std::isfinite(y0) || !std::isfinite(x1) || !std::isfinite(y1)) return std::nullopt;
    const auto part = detail::clipSegment(x0, y0, x1, y1, area_.x, area_.y, area_.right(), area_.bottom());
    if (!part) return std::nullopt;
    const double dx = x1 - x0, dy = y1 - y0;
    return std::pair{XY{x0 + part->first * dx, y0 + part->first * dy}, XY{x0 + part->second * dx, y0 + part->second * dy}};
  }
  // Clamped before the conversion: a point projected far off the page stays a valid index.
  static int index(double k, int count) { return std::isnan(k) ? -1 : static_cast<int>(std::clamp(k, -1.0, double(count))); }
  int col(double x) const { return index(std::floor((x - area_.x) / cell_), columns_); }
  int row(double y) const { return index(std::floor((y - area_.y) / cell_), rows_); }
  Rect area_;
  double cell_;
  int columns_ = 1, rows_ = 1;
  std::vector<unsigned char> cells_;
};

/// The boxes already taken on the page, indexed by a grid of buckets: asking whether a box is free
/// looks only at its neighbours, so placing n labels among m glyphs is not n x m work.
class TakenBoxes {
 public:
  TakenBoxes(const Rect& area, double bucket) : area_(area), bucket_(bucket) {
    columns_ = std::clamp(static_cast<int>(std::ceil(area.width / bucket)), 1, 4096);
    rows_ = std::clamp(static_cast<int>(std::ceil(area.height / bucket)), 1, 4096);
    buckets_.resize(static_cast<std::size_t>(columns_ * rows_));
  }
  void add(const Rect& r) {
    boxes_.push_back(r);
    const Range k = range(r, 0);
    for (int row = k.r0; row <= k.r1; ++row)
      for (int c = k.c0; c <= k.c1; ++c) buckets_[static_cast<std::size_t>(row * columns_ + c)].push_back(boxes_.size() - 1);
  }
  bool overlaps(const Rect& r, double gap) const {
    const Range k = range(r, gap);
    for (int row = k.r0; row <= k.r1; ++row)
      for (int c = k.c0; c <= k.c1; ++c)
        for (std::size_t i : buckets_[static_cast<std::size_t>(row * columns_ + c)])
          if (boxes_[i].overlaps(r, gap)) return true;
    return false;
  }

 private:
  struct Range {
    int c0, c1, r0, r1;
  };
  /// The buckets a box (grown by `gap`) touches; boxes off the page fall into the border buckets.
  Range range(const Rect& r, double gap) const {
    auto index = [](double v, double origin, double size, int count) {
      const double k = std::floor((v - origin) / size);
      return std::isnan(k) ? 0 : static_cast<int>(std::clamp(k, 0.0, double(count - 1)));
    };
    return {index(r.x - gap, area_.x, bucket_, columns_), index(r.right() + gap, area_.x, bucket_, columns_),
            index(r.y - gap, area_.y, bucket_, rows_), index(r.bottom() + gap, area_.y, bucket_, rows_)};
  }
  Rect area_;
  double bucket_;
  int columns_ = 1, rows_ = 1;
  std::vector<Rect> boxes_;
  std::vector<std::vector<std::size_t>> buckets_;
};

void layout3D(Page& page, const Figure& f, const LayoutOptions& options) {
  FigureLayout& out = page.out;
  const Rect& plot = out.plot;
  const double u = page.u;
  if (options.camera) {
    out.camera = *options.camera;
  } else if (!f.framing.fit.empty()) {
    out.camera = frameCamera(f.framing.fit, f.framing, plot.width / plot.height);
  } else {
    // Everything drawn, as it is seen: a box around it would leave an oblique view's corners empty.
    std::vector<Point> points;
    for (const auto& l : f.lines) points.insert(points.end(), l.points.begin(), l.points.end());
    for (const auto& m : f.markers) points.insert(points.end(), m.centres.begin(), m.centres.end());
    for (const auto& m : f.meshes) points.insert(points.end(), m.vertices.begin(), m.vertices.end());
    for (const auto& g : f.glyphs) points.push_back(g.position);
    if (points.empty()) points = {Point::Constant(-1), Point::Constant(1)};
    out.camera = frameCamera(points, f.framing, plot.width / plot.height);
  }
  const ScreenProjection project(out.camera, plot);

  Occupancy occupied(plot, 6 * u);
  double lo[2] = {1e300, 1e300}, hi[2] = {-1e300, -1e300};
  auto extend = [&](double x, double y) {
    lo[0] = std::min(lo[0], x), lo[1] = std::min(lo[1], y), hi[0] = std::max(hi[0], x), hi[1] = std::max(hi[1], y);
  };
  for (const auto& line : f.lines) {
    for (std::size_t i = 0; i < line.points.size(); ++i) {
      const auto p = project(line.points[i]);
      extend(p.x, p.y);
      if (i > 0) {
        const auto q = project(line.points[i - 1]);
        occupied.segment(q.x, q.y, p.x, p.y);
      }
    }
  }
  for (const auto& m : f.markers) {
    for (const auto& c : m.centres) {
      const auto p = project(c);
      extend(p.x, p.y);
      occupied.mark(p.x, p.y, m.size * u / 2);
    }
  }
  // Meshes by their vertices (the bodies' boxes are small on the page): enough to keep labels off.
  for (const auto& mesh : f.meshes) {
    for (const auto& v : mesh.vertices) {
      const auto p = project(v);
      extend(p.x, p.y);
      occupied.mark(p.x, p.y, 3 * u);
    }
  }
  // Glyphs: drawn over everything, and kept clear of labels.
  TakenBoxes taken(plot, 48 * u);
  for (const auto& g : f.glyphs) {
    const auto p = project(g.position);
    const double size = g.size * u;
    // Drawn on the page over everything: only the glyphs inside the plot area.
    if (p.x - size / 2 < plot.x || p.x + size / 2 > plot.right() || p.y - size / 2 < plot.y || p.y + size / 2 > plot.bottom()) continue;
    extend(p.x, p.y);
    out.glyphs.push_back({p.x, p.y, g.shape, g.fill, g.outline, size, 1.6 * u, g.method, g.key, g.position, g.handle});
    taken.add({p.x - size / 2, p.y - size / 2, size, size});
  }
  if (lo[0] <= hi[0]) {
    const double x0 = std::max(lo[0], plot.x), y0 = std::max(lo[1], plot.y);
    out.dataBox = {x0, y0, std::max(std::min(hi[0], plot.right()) - x0, 0.0), std::max(std::min(hi[1], plot.bottom()) - y0, 0.0)};
  }

  // Labels, most important first, each at the first free place around its anchor that covers
  // the least of the drawing.
  std::vector<std::size_t> order(f.labels.size());
  std::iota(order.begin(), order.end(), 0);
  std::stable_sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) { return f.labels[a].priority > f.labels[b].priority; });
  for (const auto& t : out.texts) taken.add(t.box);
  TakenBoxes placedLabels(plot, 48 * u);
  const bool spaceNames = f.meshes.empty();
  const Rect inner{plot.x + 2 * u, plot.y + 2 * u, plot.width - 4 * u, plot.height - 4 * u};
  for (std::size_t index : order) {
    const Label& label = f.labels[index];
    const auto anchor = project(label.position);
    const double size = page.size(label.size), w = textWidth(label.text, size);
    std::vector<std::pair<double, double>> centres;  // candidate centres of the text box
    const double dx = w / 2 + 9 * page.tu, dy = 0.6 * size + 9 * page.tu;
    if (label.centred) centres.push_back({anchor.x, anchor.y});
    for (double reach : {1.0, 1.8, 2.8}) {
      for (auto [sx, sy] : {std::pair{1.0, -1.0}, {1.0, 1.0}, {-1.0, -1.0}, {-1.0, 1.0}, {0.0, -1.0}, {0.0, 1.0}, {1.0, 0.0}, {-1.0, 0.0}}) {
        centres.push_back({anchor.x + sx * (dx + (reach - 1) * 14 * page.tu), anchor.y + sy * dy * reach});
      }
    }
    double bestCost = 1e300;
    std::optional<PageText> best;
    for (std::size_t k = 0; k < centres.size(); ++k) {
      const auto [cx, cy] = centres[k];
      const PageText t = page.text(cx, cy + 0.345 * size, label.text, size, label.colour, false, Anchor::Centre, true);
      if (!t.box.inside(inner)) continue;
      if (taken.overlaps(t.box, 2 * u)) continue;
      // Two names some way apart, so that each reads as its own ("q₀" and "1" not as "q₀1"); the
      // bodies' and gimbals' figures place their labels in slots of their own.
      if (spaceNames && placedLabels.overlaps(t.box, 0.5 * size)) continue;
      // Nearer places first; a place over the drawing only when the nearer ones are taken.
      const double ring = label.centred ? double(k + 7) / 8 : double(k / 8);
      const double cost = occupied.covered(t.box) * 1.0 + 12 * ring + 0.5 * double(k % 8);
      if (cost < bestCost) bestCost = cost, best = t;
    }
    if (!best) {
      // Only labels of things in sight count as lost.
      if (anchor.x >= plot.x && anchor.x <= plot.right() && anchor.y >= plot.y && anchor.y <= plot.bottom()) out.dropped.push_back(label.text);
      continue;
    }
    taken.add(best->box);
    placedLabels.add(best->box);
    out.texts.push_back(*best);
    // Labels belong to the drawing they name.
    Rect& d = out.dataBox;
    const double r = std::max(d.right(), best->box.right()), b = std::max(d.bottom(), best->box.bottom());
    d.x = std::min(d.x, best->box.x), d.y = std::min(d.y, best->box.y), d.width = r - d.x, d.height = b - d.y;
  }
}

}  // namespace

ScreenProjection::ScreenProjection(const CameraSpec& camera, const Rect& plot)
    : focal_(camera.focalPoint), plot_(plot), pixelsPerUnit_(plot.height / (2 * camera.halfHeight)) {
  toViewer_ = camera.direction.normalized();
  right_ = camera.viewUp.cross(toViewer_).normalized();
  up_ = toViewer_.cross(right_);
}

ScreenProjection::Projected ScreenProjection::operator()(const Point& p) const {
  const Point d = p - focal_;
  return {plot_.x + plot_.width / 2 + d.dot(right_) * pixelsPerUnit_, plot_.y + plot_.height / 2 - d.dot(up_) * pixelsPerUnit_,
          -d.dot(toViewer_)};
}

FigureLayout layoutFigure(const Figure& f, int width, int height, const LayoutOptions& options) {
  Page page;
  page.out.width = width, page.out.height = height;
  const double W = width, H = height;
  page.u = std::min(H, 0.75 * W) / 900;
  // A page's text is a share of its height (a slide read from the back of the room); a view in
  // the window has the window's text size, at any size of the view.
  page.tu = options.textPixels ? *options.textPixels / kBodySize : page.u;
  page.minText = options.textPixels ? options.minTextPixels : std::max(options.minTextPixels, kMinTextShare * H * 1.001);
  page.windowText = options.textPixels.has_value();
  page.out.unit = page.u;
  page.out.textUnit = page.tu;
  page.theme = &f.theme;
  const double u = page.u, margin = 18 * page.tu;
  page.margin = margin;
  const Rgb& fg = f.theme.foreground;
  const Rgb muted = fade(fg, f.theme, 0.3);

  // The text measured first: in a small view it gives way to the picture before it is placed.
  const double titleSize = options.textPixels ? std::max(kTitleOverBody * *options.textPixels, page.minText) : page.size(kTitleSize);
  const double bodySize = page.size(kBodySize), textWidthLeft = W - 2 * margin;
  std::vector<std::string> titleLines = f.title.empty() ? std::vector<std::string>{} : wrap(f.title, titleSize, textWidthLeft, true);
  std::vector<std::string> noteLines;
  for (const auto& note : f.notes) {
    for (auto& line : wrap(note, bodySize, textWidthLeft)) noteLines.push_back(std::move(line));
  }
  // The notes take at most a quarter of the page: past that the drawing would have no room.
  // What does not fit is cut with an ellipsis and counted as dropped.
  const auto notesBudget = static_cast<std::size_t>(std::max(1.0, std::floor(kMaxNotesShare * H / (bodySize * 1.3))));
  noteLines = cutLines(std::move(noteLines), notesBudget, bodySize, textWidthLeft, false, page.out.dropped);
  std::vector<std::string> captionLines = wrap(f.caption, bodySize, textWidthLeft);
  // The legend's entries; those that key nothing drawn (notes such as "lerp = nlerp (same
  // points)") may give way in a small view.
  std::vector<LegendEntry> legend = f.legend;
  const bool anyLegend = !f.legend.empty();
  LegendBlock column = anyLegend ? legendColumn(page, f, legend, 0, 0, false) : LegendBlock{};
  double legendRowsHeight = anyLegend ? legendRows(page, f, legend, margin, W - margin, 0, false) : 0;

  auto topOf = [&](std::size_t titleCount, std::size_t noteCount) {
    double t = margin;
    if (titleCount > 0) t += titleSize * (0.8 + 1.25 * double(titleCount - 1)) + 0.35 * titleSize;
    else if (!f.title.empty()) t += 0.35 * titleSize;
    return t + bodySize * 1.3 * double(noteCount) + 0.6 * margin;
  };
  auto captionBottom = [&](std::size_t captionCount) {
    return captionCount > 0 ? H - margin - bodySize * 1.3 * double(captionCount) - 0.4 * margin : H - margin;
  };
  // The legend beside the plot when that leaves the plot most of the page, else below it; beside
  // only when the column fits the plot's height too (36 methods do not).
  auto besideFits = [&](double besideShare, std::size_t titleCount, std::size_t noteCount, std::size_t captionCount) {
    return !legend.empty() && f.charts.empty() && !f.legendBelow && column.width <= besideShare * W &&
           column.height <= captionBottom(captionCount) - topOf(titleCount, noteCount);
  };
  double besideShare = 0.3;
  auto plotHeight = [&](std::size_t titleCount, std::size_t noteCount, std::size_t captionCount) {
    const bool beside = besideFits(besideShare, titleCount, noteCount, captionCount);
    return captionBottom(captionCount) - (!legend.empty() && !beside ? legendRowsHeight + 0.5 * margin : 0) - topOf(titleCount, noteCount);
  };
  std::size_t titleCount = titleLines.size(), noteCount = noteLines.size(), captionCount = captionLines.size();
  // Figures of bodies and gimbals (meshes) size their cells and text to the page themselves.
  if (options.textPixels && f.meshes.empty()) {
    // A view in the window: its text, at the window's size however small the view, gives way to
    // the picture. The legend goes beside a picture on a wide view, where that leaves the
    // picture larger; then the caption, the notes and the title are shortened, each cut with an
    // ellipsis, until the picture has its share of the view.
    const double tick = page.size(kTickSize);
    const int chartRows = f.charts.empty() ? 0 : static_cast<int>((f.charts.size() + 1) / (f.charts.size() == 1 ? 1 : 2));
    // Charts: each row of the grid its frame and a line of title at the least, and the grid
    // somewhat less of the view than a picture (the charts' own text is cut to their cells).
    const double least = f.charts.empty() ? kLeastPlotShare * H
                                          : std::max(kLeastChartsShare * H, chartRows * (chartFrameHeight(tick, 14 * page.tu) + bodySize * 1.2));
    auto squareSide = [&](double share) {
      besideShare = share;
      const double plotH = plotHeight(titleCount, noteCount, captionCount);
      const double plotW = W - 2 * margin - (besideFits(share, titleCount, noteCount, captionCount) ? column.width + margin : 0);
      return std::min(plotW, plotH);
    };
    if (W >= 1.2 * H && squareSide(0.45) <= squareSide(0.3)) besideShare = 0.3;
    else if (W >= 1.2 * H) besideShare = 0.45;
    // The legend's notes (entries that key nothing drawn) give way before the last line of notes.
    auto dropLegendNotes = [&] {
      const auto notes = std::remove_if(legend.begin(), legend.end(), [](const LegendEntry& e) { return e.opacity == 0 && !e.shape; });
      for (auto e = notes; e != legend.end(); ++e) page.out.dropped.push_back(e->text);
      legend.erase(notes, legend.end());
      column = legendColumn(page, f, legend, 0, 0, false);
      legendRowsHeight = legend.empty() ? 0 : legendRows(page, f, legend, margin, W - margin, 0, false);
    };
    const std::pair<std::size_t*, std::size_t> steps[] = {{&captionCount, 2}, {&noteCount, 1}, {&captionCount, 1}, {nullptr, 0},
                                                          {&noteCount, 0},    {&titleCount, 1}, {&titleCount, 0},   {&captionCount, 0}};
    for (const auto& [count, to] : steps) {
      if (plotHeight(titleCount, noteCount, captionCount) >= least) break;
      if (count == &captionCount && options.keepCaption) continue;
      if (count) *count = std::min(*count, to);
      else dropLegendNotes();
    }
  }
  titleLines = cutLines(std::move(titleLines), titleCount, titleSize, textWidthLeft, true, page.out.dropped);
  noteLines = cutLines(std::move(noteLines), noteCount, bodySize, textWidthLeft, false, page.out.dropped);
  captionLines = cutLines(std::move(captionLines), captionCount, bodySize, textWidthLeft, false, page.out.dropped);

  double top = margin;
  for (const auto& line : titleLines) {
    top += titleSize * (top == margin ? 0.8 : 1.25);
    page.add(page.text(margin, top, line, titleSize, fg, true));
  }
  if (!f.title.empty()) top += 0.35 * titleSize;
  for (const auto& line : noteLines) {
    top += bodySize * 1.3;
    page.add(page.text(margin, top, line, bodySize, muted));
  }
  top += 0.6 * margin;

  double bottom = H - margin;
  if (!captionLines.empty()) {
    double y = bottom - 0.24 * bodySize - bodySize * 1.3 * double(captionLines.size() - 1);
    for (const auto& line : captionLines) {
      page.add(page.text(margin, y, line, bodySize, fg));
      y += bodySize * 1.3;
    }
    bottom -= bodySize * 1.3 * double(captionLines.size()) + 0.4 * margin;
  }

  double right = W - margin;
  if (anyLegend || f.colourBar) {
    const bool besides = besideFits(besideShare, titleLines.size(), noteLines.size(), captionLines.size());
    if (besides || f.colourBar) {
      double columnWidth = besides ? column.width : 0;
      const double x0 = W - margin - std::max(columnWidth, f.colourBar ? 190 * u : 0.0);
      double y = top;
      if (besides) {
        legendColumn(page, f, legend, x0, top, true);
        y += column.height + 24 * page.tu;
      }
      if (f.colourBar) columnWidth = std::max(columnWidth, colourBar(page, f, x0, y, bottom - y, W - margin - x0));
      right = x0 - margin;
    }
    if (!besides && !legend.empty()) {
      const double h = legendRows(page, f, legend, margin, W - margin, bottom, true);
      bottom -= h + 0.5 * margin;
    }
  }
  page.out.plot = Rect{margin, top, std::max(right - margin, 10.0), std::max(bottom - top, 10.0)};
  if (!f.charts.empty()) layoutCharts(page, f);
  else layout3D(page, f, options);
  return page.out;
}

std::vector<std::string> layoutProblems(const Figure& figure, const FigureLayout& layout) {
  std::vector<std::string> problems;
  const Rect page{0, 0, double(layout.width), double(layout.height)};
  const auto& texts = layout.texts;
  for (std::size_t i = 0; i < texts.size(); ++i) {
    if (!texts[i].box.inside(page)) problems.push_back("'" + texts[i].text + "' crosses the edge of the page");
    if (texts[i].size < kMinTextShare * layout.height) {
      problems.push_back("'" + texts[i].text + "' is " + std::to_string(texts[i].size) + " px, under 1.8 % of the page height");
    }
    for (std::size_t j = i + 1; j < texts.size(); ++j) {
      // Boxes touching by under a pixel are neighbours, not overlaps.
      Rect a = texts[i].box, b = texts[j].box;
      a.x += 0.5, a.y += 0.5, a.width -= 1, a.height -= 1;
      if (a.overlaps(b)) problems.push_back("'" + texts[i].text + "' overlaps '" + texts[j].text + "'");
    }
  }
  const Rect& plot = layout.plot;
  const Rect& data = layout.dataBox;
  const double fill = std::max(data.width / plot.width, data.height / plot.height);
  if (fill < 0.6) problems.push_back("the data fill " + std::to_string(int(fill * 100)) + " % of the plot area (under 60 %)");

  // Which method is seen where, drawing in the backends' order (later over earlier), on a grid
  // of half the page's resolution.
  if (!figure.methods.empty()) {
    const double cell = 2;
    const int columns = std::max(1, int(layout.width / cell)), rows = std::max(1, int(layout.height / cell));
    std::vector<int> owner(static_cast<std::size_t>(columns * rows), -1);
    std::vector<long> drawn(figure.methods.size(), 0);
    auto stamp = [&](double x, double y, double radius, int method) {
      const int c0 = int((x - radius) / cell), c1 = int((x + radius) / cell), r0 = int((y - radius) / cell), r1 = int((y + radius) / cell);
      for (int r = std::max(r0, 0); r <= std::min(r1, rows - 1); ++r)
        for (int c = std::max(c0, 0); c <= std::min(c1, columns - 1); ++c) {
          int& o = owner[static_cast<std::size_t>(r * columns + c)];
          if (method >= 0 && o != method) ++drawn[static_cast<std::size_t>(method)];
          o = method;
        }
    };
    const ScreenProjection project(layout.camera, layout.plot);
    auto strokes = [&](const std::vector<std::array<double, 2>>& pts, double width, int method) {
      for (std::size_t i = 1; i < pts.size(); ++i) {
        const double len = std::hypot(pts[i][0] - pts[i - 1][0], pts[i][1] - pts[i - 1][1]);
        const int steps = std::max(1, int(len / cell));
        for (int s = 0; s <= steps; ++s) {
          const double f = double(s) / steps;
          stamp(pts[i - 1][0] + (pts[i][0] - pts[i - 1][0]) * f, pts[i - 1][1] + (pts[i][1] - pts[i - 1][1]) * f, width / 2, method);
        }
      }
    };
    for (const auto& line : figure.lines) {
      std::vector<std::array<double, 2>> pts;
      for (const auto& p : line.points) {
        const auto q = project(p);
        pts.push_back({q.x, q.y});
      }
      strokes(pts, line.width * layout.unit, line.method);
    }
    for (const auto& line : layout.lines) {
      if (line.method >= 0) strokes(line.points, line.width, line.method);
    }
    for (const auto& g : layout.glyphs) stamp(g.x, g.y, g.size / 2, g.method);
    std::vector<long> seen(figure.methods.size(), 0);
    for (int o : owner) {
      if (o >= 0) ++seen[static_cast<std::size_t>(o)];
    }
    for (std::size_t m = 0; m < figure.methods.size(); ++m) {
      if (drawn[m] > 0 && seen[m] * 50 < drawn[m]) {
        problems.push_back(figure.methods[m] + " is hidden: " + std::to_string(seen[m]) + " of its " + std::to_string(drawn[m]) +
                           " cells are visible");
      }
    }
  }
  return problems;
}

}  // namespace quatviz::viz
