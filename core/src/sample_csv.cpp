#include "quatviz/sample_csv.hpp"

#include <string>

#include "quatviz/rotation_text.hpp"

namespace quatviz {


std::vector<TimedSample> readSampleCsv(std::istream& in) {
  std::string line;
  std::size_t lineNumber = 0;
  // Lines are read up to a bounded length: an endless line is refused, not read whole.
  std::vector<char> buffer(kMaxCsvLine + 2);
  auto next = [&]() -> bool {
    for (;;) {
      in.getline(buffer.data(), static_cast<std::streamsize>(buffer.size()));
      const auto read = in.gcount();
      if (in.bad()) throw IoError("reading the samples CSV failed at line " + std::to_string(lineNumber + 1));
      if (in.fail() && !in.eof()) {
        throw InvalidInput("samples CSV line " + std::to_string(lineNumber + 1) + " is longer than " +
                           std::to_string(kMaxCsvLine) + " characters");
      }
      if (read == 0 && in.eof()) return false;
      ++lineNumber;
      line.assign(buffer.data());
      if (!line.empty() && line.back() == '\r') line.pop_back();
      if (!line.empty()) return true;
      if (in.eof()) return false;
    }
  };
  if (!next()) throw InvalidInput("samples CSV is empty (expected the header t,w,x,y,z)");
  const auto header = splitFields(line, ',');
  const std::vector<std::string> expected{"t", "w", "x", "y", "z"};
  if (header.size() < 5 || !std::equal(expected.begin(), expected.end(), header.begin())) {
    throw InvalidInput("samples CSV line " + std::to_string(lineNumber) + ": header must start with t,w,x,y,z, got '" +
                       line.substr(0, 80) + "'");
  }
  std::vector<TimedSample> samples;
  while (next()) {
    if (samples.size() >= kMaxCsvRows) {
      throw InvalidInput("samples CSV has more than " + std::to_string(kMaxCsvRows) + " rows");
    }
    const auto row = splitFields(line, ',');
    const std::string where = "samples CSV line " + std::to_string(lineNumber);
    if (row.size() != header.size()) {
      throw InvalidInput(where + ": expected " + std::to_string(header.size()) + " columns, got " +
                         std::to_string(row.size()));
    }
    double v[5];
    for (int c = 0; c < 5; ++c) {
      try {
        v[c] = parseNumber(row[c], "column " + expected[c]);
      } catch (const InvalidInput& e) {
        throw InvalidInput(where + ": " + e.what());
      }
    }
    samples.push_back({v[0], Quaternion<double>(v[1], v[2], v[3], v[4])});
  }
  return samples;
}

namespace {
void writeRows(const std::string& method, const std::vector<SceneSample>& samples, std::ostream& out) {
  for (const SceneSample& s : samples) {
    out << method << ',' << formatNumber(s.t) << ',' << formatNumber(s.q.w()) << ',' << formatNumber(s.q.x()) << ',' << formatNumber(s.q.y())
        << ',' << formatNumber(s.q.z()) << '\n';
  }
}
}  // namespace

void writeSceneSamplesCsv(const SampledScene& scene, std::ostream& out) {
  out << "method,t,w,x,y,z\n";
  for (const MethodPath& path : scene.paths()) writeRows(path.method.name(), path.samples, out);
}

void writeSceneSamplesCsv(const Scene& scene, std::ostream& out) {
  out << "method,t,w,x,y,z\n";
  visitSceneSamples(scene, [&](const Method& method, const OrientationTrack<double>&, const std::vector<SceneSample>& samples) {
    writeRows(method.name(), samples, out);
  });
}

}  // namespace quatviz
