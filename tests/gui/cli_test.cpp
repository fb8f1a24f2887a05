// The CLI contract: output formats, exact numbers, one-line errors with exit code 2 and no output.
#include "cli/cli.hpp"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <chrono>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <unistd.h>

#include "quatviz/interpolation.hpp"
#include "quatviz/number_text.hpp"
#include "quatviz/rotation_text.hpp"

namespace quatviz {
namespace {

using ::testing::HasSubstr;
using ::testing::StartsWith;

struct Result {
  int code;
  std::string out, err;
};

Result run(std::vector<std::string> args, const std::string& input = "") {
  std::istringstream in(input);
  std::ostringstream out, err;
  const int code = cli::run(args, in, out, err);
  return {code, out.str(), err.str()};
}

std::vector<std::string> lines(const std::string& text) {
  std::vector<std::string> result;
  std::istringstream in(text);
  for (std::string line; std::getline(in, line);) result.push_back(line);
  return result;
}

std::vector<double> numbers(const std::string& csvRow) {
  std::vector<double> v;
  std::istringstream in(csvRow);
  for (std::string cell; std::getline(in, cell, ',');) v.push_back(std::stod(cell));
  return v;
}

/// A stream that takes `room` characters and then fails, as stdout does on a full disk.
class FullDisk : public std::streambuf {
 public:
  explicit FullDisk(std::size_t room) : room_(room) {}

 protected:
  int_type overflow(int_type c) override {
    if (room_ == 0) return traits_type::eof();
    --room_;
    return c;
  }

