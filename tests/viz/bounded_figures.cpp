// Bounded-time figures: every view of a scene in every projection, page size and theme, as PNG,
// SVG and PDF, each under a watchdog. Degenerate keys (equal keys, identity keys, q and -q, a
// half turn, a step of 1e-9 degrees) are ordinary input: a figure of them is drawn, or refused with
// InvalidInput, in about the time of any other figure -- never a loop that waits for geometry.
//
//   bounded_figures lesson SCENE.json OUTDIR        the lesson's own views
//   bounded_figures degenerate NAME OUTDIR          the default scene's methods on the key set NAME
//                                                  (every view), and every lesson with those keys
//                                                  (its own views)
//   bounded_figures stress OUTDIR                   100000 keys; every method at once
//   bounded_figures list                            the names of the degenerate key sets
//
// Prints one line per figure with its time and its ratio to the same figure drawn with the scene's
// own keys (for a lesson: to the default scene's S³ figure in the same format and size), measured
// in the same process. A figure that takes longer than the watchdog
// (kWatchdogSeconds) ends the program with exit 1, naming it; so does any exception other than
// InvalidInput. Exit 0 otherwise.
#include <csignal>
#include <chrono>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <map>
#include <memory>
#include <optional>
#include <nlohmann/json.hpp>
#include <sstream>
#include <string>
#include <unistd.h>
#include <vector>

#include "../support/degenerate_keys.hpp"
#include "quatviz/method.hpp"
#include "quatviz/names.hpp"
#include "quatviz/scene.hpp"
#include "quatviz/viz/render.hpp"

