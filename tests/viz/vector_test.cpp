// Vector figures: every view of every lesson scene comes out as paths and text, never an
// embedded raster. The SVG is read as XML (libxml2), the PDF back through poppler (pdftotext for
// its words and where they are, pdftocairo for what it paints), and both are held to the figure
// and its layout: each text where the layout put it, an element per line, glyph and rectangle of
// the 2D layer, the figure's kinds of 3D items, each method's line in its colour.
#include <gmock/gmock.h>

#include <unistd.h>

#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <map>
#include <numeric>
#include <optional>
#include <regex>
#include <set>
#include <sstream>

#include <libxml/parser.h>
#include <libxml/tree.h>

#include "../../viz/src/vector_export.hpp"
#include "lessons.hpp"
#include "quatviz/viz/layout.hpp"
#include "quatviz/viz/plots.hpp"
#include "quatviz/viz/views.hpp"

namespace quatviz::viz {
namespace {

/// A figure written as SVG or PDF into a string.
std::string vectorFigure(const Figure& figure, FigureFormat format, int width, int height) {
  std::ostringstream out;
  detail::writeVectorFigure(figure, format, width, height, out);
  return out.str();
}

/// A scratch directory of this process's own, removed with the object.
struct ScratchDir {
  std::filesystem::path path = std::filesystem::temp_directory_path() / ("quatviz-vector-" + std::to_string(::getpid()));
  ScratchDir() { std::filesystem::create_directories(path); }
  ~ScratchDir() { std::filesystem::remove_all(path); }
};

std::string readFile(const std::filesystem::path& path) {
  std::ifstream in(path, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), {}};
}

// --- SVG as XML (libxml2) ---------------------------------------------------------------------

using XmlDocument = std::unique_ptr<xmlDoc, decltype(&xmlFreeDoc)>;

/// The document, or null when it is not well-formed XML.
XmlDocument parseXml(const std::string& text) {
  return {xmlReadMemory(text.data(), static_cast<int>(text.size()), "figure.svg", "UTF-8", XML_PARSE_NONET | XML_PARSE_NOERROR | XML_PARSE_NOWARNING),
          xmlFreeDoc};
}

std::string name(const xmlNode* node) { return reinterpret_cast<const char*>(node->name); }

std::optional<std::string> attribute(const xmlNode* node, const char* key) {
  xmlChar* value = xmlGetProp(node, reinterpret_cast<const xmlChar*>(key));
  if (!value) return std::nullopt;
  std::string out(reinterpret_cast<const char*>(value));
  xmlFree(value);
  return out;
}

double number(const xmlNode* node, const char* key) {
  const auto value = attribute(node, key);
  return value ? std::stod(*value) : std::nan("");
}

std::string content(const xmlNode* node) {
  xmlChar* value = xmlNodeGetContent(node);
  std::string out(reinterpret_cast<const char*>(value));
  xmlFree(value);
  return out;
}

std::vector<const xmlNode*> elements(const xmlNode* parent) {
  std::vector<const xmlNode*> out;
  for (const xmlNode* c = parent->children; c; c = c->next) {
    if (c->type == XML_ELEMENT_NODE) out.push_back(c);
  }
  return out;
}

/// "rgb(R%,G%,B%)" (cairo's) or "#rrggbb" (ours); nullopt for "none" or a gradient.
std::optional<Rgb> colourOf(const std::string& paint) {
  std::smatch m;
  static const std::regex percent(R"(rgb\(([0-9.]+)%,([0-9.]+)%,([0-9.]+)%\))");
  if (std::regex_match(paint, m, percent)) return Rgb{std::stod(m[1]) / 100, std::stod(m[2]) / 100, std::stod(m[3]) / 100};
  if (paint.size() == 7 && paint[0] == '#') {
    const auto channel = [&](int i) { return std::stoi(paint.substr(1 + 2 * i, 2), nullptr, 16) / 255.0; };
    return Rgb{channel(0), channel(1), channel(2)};
  }
  return std::nullopt;
}

/// A colour as the page holds it: 8 bits a channel.
std::array<int, 3> bytes(const Rgb& c) {
  auto q = [](double v) { return int(std::lround(std::clamp(v, 0.0, 1.0) * 255)); };
  return {q(c.r), q(c.g), q(c.b)};
}

/// A painted element: a path, circle or rect, what it fills and strokes with.
struct Shape {
  std::string element;
  std::string fill = "black", stroke = "none";  // SVG's defaults
  double x = 0, y = 0, r = 0;                    // a circle's
  bool filled() const { return fill != "none"; }
  bool stroked() const { return stroke != "none"; }
};

Shape shapeOf(const xmlNode* node) {
  Shape s{name(node)};
  if (auto v = attribute(node, "fill")) s.fill = *v;
  if (auto v = attribute(node, "stroke")) s.stroke = *v;
  if (auto style = attribute(node, "style")) {
    std::stringstream in(*style);
    for (std::string item; std::getline(in, item, ';');) {
      const auto colon = item.find(':');
      if (colon == std::string::npos) continue;
      std::string key = item.substr(0, colon), value = item.substr(colon + 1);
      key.erase(0, key.find_first_not_of(' '));
      if (key == "fill") s.fill = value;
      if (key == "stroke") s.stroke = value;
    }
  }
  if (s.element == "circle") s.x = number(node, "cx"), s.y = number(node, "cy"), s.r = number(node, "r");
  return s;
}

/// A <text> element: its characters, baseline start and size.
struct TextElement {
  std::string text;
  double x = 0, y = 0, size = 0;
};

/// What an SVG page draws, in drawing order: painted shapes, glyphs (cairo's <use> of a glyph
/// symbol) and texts; definitions (gradients, clip paths, glyph outlines) left out.
struct Drawn {
  std::vector<Shape> shapes;
  std::vector<TextElement> texts;
  std::size_t radialGradients = 0;
  /// The glyph symbols each <use> draws, and which symbols have ink (a space's has none).
  std::vector<std::string> glyphUses;
  std::map<std::string, bool> inked;