 private:
  std::size_t room_;
};

TEST(Cli, AnOutputThatCannotBeWrittenWhollyExitsThreeForEveryCommand) {
  for (const std::vector<std::string>& args : std::vector<std::vector<std::string>>{
           {"sample", "--method", "slerp", "--from", "quat:1,0,0,0", "--to", "axis-angle:0,0,1,90", "--steps", "1000"},
           {"convert", "axis-angle:0,0,1,90"},
           {"metrics"},
           {"incremental", "--frames", "100"}}) {
    FullDisk full(64);
    std::ostream out(&full);
    std::istringstream in;
    std::ostringstream err;
    EXPECT_EQ(cli::run(args, in, out, err), cli::kExitIoError) << args[0];
    EXPECT_THAT(err.str(), HasSubstr("the output is incomplete")) << args[0];
  }
}

TEST(Cli, AnAxisIsQuotedAsTyped) {
  const Result two = run({"incremental", "--axis", "1,0"});
  EXPECT_EQ(two.code, 2);
  EXPECT_THAT(two.err, HasSubstr("--axis '1,0': expected three numbers x,y,z, got 2"));
  EXPECT_THAT(two.err, ::testing::Not(HasSubstr("axis-angle")));
  EXPECT_THAT(run({"incremental", "--axis", "0,0,0"}).err, HasSubstr("--axis: has no direction"));
  EXPECT_EQ(run({"incremental", "--axis", "5e-324,5e-324,0", "--frames", "10"}).code, 0);
}

TEST(Cli, ConvertPrintsEveryFormatAsAReadableRot) {
  const Result r = run({"convert", "axis-angle:0,0,1,90"});
  ASSERT_EQ(r.code, 0) << r.err;
  const auto rows = lines(r.out);
  EXPECT_EQ(rows.size(), 27u);
  EXPECT_THAT(rows[0], StartsWith("quat:0.7071067811865476,0,0,0.707106781186547"));
  EXPECT_THAT(rows[2], StartsWith("axis-angle:0,0,1,"));
  for (const auto& row : rows) EXPECT_NO_THROW(parseRotation(row)) << row;
  const Result one = run({"convert", "fixed:XYZ:10,20,30", "--to", "euler:ZYX"});
  ASSERT_EQ(one.code, 0);
  const auto e = numbers(one.out.substr(std::string("euler:ZYX:").size()));
  EXPECT_NEAR(e[0], 30, 1e-12);
  EXPECT_NEAR(e[1], 20, 1e-12);
  EXPECT_NEAR(e[2], 10, 1e-12);
}

TEST(Cli, SampleCsvHasTheContractedColumnsAndFullPrecision) {
  const Result r = run({"sample", "--method", "slerp", "--from", "quat:1,0,0,0", "--to", "axis-angle:0,0,1,90",
                        "--steps", "4"});
  ASSERT_EQ(r.code, 0) << r.err;
  const auto rows = lines(r.out);
  ASSERT_EQ(rows.size(), 6u);
  EXPECT_EQ(rows[0], "t,w,x,y,z");
  EXPECT_EQ(rows[1], "0,1,0,0,0");
  const auto mid = numbers(rows[3]);
  EXPECT_EQ(mid[0], 0.5);
  EXPECT_NEAR(mid[1], std::cos(Constants<double>::pi / 8), 4e-16);
  EXPECT_NEAR(mid[4], std::sin(Constants<double>::pi / 8), 4e-16);
  // Each number in the fewest digits that read back to the same double (formatNumber).
  for (const std::string& field : splitFields(rows[3], ',')) EXPECT_EQ(formatNumber(std::stod(field)), field);
  EXPECT_EQ(rows[3], "0.5," + formatNumber(mid[1]) + ",0,0," + formatNumber(mid[4]));
}

TEST(Cli, LerpIsRawMatrixHasExtraColumnsLongPathGoesAround) {
  const Result lerp = run({"sample", "--method", "lerp", "--from", "quat:1,0,0,0", "--to", "quat:0,0,0,1", "--steps", "2"});
  ASSERT_EQ(lerp.code, 0);
  EXPECT_EQ(lines(lerp.out)[2], "0.5,0.5,0,0,0.5");
  const Result matrix = run({"sample", "--method", "matrix", "--from", "axis-angle:0,0,1,90", "--to",
                             "axis-angle:0,0,1,-90", "--steps", "2"});
  ASSERT_EQ(matrix.code, 0);
  const auto rows = lines(matrix.out);
  EXPECT_EQ(rows[0], "t,w,x,y,z,orth_error,det");
  const auto mid = numbers(rows[2]);
  ASSERT_EQ(mid.size(), 7u);
  EXPECT_NEAR(mid[5], std::sqrt(2.0), 1e-15);
  EXPECT_NEAR(mid[6], 0.0, 1e-15);
  const Result shortWay = run({"sample", "--method", "slerp", "--from", "quat:1,0,0,0", "--to", "axis-angle:0,0,1,90", "--steps", "2"});
  const Result longWay = run({"sample", "--method", "slerp", "--from", "quat:1,0,0,0", "--to", "axis-angle:0,0,1,90", "--steps", "2", "--long-path"});
  ASSERT_EQ(longWay.code, 0);
  const auto s = numbers(lines(shortWay.out)[2]), l = numbers(lines(longWay.out)[2]);
  // Halfway the short way is 45 deg about z, the long way 135 deg about -z.
  EXPECT_NEAR(s[3 + 1], std::sin(Constants<double>::pi / 8), 1e-15);
  EXPECT_NEAR(l[3 + 1], -std::sin(3 * Constants<double>::pi / 8), 1e-15);
}

TEST(Cli, HalfTurnApartTheLongPathIsTheOtherWay) {
  // q1.q2 = 0: both arcs are 180 deg turns, about +x and about -x.
  for (const char* method : {"slerp", "slerp-power", "nlerp", "lerp"}) {
    const Result shortWay = run({"sample", "--method", method, "--from", "quat:1,0,0,0", "--to", "quat:0,1,0,0", "--steps", "2"});
    const Result longWay = run({"sample", "--method", method, "--from", "quat:1,0,0,0", "--to", "quat:0,1,0,0", "--steps", "2", "--long-path"});
    ASSERT_EQ(longWay.code, 0) << longWay.err;
    EXPECT_GT(numbers(lines(shortWay.out)[2])[2], 0.3) << method;
    EXPECT_LT(numbers(lines(longWay.out)[2])[2], -0.3) << method;
    EXPECT_EQ(lines(longWay.out)[3], "1,0,-1,0,0") << "the end is -q2, printed without negative zeros";
  }
}

TEST(Cli, SampleSceneAndJson) {
  const Result csv = run({"sample", "--scene", QUATVIZ_SCENE_DIR "/default.json"});
  ASSERT_EQ(csv.code, 0) << csv.err;
  EXPECT_EQ(lines(csv.out)[0], "method,t,w,x,y,z");
  EXPECT_THAT(csv.out, HasSubstr("\nslerp,0.5,"));
  EXPECT_THAT(csv.out, HasSubstr("\neuler:XYZ,"));
  const Result json = run({"sample", "--scene", "default", "--format", "json"});
  ASSERT_EQ(json.code, 0);
  EXPECT_THAT(json.out, HasSubstr("\"method\": \"slerp\""));
  EXPECT_THAT(json.out, HasSubstr("\"orth_error\""));
}

TEST(Cli, BadInputIsOneLineOnStderrExitTwoAndNoOutput) {
  const std::vector<std::vector<std::string>> bad = {
      {"convert"},
      {"convert", "quat:0,0,0,0"},
      {"convert", "quat:1,0,0,0", "--to", "euler:XXY"},
      {"sample", "--method", "slerp", "--from", "quat:1,0,0,0", "--to", "quat:1,0,0,0", "--steps", "0"},
      {"sample", "--method", "slerp", "--from", "quat:1,0,0,0", "--to", "quat:1,0,0,0", "--steps", "1e12"},
      {"sample", "--method", "slerp", "--from", "quat:1,0,0,0", "--to", "quat:1,0,0,0", "--steps", "2.5"},
      {"sample", "--method", "slerp", "--from", "quat:1,0,0,0", "--to", "quat:1,0,0,0", "--steps", "ten"},
      {"sample", "--method", "sleep", "--from", "quat:1,0,0,0", "--to", "quat:1,0,0,0", "--steps", "3"},
      {"sample", "--method", "euler:XYY", "--from", "quat:1,0,0,0", "--to", "quat:1,0,0,0", "--steps", "3"},
      {"sample", "--method", "slerp", "--from", "quat:1,0,0,0", "--steps", "3"},
      {"sample", "--method", "slerp", "--from", "matrix:1,0,0,0,1,0,0,0,-1", "--to", "quat:1,0,0,0", "--steps", "3"},
      {"sample", "--method", "slerp", "--from", "quat:1,0,0,0", "--to", "quat:1,0,0,0", "--steps", "3", "--format", "xml"},
      {"sample", "--scene", "/nonexistent.json"},
      {"sample", "--bogus"},
      {"frobnicate"},
  };
  for (const auto& args : bad) {
    const Result r = run(args);
    EXPECT_EQ(r.code, 2) << args[0] << " " << (args.size() > 1 ? args[1] : "");
    EXPECT_TRUE(r.out.empty()) << r.out;
    EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << r.err;
  }
  const Result steps = run(bad[3]);
  EXPECT_THAT(steps.err, HasSubstr("--steps"));
  const Result method = run(bad[7]);
  EXPECT_THAT(method.err, HasSubstr("'sleep'"));
}

TEST(Cli, NonUnitQuaternionWarnsButWorks) {
  const Result r = run({"convert", "quat:2,0,0,0", "--to", "quat"});
  EXPECT_EQ(r.code, 0);
  EXPECT_EQ(r.out, "quat:1,0,0,0\n");
  EXPECT_THAT(r.err, HasSubstr("warning"));
}

TEST(Cli, MetricsAndIncrementalPrintTables) {
  const Result m = run({"metrics"});
  ASSERT_EQ(m.code, 0) << m.err;
  EXPECT_THAT(m.out, HasSubstr("slerp"));
  EXPECT_THAT(m.out, HasSubstr("max/min"));
  const Result i = run({"incremental", "--frames", "1000"});
  ASSERT_EQ(i.code, 0) << i.err;
  EXPECT_EQ(lines(i.out).size(), 7u);
  EXPECT_EQ(run({"incremental", "--frames", "0"}).code, 2);
}

TEST(Cli, SampleWithManyKeysAndCurves) {
  const std::string keys = "axis-angle:0,0,1,0;axis-angle:0,0,1,90;axis-angle:1,0,0,90;axis-angle:0,1,0,45";
  for (const char* method : {"piecewise-slerp", "squad", "bezier", "bspline", "slerp", "nlerp"}) {
    const Result r = run({"sample", "--method", method, "--keys", keys, "--steps", "6"});
    ASSERT_EQ(r.code, 0) << method << r.err;
    const auto rows = lines(r.out);
    ASSERT_EQ(rows.size(), 8u);
    EXPECT_EQ(rows[0], "t,w,x,y,z");
    EXPECT_EQ(rows[1], "0,1,0,0,0");
    EXPECT_EQ(numbers(rows[7])[0], 1.0);
  }
  const Result timed = run({"sample", "--method", "squad", "--keys", keys, "--times", "0;1;3;4", "--steps", "4"});
  ASSERT_EQ(timed.code, 0) << timed.err;
  EXPECT_EQ(numbers(lines(timed.out)[4])[0], 3.0);
  // The key at t = 3 is hit exactly.
  const auto atKey = numbers(lines(timed.out)[4]);
  EXPECT_NEAR(atKey[1], std::sqrt(0.5), 1e-15);
  EXPECT_NEAR(atKey[2], std::sqrt(0.5), 1e-15);
  for (const auto& bad : std::vector<std::vector<std::string>>{
           {"sample", "--method", "squad", "--keys", "quat:1,0,0,0", "--steps", "3"},
           {"sample", "--method", "squad", "--keys", keys, "--times", "0;1;1;2", "--steps", "3"},
           {"sample", "--method", "squad", "--keys", keys, "--times", "0;1;2", "--steps", "3"},
           {"sample", "--method", "squad", "--keys", "quat:1,0,0,0;quat:0,0,0", "--steps", "3"},
           {"sample", "--method", "squad", "--from", "quat:1,0,0,0", "--to", "quat:1,0,0,0", "--times", "0;1", "--steps", "3"},
           {"sample", "--method", "squad", "--keys", keys, "--from", "quat:1,0,0,0", "--steps", "3"}}) {
    const Result r = run(bad);
    EXPECT_EQ(r.code, 2) << bad[4];
    EXPECT_TRUE(r.out.empty());
  }
  EXPECT_THAT(run({"sample", "--method", "squad", "--keys", "quat:1,0,0,0;quat:0,0,0", "--steps", "3"}).err,
              HasSubstr("--keys[1]"));
}

TEST(Cli, ProjectReadsWhatSamplePrints) {
  const Result samples = run({"sample", "--method", "slerp", "--from", "quat:1,0,0,0", "--to", "axis-angle:0,0,1,90", "--steps", "2"});
  const Result projected = run({"project", "--projection", "stereographic"}, samples.out);
  ASSERT_EQ(projected.code, 0) << projected.err;
  const auto rows = lines(projected.out);
  ASSERT_EQ(rows.size(), 4u);
  EXPECT_EQ(rows[0], "t,x,y,z,flag");
  EXPECT_EQ(rows[1], "0,0,0,0,0");
  // 90 deg about z: v / (1 + w) = tan(45/2 deg) along z.
  EXPECT_NEAR(numbers(rows[3])[3], std::tan(Constants<double>::pi / 8), 1e-15);
  const Result logBall = run({"project", "--projection", "log-ball"}, samples.out);
  EXPECT_NEAR(numbers(lines(logBall.out)[3])[3], Constants<double>::pi / 2, 1e-15);
  const Result hopf = run({"project", "--projection", "hopf", "--axis", "1,0,0"}, samples.out);
  EXPECT_NEAR(numbers(lines(hopf.out)[3])[2], 1.0, 1e-15) << "x turned 90 deg about z is y";
  const Result pole = run({"project", "--pole", "quat:1,0,0,0"}, samples.out);
  EXPECT_EQ(numbers(lines(pole.out)[1])[4], 1.0) << "the identity is the pole now: clamped";
  for (const auto& [args, input] : std::vector<std::pair<std::vector<std::string>, std::string>>{
           {{"project", "--projection", "mercator"}, samples.out},
           {{"project"}, ""},
           {{"project"}, "t,w,x,y,z\n0,0,0,0,0\n"},
           {{"project"}, "t,w,x,y,z\n0,1,0,0\n"},
           {{"project", "--pole", "quat:0,0,0,0"}, samples.out},
           {{"project", "--projection", "log-ball", "--pole", "quat:1,0,0,0"}, samples.out}}) {
    const Result r = run(args, input);
    EXPECT_EQ(r.code, 2) << r.err;
    EXPECT_TRUE(r.out.empty());
    EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << r.err;
  }
}

TEST(Cli, ArclengthAndReparam) {
  const std::string bezier = "0,0,0;1,2,0;3,-1,1;4,1,0.5";
  const Result gauss = run({"arclength", "--bezier", bezier, "--method", "gauss"});
  ASSERT_EQ(gauss.code, 0) << gauss.err;
  const auto g = lines(gauss.out);
  ASSERT_EQ(g.size(), 2u);
  EXPECT_THAT(g[0], StartsWith("length=4.75368012504721"));
  EXPECT_THAT(g[1], StartsWith("evaluations="));
  EXPECT_LT(std::stoll(g[1].substr(12)), 1000);
  const Result table = run({"arclength", "--bezier", bezier, "--method", "table", "--samples", "50"});
  ASSERT_EQ(table.code, 0);
  EXPECT_EQ(lines(table.out)[1], "evaluations=51");
  const Result straight = run({"arclength", "--bezier", "0,0,0;1,0,0;2,0,0;3,0,0"});
  EXPECT_NEAR(std::stod(lines(straight.out)[0].substr(7)), 3.0, 1e-14);

  const Result r = run({"reparam", "--bezier", bezier, "--steps", "10", "--ease", "smoothstep"});
  ASSERT_EQ(r.code, 0) << r.err;
  const auto rows = lines(r.out);
  ASSERT_EQ(rows.size(), 12u);
  EXPECT_EQ(rows[0], "t,u,s,x,y,z");
  const double total = numbers(rows[11])[2];
  EXPECT_NEAR(total, 4.7536801250472, 1e-12);
  for (int i = 0; i <= 10; ++i) {
    const double t = i / 10.0;
    EXPECT_NEAR(numbers(rows[i + 1])[2], total * t * t * (3 - 2 * t), 1e-12);
  }
  for (const auto& bad : std::vector<std::vector<std::string>>{
           {"arclength", "--bezier", "0,0,0;1,1,1;2,2,2"},
           {"arclength", "--bezier", "0,0,0;1,1;2,2,2;3,3,3"},
           {"arclength", "--bezier", "0,0,0;1,nan,1;2,2,2;3,3,3"},
           {"arclength", "--bezier", bezier, "--method", "simpson"},
           {"arclength", "--bezier", bezier, "--tolerance", "0"},
           {"arclength", "--bezier", bezier, "--method", "table", "--samples", "0"},
           {"arclength"},
           {"reparam", "--bezier", bezier, "--steps", "0"},
           {"reparam", "--bezier", bezier, "--steps", "5", "--ease", "bounce"},
           {"reparam", "--bezier", bezier, "--steps", "5", "--ease", "sine", "--k1", "0.9", "--k2", "0.1"},
           {"reparam", "--bezier", bezier, "--steps", "5", "--k1", "0.1"}}) {
    const Result b = run(bad);
    EXPECT_EQ(b.code, 2) << bad.back();
    EXPECT_TRUE(b.out.empty());
    EXPECT_EQ(std::count(b.err.begin(), b.err.end(), '\n'), 1) << b.err;
  }
}

TEST(Cli, OutputFilesAreWrittenWholeOrNotAtAll) {
  namespace fs = std::filesystem;
  const fs::path dir = fs::temp_directory_path() / ("quatviz-cli-output-" + std::to_string(::getpid()));
  fs::remove_all(dir);
  fs::create_directories(dir);
  const fs::path file = dir / "samples.csv";
  const std::vector<std::string> args{"sample", "--method", "slerp", "--from", "quat:1,0,0,0", "--to",
                                      "axis-angle:0,0,1,90", "--steps", "4", "--output", file.string()};
  const Result ok = run(args);
  ASSERT_EQ(ok.code, 0) << ok.err;
  EXPECT_TRUE(ok.out.empty());
  std::ifstream in(file);
  std::string header;
  std::getline(in, header);
  EXPECT_EQ(header, "t,w,x,y,z");
  // An unwritable destination: exit 2, one line, nothing written anywhere.
  const Result bad = run({"sample", "--method", "slerp", "--from", "quat:1,0,0,0", "--to", "quat:0,1,0,0", "--steps",
                          "4", "--output", (dir / "missing" / "x.csv").string()});
  EXPECT_EQ(bad.code, 2);
  EXPECT_THAT(bad.err, HasSubstr("no directory"));
  EXPECT_EQ(std::count(bad.err.begin(), bad.err.end(), '\n'), 1);
  // Bad input never touches an existing file.
  const Result refused = run({"sample", "--method", "slerp", "--from", "quat:0,0,0,0", "--to", "quat:0,1,0,0",
                              "--steps", "4", "--output", file.string()});
  EXPECT_EQ(refused.code, 2);
  std::ifstream again(file);
  std::getline(again, header);
  EXPECT_EQ(header, "t,w,x,y,z");
  // Killed at any moment of a large run (the last ones while it writes): the old file stays whole.
  const std::string old = "t,w,x,y,z\n0,1,0,0,0\n";
  const std::string command = std::string(QUATVIZ_BINARY) +
                              " sample --method slerp --from quat:1,0,0,0 --to quat:0,1,0,0 --steps 200000 --output " +
                              file.string() + " >/dev/null 2>&1";
  const auto start = std::chrono::steady_clock::now();
  ASSERT_EQ(std::system(command.c_str()), 0);
  const double full = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  for (double fraction : {0.3, 0.8, 0.9, 0.95, 0.98, 0.995}) {
    { std::ofstream(file) << old; }
    const std::string killed = "timeout -s KILL " + std::to_string(full * fraction) + " " + command;
    (void)std::system(killed.c_str());
    std::ifstream check(file);
    std::stringstream content;
    content << check.rdbuf();
    const std::string text = content.str();
    const bool intact = text == old;
    const bool complete = text.size() > 200000 && text.ends_with("\n") && text.find("\n1,") != std::string::npos;
    EXPECT_TRUE(intact || complete) << "killed at " << fraction << " of the run: " << text.size() << " bytes";
  }
  fs::remove_all(dir);
}

TEST(Cli, HelpDocumentsTheOrderConvention) {
  const Result r = run({"--help"});
  EXPECT_EQ(r.code, 0);
  EXPECT_THAT(r.out, HasSubstr("R = Rx(a) Ry(b) Rz(c)"));
  EXPECT_THAT(r.out, HasSubstr("fixed:XYZ:a,b,g"));
}

}  // namespace
}  // namespace quatviz

