// The figures' geometry against core's numbers: what the views draw is exactly what the library
// computes, framed so that all of it is in the picture.
#include <gmock/gmock.h>
#include <vtkCamera.h>
#include <vtkNew.h>

#include <Eigen/Eigenvalues>
#include <filesystem>

#include <vtkDoubleArray.h>
#include <vtkRenderer.h>

#include "lessons.hpp"
#include "quatviz/conversions.hpp"
#include "quatviz/viz/layout.hpp"
#include "quatviz/viz/plots.hpp"
#include "quatviz/viz/views.hpp"
#include "quatviz/viz/vtk_figure.hpp"

namespace quatviz::viz {
namespace {

using test::at;
using test::lesson;

std::vector<Point> projectedSamples(const Scene& scene, const Method& method) {
  std::vector<Quaternion<double>> q;
  for (const auto& s : sampleScene(scene, method)) q.push_back(s.q);
  const ProjectedPath<double> path = project(q, scene.projection);
  std::vector<Point> points;
  for (std::size_t i = 0; i < path.points.size(); ++i) {
    if (!(path.flags[i] & kClamped)) points.push_back(path.points[i]);
  }
  return points;
}

/// The points of method m's path lines (not its ticks) in an S3 figure.
std::vector<Point> drawnPath(const Figure& f, std::size_t m) {
  std::vector<Point> drawn;
  for (const auto& line : f.lines) {
    if (line.method == int(m) && line.width >= 3.5) drawn.insert(drawn.end(), line.points.begin(), line.points.end());
  }
  return drawn;
}

TEST(Figures, PickableSamplesAreTheMethodsSamplesWhereTheyAreDrawn) {
  const Scene scene = lesson("default");
  const SampledScene sampled(scene);
  const Figure f = buildS3Figure(sampled, ViewOptions::of(scene, 4.0 / 3.0));
  for (std::size_t m = 0; m < scene.methods.size(); ++m) {
    const ProjectedPath<double>& path = sampled.projected(m, scene.projection);
    std::size_t seen = 0;
    for (const auto& s : f.samples) {
      if (s.method != int(m)) continue;
      // At the method's own time, where core projects the method's sample at that time.
      const auto i = std::size_t(std::find(sampled.paths()[m].times.begin(), sampled.paths()[m].times.end(), s.t) - sampled.paths()[m].times.begin());
      ASSERT_LT(i, path.points.size());
      EXPECT_LT((path.points[i] - s.position).norm(), 1e-15);
      ++seen;
    }
    EXPECT_GT(seen, path.points.size() / 2) << scene.methods[m].name();
  }
  for (ViewKind view : {ViewKind::Body, ViewKind::Circle, ViewKind::Projections}) {
    const Figure g = buildFigure(sampled, view, ViewOptions::of(scene, 4.0 / 3.0));
    EXPECT_FALSE(g.samples.empty()) << viewName(view);
    for (const auto& s : g.samples) EXPECT_TRUE(s.method >= 0 && s.method < int(g.methods.size()));
  }
}

TEST(Figures, AHighlightWidensOneMethodAndFadesTheRest) {
  const Scene scene = lesson("default");
  const SampledScene sampled(scene);
  for (ViewKind view : {ViewKind::S3, ViewKind::Plots, ViewKind::Body}) {
    ViewOptions options = ViewOptions::of(scene, 4.0 / 3.0);
    const Figure plain = buildFigure(sampled, view, options);
    options.highlight = "slerp";
    const Figure lit = buildFigure(sampled, view, options);
    const int slerp = int(std::find(plain.methods.begin(), plain.methods.end(), "slerp") - plain.methods.begin());
    ASSERT_LT(slerp, int(plain.methods.size()));
    ASSERT_EQ(lit.lines.size(), plain.lines.size());
    for (std::size_t i = 0; i < plain.lines.size(); ++i) {
      const auto &a = plain.lines[i], &b = lit.lines[i];
      if (a.method == slerp) {
        EXPECT_GT(b.width, a.width);
      } else if (a.method < 0) {
        EXPECT_TRUE(a.colour == b.colour && a.width == b.width);
      } else {
        // Toward the background, not onto it.
        EXPECT_GT(deltaE(b.colour, plain.theme.background), 0.0);
        EXPECT_LT(deltaE(b.colour, plain.theme.background), deltaE(a.colour, plain.theme.background));
      }
    }
    for (std::size_t c = 0; c < plain.charts.size(); ++c) {
      for (std::size_t s = 0; s < plain.charts[c].series.size(); ++s) {
        if (plain.charts[c].series[s].method == slerp) {
          EXPECT_GT(lit.charts[c].series[s].width, plain.charts[c].series[s].width);
        }
      }
    }
    // A method the figure does not draw changes nothing.
    options.highlight = "squad";
    const Figure none = buildFigure(sampled, view, options);
    for (std::size_t i = 0; i < plain.lines.size(); ++i) EXPECT_TRUE(none.lines[i].colour == plain.lines[i].colour);
  }
}

TEST(RotateFigure, VectorsAreCoresTurnsAndProductsComposeBothWays) {
  const Scene scene = lesson("quaternion");
  const SampledScene sampled(scene);
  const Figure f = buildRotateFigure(sampled, ViewOptions::of(scene, 4.0 / 3.0));
  const Quaternion<double> q0 = scene.keys[0].rotation.quaternion(), q1 = scene.keys[1].rotation.quaternion();
  const Point v = scene.vector.normalized();
  auto tipOf = [&](const std::string& text) {
    for (const auto& l : f.labels) {
      if (l.text == text) return l.position;
    }
    ADD_FAILURE() << "no label " << text;
    return Point(Point::Constant(1e9));
  };
  EXPECT_LT((tipOf("v") - v).norm(), 1e-15);
  EXPECT_LT((tipOf("q₀ v q₀⁻¹") - rotate(q0, v)).norm(), 1e-14);
  EXPECT_LT((tipOf("q₁ v q₁⁻¹") - rotate(q1, v)).norm(), 1e-14);
  // Turning by q1 and then q0 is q0 q1; the other way round is q1 q0, and they differ here.
  EXPECT_LT((tipOf("q₀q₁ v (q₀q₁)⁻¹") - rotate(Quaternion<double>(q0 * q1), v)).norm(), 1e-14);
  EXPECT_LT((tipOf("q₁q₀ v (q₁q₀)⁻¹") - rotate(Quaternion<double>(q1 * q0), v)).norm(), 1e-14);
  EXPECT_GT((rotate(Quaternion<double>(q0 * q1), v) - rotate(Quaternion<double>(q1 * q0), v)).norm(), 0.5);
  // Every turn runs along a circle about its axis: each point of the arc is as far from the axis.
  for (const auto& line : f.lines) {
    if (line.width < 4) continue;
    ASSERT_GT(line.points.size(), 10u);
    const Point& a = line.points.front();
    bool onCircleOf0 = true, onCircleOf1 = true;
    const Point n0 = axisAngleFromQuaternion(q0).axis, n1 = axisAngleFromQuaternion(q1).axis;
    for (const auto& p : line.points) {
      onCircleOf0 &= std::abs(p.dot(n0) - a.dot(n0)) < 1e-12 && std::abs(p.norm() - 1) < 1e-12;
      onCircleOf1 &= std::abs(p.dot(n1) - a.dot(n1)) < 1e-12 && std::abs(p.norm() - 1) < 1e-12;
    }
    EXPECT_TRUE(onCircleOf0 || onCircleOf1);
  }
  // slerp carries v from q0 v q0^-1 to q1 v q1^-1.
  const auto& first = std::find_if(f.samples.begin(), f.samples.end(), [](const PickableSample& s) { return s.method == 0; });
  ASSERT_NE(first, f.samples.end());
  EXPECT_LT((first->position - rotate(q0, v)).norm(), 1e-14);
  EXPECT_LT((f.samples.back().position - rotate(q1, v)).norm(), 1e-14);
}

TEST(RotateFigure, AZeroVectorIsRefusedWhereTheSceneIsRead) {
  std::string text = readSceneFile(std::filesystem::path(QUATVIZ_SCENE_DIR) / "quaternion.json");
  text.replace(text.find("[0.3, -0.9, 0.45]"), 17, "[0, 0, 0]");
  try {
    parseScene(text, "q.json");
    FAIL();
  } catch (const InvalidInput& e) {
    EXPECT_STREQ(e.what(), "q.json: vector: must not be zero");
  }
}

TEST(ShapeFigure, TheShapeNowIsTheBlendAtThatTimeTurnedByTheFirstMethod) {
  const Scene scene = lesson("shape-keys");
  ASSERT_TRUE(scene.shape);
  const SampledScene sampled(scene);
  for (double t : {0.0, 0.8, 1.0, 2.0}) {
    const Figure f = buildShapeFigure(sampled, at(scene, t));
    const std::size_t keys = scene.shape->shapes.size();
    // Meshes: hull and accent per key, then the shape now.
    ASSERT_GE(f.meshes.size(), 2 * keys + 2);
    const Mesh& now = f.meshes[2 * keys];
    const auto blended = sampled.shapeTrack()->value(t);
    const Matrix3<double> turn = matrixFromQuaternion(sampled.at(0, t).q.normalized());
    // The hull mesh holds the first three boxes' vertices (the accent mesh the rest).
    ASSERT_EQ(now.vertices.size() + f.meshes[2 * keys + 1].vertices.size(), std::size_t(blended.cols()));
    for (std::size_t i = 1; i < now.vertices.size(); ++i) {
      const Point expected = turn * (blended.col(long(i)) - blended.col(0));
      EXPECT_LT((now.vertices[i] - now.vertices[0] - expected).norm(), 1e-12) << t << " " << i;
    }
  }
  EXPECT_THROW(buildShapeFigure(SampledScene(lesson("default")), at(lesson("default"), 0.5)), InvalidInput);
}

TEST(RbfFigure, EachPanelIsTheSphereDeformedByItsKernelWithTheHandlesWhereTheyWereMoved) {
  const Scene scene = lesson("rbf-editing");
  ASSERT_TRUE(scene.rbf);
  const auto& edit = *scene.rbf;
  const SampledScene sampled(scene);
  const auto& deformations = sampled.rbfDeformations();
  const Figure f = buildRbfFigure(sampled, at(scene, 0.5));
  const TriangleMesh sphere = icosphere(4);
  ASSERT_EQ(f.meshes.size(), edit.kernels.size());
  double largest = 0;
  for (std::size_t k = 0; k < edit.kernels.size(); ++k) {
    const Mesh& mesh = f.meshes[k];
    ASSERT_EQ(mesh.vertices.size(), sphere.vertices.size());
    ASSERT_EQ(mesh.triangleColours.size(), mesh.triangles.size());
    // The drawn surface is the deformation of the sphere, moved to its panel.
    const Point offset = mesh.vertices[0] - deformations[k].apply(sphere.vertices[0]);
    for (std::size_t v = 0; v < sphere.vertices.size(); ++v) {
      const Point moved = deformations[k].apply(sphere.vertices[v]);
      ASSERT_LT((mesh.vertices[v] - offset - moved).norm(), 1e-12) << k << " " << v;
      largest = std::max(largest, (moved - sphere.vertices[v]).norm());
    }
    // A draggable glyph on every handle where it was moved to, in this panel.
    for (std::size_t h = 0; h < edit.at.size(); ++h) {
      const bool found = std::any_of(f.glyphs.begin(), f.glyphs.end(), [&](const Glyph& g) {
        return g.handle == int(h) && (g.position - offset - edit.to[h]).norm() < 1e-12;
      });
      EXPECT_TRUE(found) << k << " " << h;
    }
  }
  ASSERT_TRUE(f.colourBar);
  // One colour scale for all panels, capped at half the largest move so that small moves show.
  EXPECT_NEAR(f.colourBar->maximum, largest / 2, 1e-12);
  auto label = [&](const std::string& start) {
    for (const auto& l : f.labels) {
      if (l.text.starts_with(start)) return l.text;
    }
    return std::string();
  };
  EXPECT_EQ(label("biharmonic"), "biharmonic + affine");
  // The first panel's condition number, as rounded for the figure.
  const double condition = deformations[0].condition();
  EXPECT_NEAR(std::stod(label("cond₂ ").substr(std::string("cond₂ ").size())), condition, 0.005 * condition);
  // The Gaussian leaves the far side where it was; the biharmonic spline moves it.
  EXPECT_EQ(label("far side moves "), "far side moves 0.00");
  EXPECT_THROW(buildRbfFigure(SampledScene(lesson("default")), at(lesson("default"), 0.5)), InvalidInput);
}

TEST(S3Figure, PathsAreCoresProjectedSamples) {
  for (const char* name : {"default", "curves", "long-way", "keyframes"}) {
    const Scene scene = lesson(name);
    const Figure f = buildS3Figure(SampledScene(scene), ViewOptions::of(scene, 4.0 / 3.0));
    for (std::size_t m = 0; m < scene.methods.size(); ++m) {
      const std::vector<Point> drawn = drawnPath(f, m);
      const std::vector<Point> expected = projectedSamples(scene, scene.methods[m]);
      // Every point drawn for the method is one of its samples, in order; a path several methods
      // share is drawn once, as a band (no method, 8 wide), and a stretch that runs on a path
      // drawn before is left out: every sample lies on a drawn path.
      std::size_t next = 0;
      for (const auto& p : drawn) {
        while (next < expected.size() && (expected[next] - p).norm() > 1e-14) ++next;
        EXPECT_LT(next, expected.size()) << name << " " << scene.methods[m].name();
      }
      for (const auto& p : expected) {
        double best = 1e300;
        for (const auto& line : f.lines) {
          if (!(line.width >= 3.5 && (line.method >= 0 || line.width == 8))) continue;
          for (std::size_t i = 0; i + 1 < line.points.size(); ++i) {
            const Point d = line.points[i + 1] - line.points[i];
            const double s = d.squaredNorm() > 0 ? std::clamp((p - line.points[i]).dot(d) / d.squaredNorm(), 0.0, 1.0) : 0.0;
            best = std::min(best, (line.points[i] + d * s - p).norm());
          }
        }
        EXPECT_LT(best, 1e-2) << name << " " << scene.methods[m].name();
      }
      // A method on a path of its own is drawn whole.
      if (drawn.size() == expected.size()) {
        for (std::size_t i = 0; i < drawn.size(); ++i) {
          EXPECT_LT((drawn[i] - expected[i]).norm(), 1e-14) << name << " " << scene.methods[m].name() << " " << i;
        }
      }
    }
  }
}

TEST(S3Figure, KeysAndCurrentMarkersSitWhereCoreProjectsThem) {
  const Scene scene = lesson("default");
  const double t = 0.3;
  const Figure f = buildS3Figure(SampledScene(scene), at(scene, t));
  std::vector<const Glyph*> keys, current;
  for (const auto& g : f.glyphs) {
    // Where each method is now: 15 wide, and 8 wider for each later method at the same point
    // (drawn concentric).
    if (g.method >= 0 && g.key < 0 && g.size >= 15 && g.size < 17 + 8.0 * double(scene.methods.size()) && std::fmod(g.size - 15, 8) == 0) current.push_back(&g);
    else if (g.size == 17) keys.push_back(&g);
  }
  ASSERT_EQ(keys.size(), 2u);
  EXPECT_NEAR((keys[1]->position - stereographic(scene.keys[1].rotation.quaternion(), scene.projection.pole)).norm(), 0, 1e-15);
  ASSERT_EQ(current.size(), scene.methods.size());
  for (std::size_t i = 0; i < scene.methods.size(); ++i) {
    const Quaternion<double> q = sampleSceneAt(scene, scene.methods[i], {t})[0].q.normalized();
    EXPECT_NEAR((current[i]->position - stereographic(q, scene.projection.pole)).norm(), 0, 1e-15) << scene.methods[i].name();
    EXPECT_EQ(current[i]->method, int(i));
  }
}

TEST(S3Figure, EverySampleHasATickAcrossItsPath) {
  const Scene scene = lesson("lerp-vs-slerp");
  const Figure f = buildS3Figure(SampledScene(scene), ViewOptions::of(scene, 1));
  for (std::size_t m = 0; m < scene.methods.size(); ++m) {
    const auto ticks = std::count_if(f.lines.begin(), f.lines.end(), [&](const Polyline& l) { return l.method == int(m) && l.width < 3.5; });
    EXPECT_EQ(ticks, scene.steps + 1) << scene.methods[m].name();
  }
}

TEST(S3Figure, LandmarksAreNamedWhereTheProjectionPutsThem) {
  Scene scene = lesson("default");
  scene.projection.pole = Quaternion<double>(0, 0, 1, 0);  // j at infinity, -j at the centre
  const Figure f = buildS3Figure(SampledScene(scene), ViewOptions::of(scene, 1));
  auto labelAt = [&](const std::string& text) -> std::optional<Point> {
    for (const auto& l : f.labels) {
      if (l.text == text) return l.position;
    }
    return std::nullopt;
  };
  ASSERT_TRUE(labelAt("−j"));
  EXPECT_NEAR(labelAt("−j")->norm(), 0, 1e-15);
  EXPECT_FALSE(labelAt("j"));
  ASSERT_TRUE(labelAt("1"));
  EXPECT_NEAR((*labelAt("1") - stereographic(Quaternion<double>(1, 0, 0, 0), scene.projection.pole)).norm(), 0, 1e-15);
  // At infinity: named at an arrow pointing off the plot.
  EXPECT_TRUE(labelAt("j (at ∞)"));
}

TEST(S3Figure, ReferenceSurfaceFollowsTheProjection) {
  Scene scene = lesson("default");
  for (const auto& [kind, radius] : {std::pair{ProjectionKind::Stereographic, 1.0}, {ProjectionKind::LogBall, M_PI}}) {
    scene.projection.kind = kind;
    const Figure f = buildS3Figure(SampledScene(scene), ViewOptions::of(scene, 1));
    // The first line is the first meridian of the globe.
    for (const auto& p : f.lines.front().points) EXPECT_NEAR(p.norm(), radius, 1e-12);
  }
}

TEST(CircleFigure, IsTheExactPlaneOfTheTwoKeys) {
  const Scene scene = lesson("lerp-vs-slerp");
  const SampledScene sampled(scene);
  const Figure f = buildCircleFigure(sampled, at(scene, 0.3));
  const Quaternion<double> a = sampled.chainedKeys()[0], b = sampled.chainedKeys()[1];
  const double theta = std::acos(a.dot(b));
  // Keys at (1, 0) and (cos theta, sin theta); -q1 opposite.
  std::vector<Point> keys;
  for (const auto& g : f.glyphs) {
    if (g.size == 18) keys.push_back(g.position);
  }
  ASSERT_EQ(keys.size(), 3u);
  EXPECT_NEAR((keys[0] - Point(1, 0, 0)).norm(), 0, 1e-15);
  EXPECT_NEAR((keys[1] - Point(std::cos(theta), std::sin(theta), 0)).norm(), 0, 1e-15);
  EXPECT_NEAR((keys[2] + keys[1]).norm(), 0, 1e-15);
  // Slerp's ticks are equal in angle, lerp's on the chord, nlerp's on the circle at lerp's angles.
  auto ticks = [&](std::size_t m) {
    std::vector<Point> at;
    for (const auto& l : f.lines) {
      if (l.method == int(m) && l.points.size() == 2 && l.width == 3) at.push_back((l.points[0] + l.points[1]) / 2);
    }
    return at;
  };
  const auto lerp = ticks(0), nlerp = ticks(1), slerp = ticks(2);
  ASSERT_EQ(slerp.size(), std::size_t(scene.steps + 1));
  ASSERT_EQ(lerp.size(), slerp.size());
  for (std::size_t i = 0; i < slerp.size(); ++i) {
    const double u = double(i) / scene.steps;
    EXPECT_NEAR(std::atan2(slerp[i].y(), slerp[i].x()), u * theta, 1e-12);
    EXPECT_NEAR((lerp[i] - (Point(1, 0, 0) * (1 - u) + keys[1] * u)).norm(), 0, 1e-12);
    EXPECT_NEAR(std::atan2(nlerp[i].y(), nlerp[i].x()), std::atan2(lerp[i].y(), lerp[i].x()), 1e-12);
  }
}

TEST(ProjectionsFigure, EachPanelIsCoresProjectionScaledToTheUnitBall) {
  Scene scene = lesson("projections");
  const SampledScene sampled(scene);
  const Figure f = buildProjectionsFigure(sampled, at(scene, 0.35));
  const Point right = Point::UnitZ().cross(f.framing.direction).normalized();
  // The log ball is the second panel: rotation vectors divided by pi, beside the first.
  Projection logBall = scene.projection;
  logBall.kind = ProjectionKind::LogBall;
  const ProjectedPath<double> expected = project(sampled.paths()[0].quaternions, logBall);
  std::vector<Point> drawn;
  for (const auto& line : f.lines) {
    // Its own line, or the band of a path it shares with others.
    if (line.method == 0 || (line.method < 0 && line.width >= 5)) drawn.insert(drawn.end(), line.points.begin(), line.points.end());
  }
  for (const auto& p : expected.points) {
    const Point at = right * 2.08 + p / M_PI;
    const bool found = std::any_of(drawn.begin(), drawn.end(), [&](const Point& d) { return (d - at).norm() < 1e-14; });
    EXPECT_TRUE(found) << p.transpose();
  }
  // The four panels' names (and where the stereographic one puts −1).
  EXPECT_EQ(std::count_if(f.labels.begin(), f.labels.end(), [](const Label& l) { return l.centred && l.text != "−1 at ∞"; }), 4);
}

TEST(Framing, EveryPathIsInsideThePlotArea) {
  for (const char* name : {"default", "matrix-collapse", "gimbal-lock", "arc-length", "long-way", "curves"}) {
    const Scene scene = lesson(name);
    for (ViewKind view : {ViewKind::S3, ViewKind::Body, ViewKind::Gimbal, ViewKind::Curve, ViewKind::Circle}) {
      if (view == ViewKind::Curve && !scene.curve) continue;
      const Figure f = buildFigure(SampledScene(scene), view, ViewOptions::of(scene, 4.0 / 3.0));
      const FigureLayout layout = layoutFigure(f, 1200, 900);
      const ScreenProjection project(layout.camera, layout.plot);
      const Rect& plot = layout.plot;
      auto inside = [&](const Point& p) {
        const auto s = project(p);
        return s.x >= plot.x - 1e-9 && s.x <= plot.right() + 1e-9 && s.y >= plot.y - 1e-9 && s.y <= plot.bottom() + 1e-9;
      };
      // The methods' paths and the bodies (the faint globe and the antipodal copies may leave it).
      for (std::size_t i = 0; i < f.lines.size(); ++i) {
        if (view == ViewKind::S3 && f.lines[i].method < 0) continue;
        for (const auto& p : f.lines[i].points) EXPECT_TRUE(inside(p)) << name << " " << viewName(view) << " line " << i;
      }
      for (const auto& mesh : f.meshes) {
        for (const auto& p : mesh.vertices) EXPECT_TRUE(inside(p)) << name << " " << viewName(view);
      }
    }
  }
}

/// The normal of the plane a ring mesh lies in: the direction of least spread of its vertices.
Point ringNormal(const Mesh& ring) {
  Point mean = Point::Zero();
  for (const auto& v : ring.vertices) mean += v;
  mean /= double(ring.vertices.size());
  Matrix3<double> covariance = Matrix3<double>::Zero();
  for (const auto& v : ring.vertices) covariance += (v - mean) * (v - mean).transpose();
  Eigen::SelfAdjointEigenSolver<Matrix3<double>> solver(covariance);
  return solver.eigenvectors().col(0);
}

TEST(GimbalFigure, AtGimbalLockTheOuterAndMiddleRingsLieInOnePlane) {
  const Scene scene = lesson("gimbal-lock");  // fixed:XYZ, middle angle 60 -> 120, 90 at t = 0.5
  // Three gimbals, before (t = 0.25), at (0.5) and after (0.75) the lock: 3 rings and 2 body
  // meshes each.
  const Figure f = buildGimbalFigure(SampledScene(scene), at(scene, 0.2));
  ASSERT_EQ(f.meshes.size(), 15u);
  EXPECT_NEAR(std::abs(ringNormal(f.meshes[5]).dot(ringNormal(f.meshes[6]))), 1, 1e-9);
  EXPECT_LT(std::abs(ringNormal(f.meshes[0]).dot(ringNormal(f.meshes[1]))), 0.99);  // 15 degrees apart
  EXPECT_THAT(f.notes, ::testing::Contains(::testing::HasSubstr("Gimbal lock")));
  EXPECT_THAT(f.notes, ::testing::Contains(::testing::HasSubstr("lock at t = 0.5")));
}

TEST(GimbalFigure, OneGimbalPerTriadOfTheScene) {
  const Scene scene = lesson("euler-vs-fixed");  // euler:XYZ, fixed:ZYX, fixed:XYZ
  const Figure f = buildGimbalFigure(SampledScene(scene), at(scene, 0.3));
  ASSERT_EQ(f.meshes.size(), 15u);
  // euler:XYZ (a, b, c) and fixed:ZYX (c, b, a) are the same gimbal: the same rings.
  for (int ring = 0; ring < 3; ++ring) {
    EXPECT_NEAR(std::abs(ringNormal(f.meshes[static_cast<std::size_t>(ring)]).dot(ringNormal(f.meshes[static_cast<std::size_t>(5 + ring)]))), 1, 1e-9);
  }
}

TEST(GimbalFigure, TheBodyInsideHasTheInterpolatedOrientation) {
  const Scene scene = lesson("euler-vs-fixed");
  const double t = 0.37;
  const Figure f = buildGimbalFigure(SampledScene(scene), at(scene, t));
  const EulerAngles<double> e = *sampleSceneAt(scene, Method::parse("euler:XYZ"), {t})[0].euler;
  const Matrix3<double> r = matrixFromEuler(e);
  // meshes: three rings, then the body (hull, marks); the hull's first box corner is (-0.9, -0.13, -0.13) * 0.75.
  const Point expected = r * (Point(-0.05 - 0.85, -0.13, -0.13) * 0.75);
  EXPECT_NEAR((f.meshes[3].vertices[0] - expected).norm(), 0, 1e-12);
}

/// The body view draws each body as two meshes (hull, marks) and one pickable sample at its
/// centre, in the same order: the hull of the body of `method` at time t.
const Mesh* bodyHull(const Figure& f, int method, double t, Point* centre = nullptr) {
  for (std::size_t k = 0; k < f.samples.size() && 2 * k < f.meshes.size(); ++k) {
    if (f.samples[k].method == method && std::abs(f.samples[k].t - t) < 1e-9) {
      if (centre) *centre = f.samples[k].position;
      return &f.meshes[2 * k];
    }
  }
  return nullptr;
}

TEST(BodyFigure, MatrixInterpolationCollapsesTheBodyHalfway) {
  const Scene scene = lesson("matrix-collapse");  // Rz(90) -> Rz(-90): M(0.5) = diag(0, 0, 1)
  const Figure f = buildBodyFigure(SampledScene(scene), at(scene, 0.5));
  // The matrix row's body at t = 0.5 (hull and marks) lies on one line along z.
  Point centre = Point::Zero();
  const Mesh* hull = bodyHull(f, 0, 0.5, &centre);
  ASSERT_NE(hull, nullptr);
  for (const Mesh* m : {hull, hull + 1}) {
    for (const auto& v : m->vertices) EXPECT_NEAR((v - centre).head<2>().norm(), 0, 1e-12);
  }
  // The slerp row's body keeps its size.
  const Mesh* slerp = bodyHull(f, 1, 0.5);
  ASSERT_NE(slerp, nullptr);
  EXPECT_NEAR((slerp->vertices[1] - slerp->vertices[0]).norm(), 1.7, 1e-12);
}

TEST(BodyFigure, RawLerpScalesTheBodyByTheSquaredNorm) {
  const Scene scene = lesson("default");  // methods[0] is lerp
  const double t = 0.5;
  const Figure f = buildBodyFigure(SampledScene(scene), at(scene, t));
  const double n2 = sampleSceneAt(scene, Method::parse("lerp"), {t})[0].q.coeffs().squaredNorm();
  ASSERT_LT(n2, 0.9);
  const Mesh* hull = bodyHull(f, 0, t);
  ASSERT_NE(hull, nullptr);
  EXPECT_NEAR((hull->vertices[1] - hull->vertices[0]).norm(), 1.7 * n2, 1e-12);
}

TEST(BodyFigure, TracksSetColourLightAndZoomPerPose) {
  const Scene scene = lesson("keyframed-tracks");
  const SampledScene sampled(scene);
  const Figure f = buildBodyFigure(sampled, at(scene, 1));
  // The body at the key t = 1: the colour of that time, shaded by the light of that time.
  const Vector3<double> c = sampled.colourTrack()->value(1);
  const double light = sampled.lightTrack()->value(1);
  const Mesh* hull = bodyHull(f, 0, 1);
  ASSERT_NE(hull, nullptr);
  EXPECT_NEAR(hull->colour.r, c.x() * light, 1e-15);
  EXPECT_NEAR(hull->colour.b, c.z() * light, 1e-15);
  const Mesh* first = bodyHull(f, 0, 0);
  ASSERT_NE(first, nullptr);
  EXPECT_NEAR(first->colour.r, sampled.colourTrack()->value(0).x() * sampled.lightTrack()->value(0), 1e-15);
  // The camera's frame round each body (three-point corner marks) shrinks as the zoom grows:
  // keyed 1x -> 2x in log space, 1.41x at t = 1 and 2x at t = 2.
  auto frame = [&](double t) {
    Point centre = Point::Zero();
    if (!bodyHull(f, 0, t, &centre)) return 0.0;
    // The nearest corner in the frame's colour is this body's own.
    double nearest = 1e300;
    for (const auto& line : f.lines) {
      if (line.points.size() == 3 && line.colour == fade(f.theme.foreground, f.theme, 0.25)) nearest = std::min(nearest, (line.points[1] - centre).norm());
    }
    return nearest < 1e300 ? nearest : 0.0;
  };
  ASSERT_GT(frame(0), 0);
  EXPECT_NEAR(frame(0) / frame(1), std::sqrt(2.0), 1e-9);
  EXPECT_NEAR(frame(0) / frame(2), 2.0, 1e-9);
}

TEST(CurveFigure, QuadratureRowIsEvenInArcLength) {
  const Scene scene = lesson("arc-length");
  const Figure f = buildCurveFigure(SampledScene(scene), ViewOptions::of(scene, 4.0 / 3.0));
  const PositionCurve<double> curve = scene.curve->build();
  const ArcLengthParametrization<double> arc(curve);
  // The Gauss samples: the glyphs drawn as the legend's Gauss entry.
  const auto entry = std::find_if(f.legend.begin(), f.legend.end(), [](const LegendEntry& e) { return e.text.find("samples by Gauss quadrature") != std::string::npos; });
  ASSERT_NE(entry, f.legend.end());
  std::vector<Point> gauss;
  for (const Glyph& g : f.glyphs)
    if (entry->shape && g.shape == *entry->shape && g.fill == entry->colour) gauss.push_back(g.position);
  ASSERT_EQ(gauss.size(), std::size_t(scene.curve->samples));
  for (std::size_t i = 0; i < gauss.size(); ++i) {
    const double s = arc.totalLength() * double(i) / double(gauss.size() - 1);
    EXPECT_NEAR((gauss[i] - curve.position(arc.parameterAt(s))).norm(), 0, 1e-12);
  }
}

TEST(Plots, ATimeStepMovesOnlyTheCursors) {
  const SampledScene sampled(lesson("ease-in-out"));
  const auto charts = buildCharts(sampled, at(sampled.scene(), 0.2));
  const auto later = buildCharts(sampled, at(sampled.scene(), 0.8));
  ASSERT_EQ(charts.size(), later.size());
  int moved = 0;
  for (std::size_t k = 0; k < charts.size(); ++k) {
    ASSERT_EQ(charts[k].series.size(), later[k].series.size());
    for (std::size_t s = 0; s < charts[k].series.size(); ++s) EXPECT_EQ(charts[k].series[s].y, later[k].series[s].y);
    if (charts[k].cursor) {
      EXPECT_NE(*charts[k].cursor, *later[k].cursor);
      ++moved;
    }
  }
  EXPECT_GE(moved, 1) << "the ease chart has a cursor";
  EXPECT_EQ(sampled.work().curveTables, 1u) << "the curve's tables are made once for both times";
}

TEST(Plots, MatrixInterpolationChartsDeterminantAndOrthogonality) {
  const SampledScene sampled(lesson("matrix-collapse"));
  const auto charts = buildCharts(sampled, at(sampled.scene(), 0.5));
  const auto chart = std::find_if(charts.begin(), charts.end(), [](const Chart& c) { return c.series.size() == 2 && c.series[0].name.starts_with("det M"); });
  ASSERT_NE(chart, charts.end());
  std::size_t matrix = 0;
  while (sampled.paths()[matrix].method.kind != MethodKind::Matrix) ++matrix;
  const auto& samples = sampled.paths()[matrix].samples;
  ASSERT_EQ(chart->series[0].y.size(), samples.size());
  for (std::size_t i = 0; i < samples.size(); ++i) {
    EXPECT_NEAR(chart->series[0].y[i], samples[i].matrix->determinant(), 1e-12);
    const Matrix3<double>& m = *samples[i].matrix;
    EXPECT_NEAR(chart->series[1].y[i], (m.transpose() * m - Matrix3<double>::Identity()).norm(), 1e-12);
  }
}

TEST(Dashes, FollowThePattern) {
  const std::vector<Point> line = {Point(0, 0, 0), Point(1, 0, 0), Point(1, 1, 0)};
  // Dashes of 3 units and gaps of 2, 0.1 long a unit: four dashes of 0.3 on a line 2 long.
  const auto dashes = dashPieces(line, Dash::Dashed, 0.1);
  double covered = 0;
  for (const auto& d : dashes) {
    for (std::size_t i = 1; i < d.size(); ++i) covered += (d[i] - d[i - 1]).norm();
  }
  EXPECT_NEAR(covered, 1.2, 1e-12);
  EXPECT_EQ(dashes.size(), 4u);
}

// Every kind of method has a look of its own (no two share a colour with their pattern or their
// marker: lerp and squad were both orange squares), and keeps it in every figure whatever else
// the figure shows.
TEST(Styles, EachMethodKeepsALookOfItsOwnInEveryFigure) {
  const std::vector<Method> all = Method::all();
  for (const Theme& theme : {Theme::light(), Theme::dark()}) {
    std::vector<MethodStyle> own;
    for (const Method& m : all) own.push_back(methodStyles({m}, theme).front());
    for (std::size_t i = 0; i < all.size(); ++i) {
      for (std::size_t j = i + 1; j < all.size(); ++j) {
        const bool alike = own[i].colour == own[j].colour && (own[i].dash == own[j].dash || own[i].shape == own[j].shape);
        EXPECT_FALSE(alike) << all[i].name() << " and " << all[j].name();
      }
    }
    // Every subset of the kinds (by a fixed pseudo-random choice): each method as alone.
    unsigned state = 12345;
    for (int trial = 0; trial < 200; ++trial) {
      std::vector<Method> some;
      std::vector<std::size_t> which;
      for (std::size_t i = 0; i < all.size(); ++i) {
        state = state * 1103515245u + 12345u;
        if ((state >> 16) % 3 == 0) some.push_back(all[i]), which.push_back(i);
      }
      const auto styles = methodStyles(some, theme);
      for (std::size_t k = 0; k < some.size(); ++k) EXPECT_EQ(styles[k], own[which[k]]) << some[k].name() << " in figure " << trial;
    }
  }
}

}  // namespace
}  // namespace quatviz::viz
