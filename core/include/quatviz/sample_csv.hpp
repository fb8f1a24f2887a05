#pragma once
/// @file sample_csv.hpp
/// @brief Reads the CSV that `quatviz sample` writes (header t,w,x,y,z, optional extra columns),
/// so samples can be piped into `quatviz project`.

#include <istream>
#include <ostream>
#include <vector>

#include "quatviz/limits.hpp"
#include "quatviz/quaternion.hpp"
#include "quatviz/sampled_scene.hpp"

namespace quatviz {

struct TimedSample {
  double t = 0;
  Quaternion<double> q;
};

/// Reads a header line starting with t,w,x,y,z and then one row per sample (blank lines
/// ignored). Throws InvalidInput naming the line and column of the first problem (a line longer
/// than kMaxCsvLine included), IoError when reading fails part-way.
std::vector<TimedSample> readSampleCsv(std::istream& in);

/// Writes every method's samples of a scene: header method,t,w,x,y,z, numbers with 17 digits.
void writeSceneSamplesCsv(const SampledScene& scene, std::ostream& out);

/// The same, sampled one method at a time as it is written (visitSceneSamples): memory stays flat
/// for any number of steps.
void writeSceneSamplesCsv(const Scene& scene, std::ostream& out);

}  // namespace quatviz