namespace quatviz {
namespace {

TEST(Cli, OptimizePrintsTheSpaceTimePathAndItsEnergy) {
  // Two keys at rest at both ends: slerp timed by 3t^2 - 2t^3.
  const Result r = run({"optimize", "--from", "axis-angle:0,0,1,0", "--to", "axis-angle:0,0,1,120", "--steps", "256", "--ends", "rest"});
  ASSERT_EQ(r.code, 0) << r.err;
  const auto rows = lines(r.out);
  ASSERT_EQ(rows.size(), 258u);
  EXPECT_EQ(rows[0], "t,w,x,y,z");
  for (std::size_t i = 1; i < rows.size(); ++i) {
    const auto v = numbers(rows[i]);
    const double t = v[0], s = 3 * t * t - 2 * t * t * t;
    const Quaternion<double> expected = slerp(Quaternion<double>(1, 0, 0, 0), Quaternion<double>(std::cos(M_PI / 3), 0, 0, std::sin(M_PI / 3)), s);
    EXPECT_LT(rotationDistance(Quaternion<double>(v[1], v[2], v[3], v[4]), expected).radians(), 1e-4) << rows[i];
  }
  EXPECT_THAT(r.err, HasSubstr("energy="));
  EXPECT_THAT(r.err, HasSubstr("key_residual=0 rad"));
  const Result json = run({"optimize", "--keys", "quat:1,0,0,0;axis-angle:1,0,0,90;axis-angle:0,1,0,90", "--steps", "30", "--format", "json"});
  ASSERT_EQ(json.code, 0) << json.err;
  EXPECT_THAT(json.out, HasSubstr("\"energy\""));
  EXPECT_THAT(json.out, HasSubstr("\"converged\": true"));
  EXPECT_THAT(json.err, ::testing::Not(HasSubstr("warning")));
  // One step per key interval: nothing left to optimize, and it says so.
  const Result tight = run({"optimize", "--keys", "quat:1,0,0,0;axis-angle:1,0,0,90;axis-angle:0,1,0,90", "--steps", "2"});
  ASSERT_EQ(tight.code, 0) << tight.err;
  EXPECT_THAT(tight.err, HasSubstr("piecewise slerp"));
  EXPECT_EQ(run({"optimize", "--keys", "quat:1,0,0,0;quat:0,1,0,0", "--steps", "10", "--ends", "still"}).code, 2);
  EXPECT_EQ(run({"optimize", "--steps", "10"}).code, 2);
}

}  // namespace
}  // namespace quatviz