  /// The glyphs drawn with ink: every character but the spaces.
  std::size_t inkedGlyphs() const {
    return std::size_t(std::count_if(glyphUses.begin(), glyphUses.end(), [&](const std::string& id) { return inked.count(id) && inked.at(id); }));
  }

  void add(const xmlNode* node) {
    const std::string n = name(node);
    if (n == "radialGradient") ++radialGradients;
    if (n == "defs" || n == "clipPath" || n == "symbol" || n == "mask" || n == "pattern") {
      for (const xmlNode* c : elements(node)) countGradients(c);
      return;
    }
    if (n == "path" || n == "circle" || n == "rect") shapes.push_back(shapeOf(node));
    if (n == "use") glyphUses.push_back(attribute(node, "href").value_or("#").substr(1));
    if (n == "text") {
      texts.push_back({content(node), number(node, "x"), number(node, "y"), number(node, "font-size")});
      return;
    }
    for (const xmlNode* c : elements(node)) add(c);
  }
  void countGradients(const xmlNode* node) {
    if (name(node) == "radialGradient") ++radialGradients;
    if (name(node) == "symbol") {
      bool ink = false;
      for (const xmlNode* c : elements(node)) ink = ink || attribute(c, "d").value_or("").find_first_not_of(' ') != std::string::npos;
      inked[attribute(node, "id").value_or("")] = ink;
    }
    for (const xmlNode* c : elements(node)) countGradients(c);
  }