namespace {

using namespace quatviz;
using nlohmann::json;
namespace fs = std::filesystem;

/// A figure still unfinished after this long is a hang. Every figure of this machine takes well
/// under two seconds, the slowest lesson figure included.
constexpr unsigned kWatchdogSeconds = 20;
/// Figure times below this are rounding in a ratio.
constexpr double kNoise = 0.05;

char currentFigure[512] = "(none)";

extern "C" void onWatchdog(int) {
  const char prefix[] = "bounded_figures: HANG: still drawing after the watchdog: ";
  (void)!write(2, prefix, sizeof prefix - 1);
  (void)!write(2, currentFigure, std::strlen(currentFigure));
  (void)!write(2, "\n", 1);
  _exit(1);
}

using test::degenerateKeySets;
using test::KeySet;

std::string readFile(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

/// The views whose picture depends on the projection are drawn in each of them.
bool usesProjection(ViewKind view) { return view == ViewKind::S3 || view == ViewKind::Circle || view == ViewKind::Rbf; }

struct Variant {
  viz::FigureFormat format;
  int width, height;
  ThemeKind theme;
};

// PNG at a small and a large slide size, SVG and PDF at the other two; both themes.
const std::vector<Variant> kVariants = {{viz::FigureFormat::Png, 640, 480, ThemeKind::Light},
                                        {viz::FigureFormat::Png, 1600, 1200, ThemeKind::Dark},
                                        {viz::FigureFormat::Svg, 1024, 768, ThemeKind::Dark},
                                        {viz::FigureFormat::Pdf, 3840, 2160, ThemeKind::Light}};

const char* extension(viz::FigureFormat f) { return f == viz::FigureFormat::Png ? "png" : f == viz::FigureFormat::Svg ? "svg" : "pdf"; }

class Harness {
 public:
  explicit Harness(fs::path out) : out_(std::move(out)) { fs::create_directories(out_); }

  /// The default scene's S³ figure in each variant: the yardstick of the ratios printed.
  void measureYardstick() {
    const SampledScene sampled(defaultScene());
    for (std::size_t v = 0; v < kVariants.size(); ++v) yardstick_[v] = draw(sampled, "default", ViewKind::S3, v, "yardstick").seconds;
  }

  /// Every view in `views` of `scene`, in the variants asked for (all by default), each projection
  /// where the view uses it. With a `reference` (the same scene with ordinary keys), each figure is
  /// drawn from it first, and the ratio printed is to that figure's time.
  void drawAll(const json& scene, const std::string& label, const std::vector<ViewKind>& views,
               const std::optional<json>& reference = std::nullopt, std::vector<std::size_t> variants = {0, 1, 2, 3}) {
    for (const auto& projection : projectionNames().names()) {
      auto sample = [&](json s) -> std::unique_ptr<SampledScene> {
        s["projection"] = projection;
        try {
          // As every front-end draws a scene: at most kFigureSteps steps of each path.
          return std::make_unique<SampledScene>(forFigures(parseScene(s.dump(), label)));
        } catch (const InvalidInput& e) {
          std::cout << label << ": refused: " << e.what() << '\n';
          return nullptr;
        }
      };
      const auto sampled = sample(scene);
      if (!sampled) return;
      const auto ordinary = reference ? sample(*reference) : nullptr;
      for (ViewKind view : views) {
        if (projection != projectionNames().names().front() && !usesProjection(view)) continue;
        for (std::size_t v : variants) {
          std::optional<double> yardstick;
          if (ordinary) yardstick = draw(*ordinary, label + "." + projection + " (ordinary keys)", view, v, "reference").seconds;
          draw(*sampled, label + "." + projection, view, v, "", yardstick);
        }
      }
    }
  }

  double worstRatio() const { return worst_; }
  double slowest() const { return slowest_; }
  int figures() const { return figures_; }

 private:
  struct Timing {
    double seconds = 0;
  };

  Timing draw(const SampledScene& sampled, const std::string& label, ViewKind view, std::size_t variant, const char* note,
              std::optional<double> yardstick = std::nullopt) {
    const Variant& v = kVariants[variant];
    const std::string name = label + "." + viewName(view) + "." + std::to_string(v.width) + "x" + std::to_string(v.height) + "." +
                             themeNames().name(v.theme) + "." + extension(v.format);
    std::snprintf(currentFigure, sizeof currentFigure, "%s", name.c_str());
    viz::RenderRequest request;
    request.view = view, request.width = v.width, request.height = v.height, request.theme = v.theme;
    const auto start = std::chrono::steady_clock::now();
    alarm(kWatchdogSeconds);
    std::string outcome = "drawn";
    try {
      if (v.format == viz::FigureFormat::Png) {
        const viz::Image image = viz::renderImage(sampled, request);
        if (image.width != v.width || image.height != v.height) throw std::runtime_error("wrong image size");
      } else {
        viz::renderFigure(sampled, request, out_ / ("figure." + std::string(extension(v.format))));
      }
    } catch (const InvalidInput& e) {
      outcome = std::string("refused: ") + e.what();
    }
    alarm(0);
    const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    if (note[0]) return {seconds};
    ++figures_;
    // Times under kNoise are taken as kNoise: a ratio of two milliseconds to one tells nothing.
    const double ratio = seconds / std::max(yardstick.value_or(yardstick_[variant]), kNoise);
    if (outcome == "drawn") worst_ = std::max(worst_, ratio), slowest_ = std::max(slowest_, seconds);
    char line[160];
    std::snprintf(line, sizeof line, "%8.3f s %6.2fx  ", seconds, ratio);
    std::cout << line << name << "  " << (note[0] ? note : outcome.c_str()) << '\n';
    return {seconds};
  }

  fs::path out_;
  std::map<std::size_t, double> yardstick_;
  double worst_ = 0, slowest_ = 0;
  int figures_ = 0;
};

std::vector<ViewKind> viewsOf(const json& scene) {
  std::vector<ViewKind> views;
  if (!scene.contains("views")) return {ViewKind::S3, ViewKind::Body, ViewKind::Plots};
  for (const auto& v : scene["views"]) views.push_back(viewNames().parse(v.get<std::string>()));
  return views;
}

json withKeys(json scene, const KeySet& set) {
  json keys = json::array();
  for (std::size_t i = 0; i < set.keys.size(); ++i) keys.push_back({{"rotation", set.keys[i]}, {"time", double(i)}});
  scene["keys"] = keys;
  scene.erase("time");
  return scene;
}

}  // namespace

int main(int argc, char** argv) {
  std::signal(SIGALRM, onWatchdog);
  const std::string mode = argc > 1 ? argv[1] : "";
  if (mode == "list") {
    for (const auto& s : degenerateKeySets()) std::cout << s.name << '\n';
    return 0;
  }
  if (mode == "stress" && argc == 3) {
    // Scenes at the limits of what a figure shows: every key named would cover the paths, every
    // method's note the page. Each view of each, under the watchdog.
    Harness harness(argv[2]);
    harness.measureYardstick();
    json base = json::parse(defaultSceneJson());
    json many = base;
    many["keys"] = json::array();
    for (std::size_t i = 0; i < kMaxKeys; ++i) {
      many["keys"].push_back({{"rotation", "axis-angle:1,2,3," + std::to_string((i * 37) % 360)}, {"time", double(i)}});
    }
    many["steps"] = 100000;
    many.erase("time");
    harness.drawAll(many, "100000-keys", {ViewKind::S3, ViewKind::Plots, ViewKind::Body, ViewKind::Gimbal}, std::nullopt, {2});
    json every = base;
    every["methods"] = json::array();
    for (const Method& m : Method::all()) every["methods"].push_back(m.name());
    every["keys"] = {{{"rotation", "quat:1,0,0,0"}, {"time", 0}}, {{"rotation", "axis-angle:1,2,3,150"}, {"time", 1}},
                     {{"rotation", "axis-angle:0,1,0,60"}, {"time", 2}}};
    every.erase("time");
    harness.drawAll(every, "every-method", viewNames().values());
    std::printf("%d figures; the slowest took %.3f s\n", harness.figures(), harness.slowest());
    return 0;
  }
  if (argc != 4 || (mode != "lesson" && mode != "degenerate")) {
    std::cerr << "usage: bounded_figures lesson SCENE.json OUTDIR | degenerate NAME OUTDIR | stress OUTDIR | list\n";
    return 2;
  }
  try {
    Harness harness(argv[3]);
    harness.measureYardstick();
    if (mode == "lesson") {
      const json scene = json::parse(readFile(argv[2]));
      harness.drawAll(scene, fs::path(argv[2]).stem().string(), viewsOf(scene));
    } else {
      const KeySet* set = nullptr;
      for (const auto& s : degenerateKeySets()) {
        if (s.name == std::string(argv[2])) set = &s;
      }
      if (!set) {
        std::cerr << "bounded_figures: no key set " << argv[2] << '\n';
        return 2;
      }
      // Every method of the default scene, in every view.
      json base = json::parse(defaultSceneJson());
      harness.drawAll(withKeys(base, *set), set->name, viewNames().values(), base);
      // Every lesson with these keys, in its own views, as SVG (the layout is the PNG's).
      const fs::path lessons = QUATVIZ_LESSON_DIR;
      for (const auto& entry : fs::directory_iterator(lessons)) {
        if (entry.path().extension() != ".json") continue;
        const json lesson = json::parse(readFile(entry.path()));
        harness.drawAll(withKeys(lesson, *set), std::string(set->name) + "." + entry.path().stem().string(), viewsOf(lesson), lesson,
                        {2});
      }
    }
    std::printf("%d figures; the slowest took %.3f s; the largest ratio to the same figure of ordinary keys (or, for a lesson, to "
                "the default scene's S³ figure in the same format and size) is %.2fx\n",
                harness.figures(), harness.slowest(), harness.worstRatio());
  } catch (const std::exception& e) {
    std::cerr << "bounded_figures: " << currentFigure << ": " << e.what() << '\n';
    return 1;
  }
  return 0;
}
