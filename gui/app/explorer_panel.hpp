#pragma once
// The quaternion explorer: the selected key's quaternion by its four numbers w, x, y, z and the
// vector v by its direction, each on a slider, with q, −q, the axis and the angle read live. A
// component moved keeps q a unit quaternion: the other three are rescaled, keeping their
// proportions, so that |q| = 1. Shown for the lessons with the rotate view, where q's point on S³,
// q v q⁻¹ and the aircraft turned by q follow every step of a drag.
#include <QSlider>
#include <QWidget>
#include <array>
#include <optional>

#include "quatviz/scene.hpp"

class QLabel;
class QWheelEvent;

namespace quatviz::gui {

/// A slider the mouse wheel moves only once it has the focus (a click or Tab): a wheel turned to
/// scroll the panel past it scrolls the panel.
class FocusWheelSlider : public QSlider {
 public:
  explicit FocusWheelSlider(Qt::Orientation orientation, QWidget* parent = nullptr);

 protected:
  void wheelEvent(QWheelEvent* event) override;
};

/// `q` with component `component` (0 w, 1 x, 2 y, 3 z) set to `value` (clamped to [-1, 1]) and the
/// other three scaled alike so that the result is a unit quaternion. Where the other three are all
/// zero (q = ±1 or a pole of the component) they share what is left equally.
Quaternion<double> withComponent(const Quaternion<double>& q, int component, double value);

/// The unit vector at `azimuth` (about z, from x) and `elevation` (up from the x-y plane), radians.
Vector3<double> directionAt(double azimuth, double elevation);

class ExplorerPanel : public QWidget {
  Q_OBJECT
 public:
  /// Slider steps per unit of a quaternion's component; v's sliders are in tenths of a degree.
  static constexpr int kComponentSteps = 1000;

  explicit ExplorerPanel(QWidget* parent = nullptr);
  /// Whether the explorer has something to show for `scene`: its views include the rotate view.
  static bool explores(const Scene& scene);
  /// Shows key `key` of `scene` (clamped to its keys) and the scene's v. The slider in the
  /// student's hand stays where the hand is.
  void refresh(const Scene& scene, int key);
  /// The w, x, y, z sliders, then v's azimuth and elevation.
  const std::array<QSlider*, 6>& sliders() const { return sliders_; }
  /// The key the sliders turn.
  int key() const { return key_; }

 signals:
  /// A component moved: key `key` is now `q` (unit). Every step of a drag; `finished` on the
  /// release (or a step by the keyboard), which makes the drag one step of undo.
  void keyDragged(int key, const quatviz::Quaternion<double>& q, bool finished);
  /// v's direction moved (unit), at every step of a drag; `finished` on the release.
  void vectorDragged(const quatviz::Vector3<double>& v, bool finished);

 private:
  void componentMoved(int component, bool finished);
  void vectorMoved(bool finished);
  void showReadouts();

  std::array<QSlider*, 6> sliders_{};
  std::array<QLabel*, 6> values_{};
  QLabel* title_ = nullptr;
  QLabel* readouts_ = nullptr;
  int key_ = 0;
  /// The key and v as the scene has them now.
  Quaternion<double> q_;
  Vector3<double> v_ = Vector3<double>::UnitX();
  /// The key when the slider in the hand was grabbed: the proportions a drag keeps.
  std::optional<Quaternion<double>> grabbed_;
  bool refreshing_ = false;
};

}  // namespace quatviz::gui