  std::vector<Shape> where(bool filled, bool stroked) const {
    std::vector<Shape> out;
    std::copy_if(shapes.begin(), shapes.end(), std::back_inserter(out), [&](const Shape& s) {
      return s.filled() == filled && s.stroked() == stroked && s.element != "rect";
    });
    return out;
  }
  std::size_t count(bool filled, bool stroked) const { return where(filled, stroked).size(); }
};

/// Our SVG in its parts: the 3D content (the group clipped to the plot), the 2D layer cairo
/// painted (everything else but the background and the texts) and the <text> elements.
struct SvgPage {
  std::string viewBox;
  Drawn content3d, layer2d, texts;
};

SvgPage readSvg(const std::string& svg) {
  SvgPage page;
  const XmlDocument doc = parseXml(svg);
  if (!doc) {
    ADD_FAILURE() << "the SVG is not well-formed XML";
    return page;
  }
  const xmlNode* root = xmlDocGetRootElement(doc.get());
  EXPECT_EQ(name(root), "svg");
  page.viewBox = attribute(root, "viewBox").value_or("");
  const auto children = elements(root);
  for (std::size_t i = 0; i < children.size(); ++i) {
    const xmlNode* c = children[i];
    if (i == 0) {
      EXPECT_EQ(name(c), "rect") << "the background comes first";
      continue;
    }
    if (i == 1 && name(c) == "defs") page.content3d.countGradients(c);  // the plot's clip and the balls' gradients
    else if (attribute(c, "clip-path") == "url(#qv-plot)") page.content3d.add(c);
    else if (attribute(c, "font-family")) page.texts.add(c);
    else page.layer2d.add(c);
  }
  return page;
}

/// The words of `text`, split at spaces and no-break spaces, as pdftotext splits them.
std::vector<std::string> wordsOf(std::string text) {
  for (std::size_t at = text.find("\u00a0"); at != std::string::npos; at = text.find("\u00a0", at)) text.replace(at, 2, " ");
  std::vector<std::string> out;
  std::istringstream in(text);
  for (std::string w; in >> w;) out.push_back(w);
  return out;
}

std::size_t codepoints(const std::string& utf8) {
  return std::size_t(std::count_if(utf8.begin(), utf8.end(), [](char c) { return (static_cast<unsigned char>(c) & 0xC0) != 0x80; }));
}

/// Checks the SVG of `figure` against the figure and its layout; returns the SVG's parts.
SvgPage checkSvg(const Figure& figure, int width, int height, const std::string& where) {
  const std::string svg = vectorFigure(figure, FigureFormat::Svg, width, height);
  EXPECT_THAT(svg, ::testing::Not(::testing::HasSubstr("<image"))) << where;
  const SvgPage page = readSvg(svg);
  EXPECT_EQ(page.viewBox, "0 0 " + std::to_string(width) + " " + std::to_string(height)) << where;
  const FigureLayout layout = layoutFigure(figure, width, height);

  // Every text of the layout as a <text> element, in order, with its words, at its place and size.
  EXPECT_EQ(page.texts.texts.size(), layout.texts.size()) << where;
  for (std::size_t i = 0; i < std::min(page.texts.texts.size(), layout.texts.size()); ++i) {
    const TextElement& e = page.texts.texts[i];
    const PageText& t = layout.texts[i];
    EXPECT_EQ(e.text, t.text) << where << ": text " << i;
    EXPECT_NEAR(e.x, t.box.x, 0.006) << where << ": '" << t.text << "'";
    EXPECT_NEAR(e.y, t.y, 0.006) << where << ": '" << t.text << "'";
    EXPECT_NEAR(e.size, t.size, 0.006) << where << ": '" << t.text << "'";
  }

  // The 2D layer: a stroke per line of the layout, a filled and outlined path per glyph, a fill
  // per rectangle and per backed text, in the layout's colours and order.
  const auto strokes = page.layer2d.where(false, true), glyphs = page.layer2d.where(true, true), fills = page.layer2d.where(true, false);
  std::vector<const PageLine*> lines;
  for (const auto& l : layout.lines) {
    if (l.points.size() >= 2 && l.opacity > 0) lines.push_back(&l);  // cairo draws nothing of an invisible line
  }
  const auto backed = std::count_if(layout.texts.begin(), layout.texts.end(), [](const PageText& t) { return t.backed; });
  EXPECT_EQ(strokes.size(), lines.size()) << where << ": strokes of the 2D layer" << [&] {
    std::ostringstream o;
    for (const auto* l : lines) o << "\n  " << l->points.size() << " points, width " << l->width << ", opacity " << l->opacity << (l->clip ? ", clipped" : "") << " from (" << l->points[0][0] << ", " << l->points[0][1] << ") to (" << l->points.back()[0] << ", " << l->points.back()[1] << ")";
    return o.str();
  }();
  EXPECT_EQ(glyphs.size(), layout.glyphs.size()) << where << ": glyphs of the 2D layer";
  EXPECT_EQ(fills.size(), layout.rects.size() + std::size_t(backed)) << where << ": fills of the 2D layer";
  for (std::size_t i = 0; i < std::min(strokes.size(), lines.size()); ++i) {
    EXPECT_EQ(bytes(colourOf(strokes[i].stroke).value_or(Rgb{-1, -1, -1})), bytes(lines[i]->colour)) << where << ": line " << i;
  }
  for (std::size_t i = 0; i < std::min(glyphs.size(), layout.glyphs.size()); ++i) {
    EXPECT_EQ(bytes(colourOf(glyphs[i].fill).value_or(Rgb{-1, -1, -1})), bytes(layout.glyphs[i].fill)) << where << ": glyph " << i;
    EXPECT_EQ(bytes(colourOf(glyphs[i].stroke).value_or(Rgb{-1, -1, -1})), bytes(layout.glyphs[i].outline)) << where << ": glyph " << i;
  }
  for (std::size_t i = 0; i < std::min(fills.size(), layout.rects.size()); ++i) {
    if (layout.rects[i].gradient) continue;
    EXPECT_EQ(bytes(colourOf(fills[i].fill).value_or(Rgb{-1, -1, -1})), bytes(layout.rects[i].colour)) << where << ": rectangle " << i;
  }
  EXPECT_EQ(page.layer2d.texts.size() + page.layer2d.glyphUses.size(), 0u) << where << ": the texts are <text> elements, not outlines";

  // The 3D content: strokes, faces (filled and outlined by the hairline) and balls (circles), no
  // more than the figure holds, and each kind the figure holds shown.
  const std::size_t markers = std::accumulate(figure.markers.begin(), figure.markers.end(), std::size_t(0),
                                              [](std::size_t n, const Markers& m) { return n + m.centres.size(); });
  const std::size_t triangles = std::accumulate(figure.meshes.begin(), figure.meshes.end(), std::size_t(0),
                                                [](std::size_t n, const Mesh& m) { return n + m.triangles.size(); });
  const Drawn& d3 = page.content3d;
  const std::size_t balls = std::size_t(std::count_if(d3.shapes.begin(), d3.shapes.end(), [](const Shape& s) { return s.element == "circle"; }));
  EXPECT_EQ(d3.shapes.size(), d3.count(false, true) + d3.count(true, true) + balls) << where << ": only strokes, faces and balls";
  EXPECT_LE(balls, markers) << where;
  EXPECT_EQ(balls > 0, markers > 0) << where << ": balls";
  EXPECT_LE(d3.count(true, true), triangles) << where;
  EXPECT_EQ(d3.count(true, true) > 0, triangles > 0) << where << ": faces";
  EXPECT_EQ(d3.radialGradients > 0, balls > 0) << where;
  // Each method's line in its colour.
  std::set<std::array<int, 3>> strokeColours;
  for (const auto& s : d3.where(false, true)) strokeColours.insert(bytes(colourOf(s.stroke).value_or(Rgb{-1, -1, -1})));
  for (const auto& line : figure.lines) {
    if (line.method < 0 || line.points.size() < 2 || line.opacity <= 0) continue;
    EXPECT_TRUE(strokeColours.count(bytes(line.colour))) << where << ": no path for " << figure.methods.at(std::size_t(line.method));
  }
  return page;
}

/// The PDF as poppler reads it back, drawn into an SVG by pdftocairo.
Drawn pdfDrawn(const std::string& pdf) {
  ScratchDir dir;
  { std::ofstream(dir.path / "figure.pdf", std::ios::binary) << pdf; }
  const std::string command = std::string(QUATVIZ_PDFTOCAIRO) + " -svg '" + (dir.path / "figure.pdf").string() + "' '" + (dir.path / "page.svg").string() + "'";
  EXPECT_EQ(std::system(command.c_str()), 0) << command;
  Drawn drawn;
  const XmlDocument doc = parseXml(readFile(dir.path / "page.svg"));
  if (!doc) {
    ADD_FAILURE() << "pdftocairo wrote no SVG";
    return drawn;
  }
  for (const xmlNode* c : elements(xmlDocGetRootElement(doc.get()))) drawn.add(c);
  return drawn;
}

std::multiset<std::array<int, 3>> strokeColours(const std::vector<Shape>& shapes) {
  std::multiset<std::array<int, 3>> out;
  for (const auto& s : shapes) out.insert(bytes(colourOf(s.stroke).value_or(Rgb{-1, -1, -1})));
  return out;
}

/// Whether the colours are the same but for one step of 8 bits a channel (the PDF's colours come
/// back through poppler's 16 bits), as a multiset: the colours of `a` not matched in `b`.
std::vector<std::array<int, 3>> unmatchedColours(const std::multiset<std::array<int, 3>>& a, std::multiset<std::array<int, 3>> b) {
  std::vector<std::array<int, 3>> unmatched;
  for (const auto& c : a) {
    const auto near = std::find_if(b.begin(), b.end(), [&](const std::array<int, 3>& d) {
      return std::abs(c[0] - d[0]) <= 1 && std::abs(c[1] - d[1]) <= 1 && std::abs(c[2] - d[2]) <= 1;
    });
    if (near == b.end()) unmatched.push_back(c);
    else b.erase(near);
  }
  return unmatched;
}

/// Checks that the PDF of `figure` draws what its SVG `page` draws: as many strokes in the same
/// colours, faces, balls (a radial gradient each), other fills, and a glyph per character of
/// the layout's texts.
void checkPdf(const Figure& figure, int width, int height, const SvgPage& page, const std::string& where) {
  const std::string pdf = vectorFigure(figure, FigureFormat::Pdf, width, height);
  EXPECT_THAT(pdf, ::testing::StartsWith("%PDF-")) << where;
  EXPECT_THAT(pdf, ::testing::Not(::testing::HasSubstr("/Subtype /Image"))) << where;
  const Drawn drawn = pdfDrawn(pdf);
  const FigureLayout layout = layoutFigure(figure, width, height);
  const std::size_t balls = std::size_t(std::count_if(page.content3d.shapes.begin(), page.content3d.shapes.end(), [](const Shape& s) { return s.element == "circle"; }));

  auto strokes = page.content3d.where(false, true);
  const auto strokes2d = page.layer2d.where(false, true);
  strokes.insert(strokes.end(), strokes2d.begin(), strokes2d.end());
  EXPECT_EQ(drawn.count(false, true), strokes.size()) << where << ": strokes";
  EXPECT_THAT(unmatchedColours(strokeColours(drawn.where(false, true)), strokeColours(strokes)), ::testing::IsEmpty())
      << where << ": strokes of the PDF in colours the SVG does not stroke with";
  EXPECT_EQ(drawn.count(true, true), page.content3d.count(true, true) + page.layer2d.count(true, true)) << where << ": faces and glyphs";
  EXPECT_EQ(drawn.count(true, false), page.layer2d.count(true, false) + balls) << where << ": fills and balls";
  EXPECT_EQ(drawn.radialGradients, balls) << where << ": balls";
  // A glyph with ink per character of the layout's texts but the spaces; which texts they are,
  // pdfWords says.
  std::size_t characters = 0;
  for (const auto& t : layout.texts) {
    for (const auto& w : wordsOf(t.text)) characters += codepoints(w);
  }
  EXPECT_EQ(drawn.inkedGlyphs(), characters) << where << ": glyphs of the texts";
}

using test::lessons;

TEST(VectorFigure, SvgAndPdfOfEveryViewDrawWhatTheFigureAndItsLayoutHold) {
  constexpr int width = 1200, height = 900;
  for (const auto& file : lessons()) {
    const Scene scene = loadScene(file);
    const SampledScene sampled(scene);
    for (ViewKind view : scene.views) {
      const Figure figure = buildFigure(sampled, view, ViewOptions::of(scene, double(width) / height));
      const std::string where = file.stem().string() + " " + viewName(view);
      const SvgPage page = checkSvg(figure, width, height, where);
      checkPdf(figure, width, height, page, where);
    }
  }
}

/// A figure whose every item shows, apart from the others: three lines at three depths, four
/// balls and four faces, each in a colour of its own, seen face-on.
Figure knownFigure() {
  Figure f;
  f.title = "Known items";
  f.framing.direction = Point::UnitZ();
  f.framing.viewUp = Point::UnitY();
  const std::array<Rgb, 4> colours = {Rgb{0.8, 0.1, 0.1}, Rgb{0.1, 0.6, 0.1}, Rgb{0.1, 0.2, 0.8}, Rgb{0.6, 0.2, 0.6}};
  for (int i = 0; i < 3; ++i) {
    Polyline line;
    for (int k = 0; k <= 20; ++k) line.points.emplace_back(-1 + 0.1 * k, 0.6 + 0.2 * i, 0.1 * i);
    line.colour = colours[std::size_t(i)];
    line.method = i;
    f.lines.push_back(line);
    f.methods.push_back("line " + std::to_string(i));
  }
  Markers balls;
  for (int i = 0; i < 4; ++i) {
    balls.centres.emplace_back(-0.9 + 0.6 * i, 0.2, 0);
    balls.colours.push_back(colours[std::size_t(i)]);
  }
  f.markers.push_back(balls);
  Mesh faces;
  for (int i = 0; i < 4; ++i) {
    const int v = int(faces.vertices.size());
    faces.vertices.emplace_back(-0.95 + 0.6 * i, -0.9, 0);
    faces.vertices.emplace_back(-0.65 + 0.6 * i, -0.9, 0);
    faces.vertices.emplace_back(-0.8 + 0.6 * i, -0.5, 0);
    faces.triangles.push_back({v, v + 1, v + 2});
    faces.triangleColours.push_back(colours[std::size_t(i)]);
  }
  f.meshes.push_back(faces);
  return f;
}

TEST(VectorFigure, AFigureOfKnownItemsIsOneElementAnItem) {
  constexpr int width = 800, height = 600;
  const Figure figure = knownFigure();
  const SvgPage page = checkSvg(figure, width, height, "known items");
  const Drawn& d3 = page.content3d;
  // Each line one stroke in its colour, each ball a circle where its centre falls, each face a path.
  const auto strokes = d3.where(false, true);
  ASSERT_EQ(strokes.size(), 3u);
  for (std::size_t i = 0; i < 3; ++i) EXPECT_EQ(strokeColours(strokes).count(bytes(figure.lines[i].colour)), 1u) << "line " << i;
  EXPECT_EQ(d3.count(true, true), 4u);
  const FigureLayout layout = layoutFigure(figure, width, height);
  const ScreenProjection project(layout.camera, layout.plot);
  std::vector<Shape> circles;
  std::copy_if(d3.shapes.begin(), d3.shapes.end(), std::back_inserter(circles), [](const Shape& s) { return s.element == "circle"; });
  ASSERT_EQ(circles.size(), 4u);
  for (std::size_t i = 0; i < 4; ++i) {
    const auto p = project(figure.markers[0].centres[i]);
    EXPECT_TRUE(std::any_of(circles.begin(), circles.end(), [&](const Shape& c) { return std::hypot(c.x - p.x, c.y - p.y) < 0.01; }))
        << "ball " << i << " is not at (" << p.x << ", " << p.y << ")";
  }
  checkPdf(figure, width, height, page, "known items");
}

TEST(VectorFigure, SvgTextIsText) {
  const Scene scene = loadScene(std::filesystem::path(QUATVIZ_SCENE_DIR) / "lerp-vs-slerp.json");
  std::ostringstream svg;
  detail::writeVectorFigure(buildFigure(SampledScene(scene), ViewKind::Circle, ViewOptions::of(scene, 4.0 / 3.0)), FigureFormat::Svg, 1200, 900, svg);
  EXPECT_THAT(svg.str(), ::testing::HasSubstr(">Lerp vs slerp spacing — on the great circle</text>"));
  EXPECT_THAT(svg.str(), ::testing::HasSubstr(">q₁</text>"));
}

struct Word {
  double x0, y0, x1, y1;
  std::string text;
};

/// `text` with the five entities of XML read back.
std::string unescape(std::string text) {
  static const std::pair<const char*, const char*> entities[] = {{"&lt;", "<"}, {"&gt;", ">"}, {"&quot;", "\""}, {"&apos;", "'"}, {"&amp;", "&"}};
  for (const auto& [entity, character] : entities) {
    for (std::size_t at = text.find(entity); at != std::string::npos; at = text.find(entity, at + 1)) text.replace(at, std::strlen(entity), character);
  }
  return text;
}

/// The words of a PDF page and where they are, as poppler's pdftotext reads them.
std::vector<Word> pdfWords(const std::string& pdf) {
  ScratchDir dir;
  { std::ofstream(dir.path / "figure.pdf", std::ios::binary) << pdf; }
  const std::string command = std::string(QUATVIZ_PDFTOTEXT) + " -bbox '" + (dir.path / "figure.pdf").string() + "' '" + (dir.path / "words.html").string() + "'";
  EXPECT_EQ(std::system(command.c_str()), 0) << command;
  const std::string html = readFile(dir.path / "words.html");
  std::vector<Word> words;
  const std::regex word(R"re(<word xMin="([0-9.]+)" yMin="([0-9.]+)" xMax="([0-9.]+)" yMax="([0-9.]+)">([^<]*)</word>)re");
  for (auto it = std::sregex_iterator(html.begin(), html.end(), word); it != std::sregex_iterator(); ++it) {
    words.push_back({std::stod((*it)[1]), std::stod((*it)[2]), std::stod((*it)[3]), std::stod((*it)[4]), unescape((*it)[5])});
  }
  return words;
}

TEST(VectorFigure, PdfWordsAreLargeApartAndWhereTheLayoutPutsThem) {
  constexpr int width = 1200, height = 900;
  for (const auto& file : lessons()) {
    const Scene scene = loadScene(file);
    const SampledScene sampled(scene);
    for (ViewKind view : scene.views) {
      const Figure figure = buildFigure(sampled, view, ViewOptions::of(scene, double(width) / height));
      std::ostringstream pdf;
      detail::writeVectorFigure(figure, FigureFormat::Pdf, width, height, pdf);
      const auto words = pdfWords(pdf.str());
      const std::string where = file.stem().string() + " " + viewName(view);
      ASSERT_GT(words.size(), 10u) << where;
      for (std::size_t i = 0; i < words.size(); ++i) {
        EXPECT_GE(words[i].y1 - words[i].y0, 0.018 * height) << where << ": '" << words[i].text << "'";
        for (std::size_t j = i + 1; j < words.size(); ++j) {
          const Word &a = words[i], &b = words[j];
          const bool overlap = a.x0 + 0.5 < b.x1 && b.x0 + 0.5 < a.x1 && a.y0 + 0.5 < b.y1 && b.y0 + 0.5 < a.y1;
          EXPECT_FALSE(overlap) << where << ": '" << a.text << "' overlaps '" << b.text << "'";
        }
      }
      // The PDF's words are the layout's words (which the PNG draws through the same painter),
      // and each text of the layout starts, with its first word, where the layout put it.
      const FigureLayout layout = layoutFigure(figure, width, height);
      std::multiset<std::string> expected, found;
      for (const auto& t : layout.texts) {
        for (const auto& w : wordsOf(t.text)) expected.insert(w);
      }
      for (const auto& w : words) found.insert(w.text);
      EXPECT_EQ(found, expected) << where;
      for (const auto& t : layout.texts) {
        const auto at = std::find_if(words.begin(), words.end(), [&](const Word& w) {
          return std::abs(w.x0 - t.box.x) < 1.5 && std::abs((w.y0 + w.y1) / 2 - (t.y - 0.3 * t.size)) < 0.3 * t.size;
        });
        if (at == words.end()) {
          ADD_FAILURE() << where << ": '" << t.text << "' is not where the layout put it";
          continue;
        }
        const auto first = wordsOf(t.text);
        if (!first.empty()) {
          EXPECT_EQ(at->text, first.front()) << where << ": the word where '" << t.text << "' starts";
        }
      }
    }
  }
}

TEST(VectorFigure, DarkThemeHasADarkBackground) {
  const Scene scene = loadScene(std::filesystem::path(QUATVIZ_SCENE_DIR) / "default.json");
  ViewOptions options = ViewOptions::of(scene, 4.0 / 3.0);
  options.theme = Theme::dark();
  std::ostringstream svg;
  detail::writeVectorFigure(buildS3Figure(SampledScene(scene), options), FigureFormat::Svg, 800, 600, svg);
  EXPECT_THAT(svg.str(), ::testing::HasSubstr("fill:rgb(10%,11%,13%)"));
}

}  // namespace
}  // namespace quatviz::viz
