#pragma once
/// @file style.hpp
/// @brief One look for every view: the Okabe-Ito colour-blind-safe palette with a fixed colour
/// per method, light and dark themes, and the sequential colour map for step angles.

#include <string>
#include <vector>

#include "quatviz/method.hpp"
#include "quatviz/presentation.hpp"

namespace quatviz::viz {

/// sRGB colour, components in [0, 1].
struct Rgb {
  double r = 0, g = 0, b = 0;
  bool operator==(const Rgb&) const = default;
};

/// Okabe & Ito (2008), "Color Universal Design": distinguishable under every common colour-vision deficiency.
namespace okabe_ito {
inline constexpr Rgb black{0, 0, 0};
inline constexpr Rgb orange{230 / 255.0, 159 / 255.0, 0};
inline constexpr Rgb skyBlue{86 / 255.0, 180 / 255.0, 233 / 255.0};
inline constexpr Rgb bluishGreen{0, 158 / 255.0, 115 / 255.0};
inline constexpr Rgb yellow{240 / 255.0, 228 / 255.0, 66 / 255.0};
inline constexpr Rgb blue{0, 114 / 255.0, 178 / 255.0};
inline constexpr Rgb vermillion{213 / 255.0, 94 / 255.0, 0};
inline constexpr Rgb reddishPurple{204 / 255.0, 121 / 255.0, 167 / 255.0};
}  // namespace okabe_ito

struct Theme {
  ThemeKind kind = ThemeKind::Light;
  Rgb background, foreground, faint;
  /// Black in the light theme reads as white in the dark one: the method coloured "black".
  Rgb ink;
  static Theme light();
  static Theme dark();
  static Theme of(ThemeKind kind) { return kind == ThemeKind::Dark ? dark() : light(); }
};

/// Line patterns: methods that share a colour are told apart by their pattern too.
enum class Dash { Solid, Dashed, Dotted, DashDot };
/// Marker shapes, a third cue beside colour and pattern.
enum class MarkerShape { Circle, Square, Diamond, TriangleUp, TriangleDown };

/// How one method is drawn in every view and legend of a figure.
struct MethodStyle {
  Rgb colour;
  Dash dash = Dash::Solid;
  MarkerShape shape = MarkerShape::Circle;
  bool operator==(const MethodStyle&) const = default;
};

/// The method's own colour (slerp blue, lerp vermillion, ...), the same in every lesson; each at
/// least 3:1 against the theme's background (orange and sky blue darker on white, blue lighter
/// on the dark background).
Rgb methodColour(const Method& method, const Theme& theme);

/// The styles of the methods of one figure, in order: each method's own colour, pattern and
/// shape, and where two methods would look alike (two Euler orders, two fixed orders) the later
/// one gets the next free colour and pattern, so no two methods of a figure share a style.
std::vector<MethodStyle> methodStyles(const std::vector<Method>& methods, const Theme& theme);

/// Colours of the body axes x, y, z, which are also the colours of i, j and k on S³ and of the
/// gimbal rings about x, y and z: apart from every method colour (darker in the light theme,
/// lighter in the dark one) and named on the figure as well.
Rgb axisColour(int axis, const Theme& theme);

/// A colour as seen with a colour-vision deficiency (Machado, Oliveira & Fernandes 2009, severity
/// 1): 0 protanopia, 1 deuteranopia, 2 tritanopia.
Rgb simulateDeficiency(const Rgb& colour, int deficiency);
/// WCAG 2 contrast ratio of two colours, 1 to 21 (3 is the least for lines and marks).
double contrastRatio(const Rgb& a, const Rgb& b);
/// CIE76 colour difference in CIELAB.
double deltaE(const Rgb& a, const Rgb& b);

/// Sequential colour map (viridis), for displacements: fraction in [0, 1] -> colour.
Rgb sequentialColour(double fraction);

/// The colour scales of colour bars: viridis where no method is drawn (the RBF edit's
/// displacement); on method paths (step angles) a grey ramp from faint to strong, which no
/// method's colour resembles.
enum class ColourScale { Viridis, Steps };
Rgb scaleColour(ColourScale scale, double fraction, const Theme& theme);

/// Mixes a colour toward the background: amount 0 keeps it, 1 gives the background.
Rgb fade(const Rgb& colour, const Theme& theme, double amount);

/// "#rrggbb".
std::string hex(const Rgb& colour);

}  // namespace quatviz::viz
