#pragma once
/// @file caption.hpp
/// @brief Captions whose numbers are computed: a scene's caption says "{key_angle} apart" and
/// the figure prints the angle its keys are apart, so no number typed into a scene can
/// contradict the figure it stands under.
///
/// A placeholder is "{name}" or "{name:argument}"; the argument names a method of the scene
/// (`{step_ratio:nlerp}`), a key index (`{key_angles:1}`) or two methods (`{max_gap:slerp,slerp-power}`).
#include <string>
#include <vector>

#include "quatviz/sampled_scene.hpp"

namespace quatviz::app {

/// A number a caption states: the quantity's name as written ("step_ratio:nlerp"), its value
/// in the unit the text shows (degrees, a ratio, a time) and the text printed.
struct StatedNumber {
  std::string name;
  double value = 0;
  std::string text;
};

struct ExpandedCaption {
  std::string text;
  std::vector<StatedNumber> numbers;
};

/// Throws InvalidInput (naming the placeholder) when `text` has an unmatched brace, an unknown
/// quantity, an argument that is not a method of `scene` or a key index where the
/// quantity takes one, or names a quantity of a part the scene lacks (a curve, a zoom track).
/// Checked when a scene is read.
void checkCaption(const std::string& text, const Scene& scene);

/// `text` with every placeholder replaced by the quantity computed from `scene`'s samples.
ExpandedCaption expandCaption(const std::string& text, const SampledScene& scene);

/// The caption of `view` (its own, else the scene's caption for every view), expanded.
ExpandedCaption viewCaption(const SampledScene& scene, ViewKind view);

/// The caption of a scene once it is edited: what it now compares (its methods, its keys and the
/// turns between them, the long way, the RBF handles), its numbers as quantities; the written
/// captions describe the scene as written and give way to this one at the first edit.
std::string describedCaption(const Scene& scene);
/// The Euler or fixed order a scene's gimbal uses: its "gimbal", else its first euler: or fixed:
/// method, else euler:ZYX.
Method gimbalMethod(const Scene& scene);

}  // namespace quatviz::app
