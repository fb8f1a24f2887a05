#pragma once
/// @file incremental.hpp
/// @brief The lecture's three ways to turn an object by d(theta) every frame, and how far each
/// drifts from the exact rotation R(k d(theta)) after k frames.

#include <vector>

#include "quatviz/conversions.hpp"
#include "quatviz/limits.hpp"

namespace quatviz {

enum class IncrementalStrategy {
  RotateObject,      ///< apply R(d) to the already-rotated object each frame: P <- R(d) P
  AccumulateMatrix,  ///< update the matrix each frame, M <- M R(d), and apply M to the object
  RebuildMatrix,     ///< update the angle, Theta <- Theta + d, and form R(Theta) each frame
};

/// @brief What an incremental rotation looks like after every frame.
template <typename S>
struct IncrementalRun {
  /// ||E_k - R(k d)||_F per frame k = 1..frames, where E_k maps the object's rest pose to frame k
  /// (its columns are the turned body axes) and R(k d) is computed in long double.
  std::vector<S> errorToExact;
  /// ||E_k^T E_k - I||_F per frame: how much the body has sheared or changed size.
  std::vector<S> orthogonalityError;
  /// E after the last frame.
  Matrix3<S> final = Matrix3<S>::Identity();
};

/// Turns an object about `axis` by `delta` per frame for `frames` frames with `strategy`.
template <typename S>
IncrementalRun<S> simulateIncremental(IncrementalStrategy strategy, const Vector3Arg<S>& axis, Angle<S> delta,
                                      int frames) {
  if (frames < 1 || frames > kMaxIncrementalFrames) {
    throw InvalidInput("incremental rotation: frames must be in [1, " + std::to_string(kMaxIncrementalFrames) +
                       "], got " + std::to_string(frames));
  }
  if (!axis.allFinite() || (axis.array() == S(0)).all() || !std::isfinite(delta.radians())) {
    throw InvalidInput("incremental rotation: the axis must be finite and non-zero, and the angle must be finite");
  }
  const Vector3<S> unit = unitDirection<S>(axis);
  const Matrix3<S> step = Eigen::AngleAxis<S>(delta.radians(), unit).toRotationMatrix();
  const Eigen::Matrix<long double, 3, 1> exactAxis = unit.template cast<long double>().normalized();
  const long double exactDelta = static_cast<long double>(delta.radians());

  IncrementalRun<S> run;
  run.errorToExact.reserve(static_cast<std::size_t>(frames));
  run.orthogonalityError.reserve(static_cast<std::size_t>(frames));
  Matrix3<S> current = Matrix3<S>::Identity();
  S theta = S(0);
  for (int k = 1; k <= frames; ++k) {
    switch (strategy) {
      case IncrementalStrategy::RotateObject: current = (step * current).eval(); break;
      case IncrementalStrategy::AccumulateMatrix: current = (current * step).eval(); break;
      case IncrementalStrategy::RebuildMatrix:
        theta += delta.radians();
        current = Eigen::AngleAxis<S>(theta, unit).toRotationMatrix();
        break;
    }
    const Eigen::Matrix<long double, 3, 3> exact =
        Eigen::AngleAxis<long double>(exactDelta * k, exactAxis).toRotationMatrix();
    run.errorToExact.push_back(static_cast<S>((current.template cast<long double>() - exact).norm()));
    run.orthogonalityError.push_back(orthogonalityError(current));
  }
  run.final = current;
  return run;
}

}  // namespace quatviz
