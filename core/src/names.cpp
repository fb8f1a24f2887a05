// Every name <-> value table of the library, in menu order.
#include "quatviz/easing_text.hpp"
#include "quatviz/number_text.hpp"
#include "quatviz/presentation.hpp"
#include "quatviz/projection.hpp"
#include "quatviz/scene.hpp"

namespace quatviz {

const NameTable<ViewKind>& viewNames() {
  static const NameTable<ViewKind> table("view", {{ViewKind::S3, "s3"},
                                                  {ViewKind::Body, "body"},
                                                  {ViewKind::Gimbal, "gimbal"},
                                                  {ViewKind::Plots, "plots"},
                                                  {ViewKind::Curve, "curve"},
                                                  {ViewKind::Circle, "circle"},
                                                  {ViewKind::Projections, "projections"},
                                                  {ViewKind::Rotate, "rotate"},
                                                  {ViewKind::Shape, "shape"}, {ViewKind::Rbf, "rbf"}});
  return table;
}

std::string viewName(ViewKind view) { return viewNames().name(view); }

const NameTable<ThemeKind>& themeNames() {
  static const NameTable<ThemeKind> table("theme", {{ThemeKind::Light, "light"}, {ThemeKind::Dark, "dark"}});
  return table;
}

const NameTable<ProjectionKind>& projectionNames() {
  static const NameTable<ProjectionKind> table("projection", {{ProjectionKind::Stereographic, "stereographic"},
                                                              {ProjectionKind::LogBall, "log-ball"},
                                                              {ProjectionKind::Hemisphere, "hemisphere"},
                                                              {ProjectionKind::Hopf, "hopf"}});
  return table;
}

const NameTable<CurveShape>& curveShapeNames() {
  static const NameTable<CurveShape> table(
      "curve shape", {{CurveShape::Linear, "linear"}, {CurveShape::CatmullRom, "catmull-rom"}, {CurveShape::Centripetal, "centripetal"}});
  return table;
}

const NameTable<Interpolation>& interpolationNames() {
  static const NameTable<Interpolation> table("interpolation", {{Interpolation::Step, "step"}, {Interpolation::Linear, "linear"}, {Interpolation::Cubic, "cubic"}});
  return table;
}

const NameTable<ColourSpace>& colourSpaceNames() {
  static const NameTable<ColourSpace> table("colour space", {{ColourSpace::Oklab, "oklab"}, {ColourSpace::LinearRgb, "linear-rgb"}});
  return table;
}

const NameTable<Arc>& arcNames() {
  static const NameTable<Arc> table("arc", {{Arc::Shortest, "shortest"}, {Arc::Longest, "longest"}});
  return table;
}

const NameTable<EaseKind>& easeKindNames() {
  static const NameTable<EaseKind> table("easing", {{EaseKind::Linear, "linear"},
                                                    {EaseKind::Smoothstep, "smoothstep"},
                                                    {EaseKind::Smootherstep, "smootherstep"},
                                                    {EaseKind::Sine, "sine"},
                                                    {EaseKind::Parabolic, "parabolic"}});
  return table;
}

Easing<double> makeEasing(EaseKind kind, double k1, double k2) {
  switch (kind) {
    case EaseKind::Linear: return Easing<double>::linear();
    case EaseKind::Smoothstep: return Easing<double>::smoothstep();
    case EaseKind::Smootherstep: return Easing<double>::smootherstep();
    case EaseKind::Sine: return Easing<double>::sine(k1, k2);
    case EaseKind::Parabolic: return Easing<double>::parabolic(k1, k2);
    case EaseKind::Profile: break;
  }
  throw InvalidInput("a velocity profile is made from its points, not by name");
}

Easing<double> parseEasing(std::string_view text) {
  const auto colon = text.find(':');
  const EaseKind kind = easeKindNames().parse(text.substr(0, colon));
  const bool phased = kind == EaseKind::Sine || kind == EaseKind::Parabolic;
  const std::string name(text.substr(0, colon));
  if (!phased) {
    if (colon != std::string_view::npos) throw InvalidInput("easing '" + std::string(text) + "': " + name + " takes no phases");
    return makeEasing(kind);
  }
  if (colon == std::string_view::npos) {
    throw InvalidInput("easing '" + name + "' needs its two ease phases, " + name + ":K1,K2 (e.g. " + name + ":0.3,0.7)");
  }
  const std::vector<std::string> fields = splitFields(text.substr(colon + 1), ',');
  if (fields.size() != 2) throw InvalidInput("easing '" + std::string(text) + "': expected two ease phases, " + name + ":K1,K2");
  return makeEasing(kind, parseNumber(fields[0], "ease phase k1"), parseNumber(fields[1], "ease phase k2"));
}

const std::vector<std::string>& easingPresets() {
  static const std::vector<std::string> presets = {"linear",       "smoothstep",   "smootherstep",
                                                   "sine:0.3,0.7", "sine:0.1,0.9", "parabolic:0.25,0.75"};
  return presets;
}

}  // namespace quatviz
