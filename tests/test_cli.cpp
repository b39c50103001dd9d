// The forcedist command as a user runs it: exit codes, bad rows reported with
// their line while the rest is solved, both output formats, the plot.
#include <gtest/gtest.h>
#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "forcedist/certificates.hpp"
#include "forcedist/wrench_series.hpp"
#include "test_support.hpp"

namespace {

struct CliRun {
  int code;
  std::string out, err;
};

CliRun run(const std::string& args) {
  const std::string dir = std::string(FORCEDIST_BINARY_DIR) + "/test_cli_output";
  std::system(("mkdir -p " + dir).c_str());
  // ctest runs these tests in parallel processes: one pair of capture files each.
  const std::string tag = dir + "/run_" + std::to_string(getpid());
  const std::string cmd = std::string(FORCEDIST_CLI) + " " + args + " >" + tag + ".out 2>" + tag + ".err";
  const int status = std::system(cmd.c_str());
  auto slurp = [](const std::string& path) {
    std::ifstream in(path);
    std::stringstream s;
    s << in.rdbuf();
    return s.str();
  };
  return {WEXITSTATUS(status), slurp(tag + ".out"), slurp(tag + ".err")};
}

std::string scratch(const std::string& name, const std::string& text) {
  const std::string path = std::string(FORCEDIST_BINARY_DIR) + "/test_cli_output/" + name;
  std::filesystem::create_directories(std::filesystem::path(path).parent_path());
  std::ofstream(path) << text;
  return path;
}

const std::string kStack = std::string(FORCEDIST_SOURCE_DIR) + "/examples/stacks/double_support.yaml";

std::vector<std::string> fields(const std::string& line) {
  std::vector<std::string> out;
  std::stringstream in(line);
  for (std::string field; std::getline(in, field, ',');) out.push_back(field);
  return out;
}

int countLines(const std::string& s) { return static_cast<int>(std::count(s.begin(), s.end(), '\n')); }

}  // namespace

TEST(Cli, BadRowsAreReportedAndTheRestIsSolved) {
  const std::string csv = scratch("series.csv",
                                  "t,fx,fy,fz,nx,ny,nz\n"
                                  "0.00,0,0,588.6,0,-17.6,0\n"
                                  "0.01,0,0,oops,0,-17.6,0\n"
                                  "0.02,0,0,nan,0,-17.6,0\n"
                                  "0.03,0,0,588.6,0,-300,0\n"
                                  "0.04,0,0,588.6,0,-17.6,0\n");
  const CliRun r = run("solve " + kStack + " --wrenches " + csv);
  EXPECT_EQ(r.code, 2) << r.err;  // bad input in the series
  ASSERT_EQ(countLines(r.out), 5) << r.out;
  std::istringstream lines(r.out);
  std::string line;
  std::vector<std::string> rows;
  while (std::getline(lines, line)) rows.push_back(line);
  EXPECT_NE(rows[0].find("\"status\":\"optimal\""), std::string::npos);
  EXPECT_NE(rows[1].find("\"line\":3,\"status\":\"invalid_input\",\"error\""), std::string::npos) << rows[1];
  EXPECT_NE(rows[2].find("\"status\":\"invalid_input\""), std::string::npos) << rows[2];
  EXPECT_NE(rows[3].find("\"status\":\"infeasible\""), std::string::npos) << rows[3];
  EXPECT_NE(rows[3].find("\"certificate\":["), std::string::npos);
  EXPECT_NE(rows[4].find("\"status\":\"optimal\""), std::string::npos);
  EXPECT_NE(r.err.find("line 3: 'oops' is not a number"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("5 rows:"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("solve time: median"), std::string::npos);
}

TEST(Cli, CsvOutputAndPlot) {
  const std::string csv = scratch("ok.csv", "t,fx,fy,fz,nx,ny,nz\n0,0,0,588.6,0,-17.6,0\n0.01,1,0,590,2,-17,1\n");
  const std::string out = std::string(FORCEDIST_BINARY_DIR) + "/test_cli_output/solutions.csv";
  const std::string svg = std::string(FORCEDIST_BINARY_DIR) + "/test_cli_output/plot.svg";
  const CliRun r = run("solve " + kStack + " --wrenches " + csv + " --out " + out + " --plot " + svg);
  ASSERT_EQ(r.code, 0) << r.err;
  std::ifstream in(out);
  std::string header;
  std::getline(in, header);
  EXPECT_EQ(header.rfind("t,line,status,objective,iterations,solve_us,wrench_residual,left_foot.fx", 0), 0u);
  EXPECT_NE(header.find("left_foot.cop_x,left_foot.cop_y,left_foot.cop_margin_m"), std::string::npos);
  EXPECT_NE(header.find("right_foot.p3.fz"), std::string::npos);
  std::ifstream plot(svg);
  std::stringstream s;
  s << plot.rdbuf();
  EXPECT_NE(s.str().find("<svg"), std::string::npos);
  EXPECT_NE(s.str().find("left_foot"), std::string::npos);
}

TEST(Cli, ExitCodesAndHelp) {
  EXPECT_EQ(run("--help").code, 0);
  EXPECT_EQ(run("solve --help").code, 0);
  EXPECT_EQ(run("check --help").code, 0);
  EXPECT_EQ(run("compare --help").code, 0);
  EXPECT_EQ(run("frobnicate").code, 2);
  const CliRun broken = run("check " + std::string(FORCEDIST_SOURCE_DIR) + "/tests/data/broken/04_nonconvex_polygon.yaml");
  EXPECT_EQ(broken.code, 2);
  EXPECT_NE(broken.err.find("04_nonconvex_polygon.yaml:7:"), std::string::npos) << broken.err;
  const CliRun ok = run("check " + kStack);
  EXPECT_EQ(ok.code, 0) << ok.err;
  EXPECT_NE(ok.out.find("4580 rows, 0 unreadable"), std::string::npos) << ok.out;
  const CliRun plugins = run("plugins");
  EXPECT_EQ(plugins.code, 0);
  for (const char* name : {"polygon", "point", "ankle_effort", "cop_margin", "r1", "force_norm", "ipopt", "interior_point", "time_budget_us", "max_iterations"})
    EXPECT_NE(plugins.out.find(name), std::string::npos) << name;
}

TEST(Cli, ReachingMotionWithTheDoubleSupportStackIsAllOptimal) {
  const std::string out = std::string(FORCEDIST_BINARY_DIR) + "/test_cli_output/reaching.jsonl";
  const CliRun r = run("solve " + kStack + " --quiet --out " + out);
  EXPECT_EQ(r.code, 0) << r.err;
  EXPECT_NE(r.err.find("4580 rows: 4580 optimal (interior_point)"), std::string::npos) << r.err;
}

TEST(Cli, ThePyramidExampleIsAllOptimalAndEverySolutionRecordsItsFrictionModel) {
  const std::string stack = std::string(FORCEDIST_SOURCE_DIR) + "/examples/stacks/double_support_pyramid.yaml";
  const std::string out = std::string(FORCEDIST_BINARY_DIR) + "/test_cli_output/pyramid.jsonl";
  const CliRun r = run("solve " + stack + " --quiet --out " + out);
  EXPECT_EQ(r.code, 0) << r.err;
  EXPECT_NE(r.err.find("4580 rows: 4580 optimal (interior_point)"), std::string::npos) << r.err;
  std::ifstream in(out);
  int rows = 0;
  for (std::string line; std::getline(in, line); ++rows) {
    size_t count = 0;
    for (size_t at = line.find("\"friction_model\":\"pyramid4_inner\""); at != std::string::npos;
         at = line.find("\"friction_model\":\"pyramid4_inner\"", at + 1))
      ++count;
    ASSERT_EQ(count, 2u) << "line " << rows + 1 << ": " << line.substr(0, 300);
  }
  EXPECT_EQ(rows, 4580);
  const std::string one_row = scratch("one_row.csv", "t,fx,fy,fz,nx,ny,nz\n0,0,0,600,0,-10,0\n");
  const CliRun cone = run("solve " + kStack + " --wrenches " + one_row);
  EXPECT_NE(cone.out.find("\"friction_model\":\"cone\""), std::string::npos) << cone.out.substr(0, 300);
}

namespace {

std::string slurp(const std::string& path) {
  std::ifstream in(path);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

/// A JSONL output without its timings (the only field that differs between runs).
std::string withoutTimes(std::string text) {
  for (size_t at = text.find("\"solve_us\":"); at != std::string::npos; at = text.find("\"solve_us\":", at)) {
    const size_t end = text.find(',', at);
    text.erase(at, end + 1 - at);
  }
  return text;
}

}  // namespace

TEST(Cli, SeveralSeriesSolvedAtOnceGiveEachSeriesItsOwnRunsAnswers) {
  const std::string dir = std::string(FORCEDIST_BINARY_DIR) + "/test_cli_output/many";
  std::system(("rm -rf " + dir).c_str());
  const std::string reaching = std::string(FORCEDIST_SOURCE_DIR) + "/examples/motions/reaching.csv";
  // Two different series (the second is the first's last 1000 rows) and a broken one.
  const std::string text = slurp(reaching);
  std::string tail = text.substr(0, text.find('\n') + 1);
  std::vector<std::string> lines;
  std::stringstream in(text.substr(tail.size()));
  for (std::string line; std::getline(in, line);) lines.push_back(line);
  for (size_t k = lines.size() - 1000; k < lines.size(); ++k) tail += lines[k] + '\n';
  const std::string late = scratch("late.csv", tail);
  const std::string broken = scratch("broken.csv", "t,fx,fy\n0,1,2\n");
  const std::string stack = std::string(FORCEDIST_SOURCE_DIR) + "/examples/stacks/hands_and_feet.yaml";
  const CliRun r = run("solve " + stack + " --wrenches " + reaching + " " + late + " --out-dir " + dir + " --jobs 2");
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_NE(r.err.find("2 series, 2 jobs"), std::string::npos) << r.err;
  for (const auto& [series, output] : {std::pair{reaching, dir + "/reaching.jsonl"}, std::pair{late, dir + "/late.jsonl"}}) {
    const std::string alone = std::string(FORCEDIST_BINARY_DIR) + "/test_cli_output/alone.jsonl";
    ASSERT_EQ(run("solve " + stack + " --quiet --wrenches " + series + " --out " + alone).code, 0);
    const std::string together = slurp(output);
    EXPECT_EQ(countLines(together), series == late ? 1000 : 4580);
    EXPECT_EQ(withoutTimes(together), withoutTimes(slurp(alone))) << series;  // warm starts never crossed series
  }
  // A broken series is reported and the others still solved; exit 2.
  const CliRun b = run("solve " + stack + " --wrenches " + broken + " " + late + " --out-dir " + dir + " --jobs 2");
  EXPECT_EQ(b.code, 2) << b.err;
  EXPECT_NE(b.err.find("broken.csv"), std::string::npos) << b.err;
  EXPECT_NE(b.err.find("header lacks column 'fz'"), std::string::npos) << b.err;
  EXPECT_EQ(countLines(slurp(dir + "/late.jsonl")), 1000);
  // Options that take one series are refused with several, and the reverse.
  EXPECT_EQ(run("solve " + stack + " --wrenches " + reaching + " " + late).code, 2);
  EXPECT_NE(run("solve " + stack + " --wrenches " + reaching + " " + late).err.find("--out-dir"), std::string::npos);
  EXPECT_EQ(run("solve " + stack + " --wrenches " + reaching + " " + late + " --out-dir " + dir + " --out x.jsonl").code, 2);
  EXPECT_EQ(run("solve " + stack + " --wrenches " + late + " --out-dir " + dir).code, 2);
  const std::string twin = scratch("twin/late.csv", tail);
  const CliRun same = run("solve " + stack + " --wrenches " + late + " " + twin + " --out-dir " + dir);
  EXPECT_EQ(same.code, 2);
  EXPECT_NE(same.err.find("same file name"), std::string::npos) << same.err;
}

namespace {

/// Peak resident memory (kB) of `forcedist args`, run as a child of its own.
long peakMemoryKb(const std::string& args) {
  const std::string command = "exec " + std::string(FORCEDIST_CLI) + " " + args + " >/dev/null 2>&1";
  const pid_t pid = fork();
  if (pid == 0) {
#if defined(__SANITIZE_ADDRESS__)
    // ASan holds freed blocks in a quarantine (256 MB by default) instead of
    // reusing them, which is what a longer series would show as growth.
    const char* options = std::getenv("ASAN_OPTIONS");
    const std::string asan = (options ? std::string(options) + ":" : std::string()) + "quarantine_size_mb=0";
    setenv("ASAN_OPTIONS", asan.c_str(), 1);
#endif
    execl("/bin/sh", "sh", "-c", command.c_str(), static_cast<char*>(nullptr));
    _exit(127);
  }
  int status = 0;
  struct rusage usage {};
  wait4(pid, &status, 0, &usage);
  return WIFEXITED(status) && WEXITSTATUS(status) == 0 ? usage.ru_maxrss : -1;
}

std::string generatedSeries(const std::string& name, int rows) {
  std::string text = "t,fx,fy,fz,nx,ny,nz\n";
  char line[128];
  for (int k = 0; k < rows; ++k) {
    const double t = 1e-3 * k, x = 0.04 * std::sin(0.3 * t), y = 0.05 * std::cos(0.2 * t);
    std::snprintf(line, sizeof line, "%.3f,0,0,600,%.6f,%.6f,0\n", t, 600 * y, -600 * x);
    text += line;
  }
  return scratch(name, text);
}

}  // namespace

// A series is read and solved one row at a time: ten times the rows, the
// same memory (held whole, it would cost ~290 bytes a row: 26 MB more here).
TEST(Cli, SolvingALongerSeriesTakesNoMoreMemory) {
  const std::string shorter = generatedSeries("rows_10k.csv", 10000), longer = generatedSeries("rows_100k.csv", 100000);
  const long small = peakMemoryKb("solve " + kStack + " --quiet --format csv --out /dev/null --wrenches " + shorter);
  const long large = peakMemoryKb("solve " + kStack + " --quiet --format csv --out /dev/null --wrenches " + longer);
  ASSERT_GT(small, 0);
  ASSERT_GT(large, 0);
  EXPECT_LT(large, small + 4096) << "10k rows: " << small << " kB, 100k rows: " << large << " kB";
}

TEST(Cli, ASeriesActiveColumnMakesAndBreaksAContactAndCsvRecordsItsPhase) {
  // examples/stacks/hand_touch.yaml: right_hand.active is 1 from t = 0.5 to
  // 1.5 s; its ramp (0.2 s, max_normal_force 150 N) moves the hand's bound by
  // 7.5 N per 10 ms row.
  const std::string stack = std::string(FORCEDIST_SOURCE_DIR) + "/examples/stacks/hand_touch.yaml";
  const std::string out = std::string(FORCEDIST_BINARY_DIR) + "/test_cli_output/hand_touch.csv";
  const CliRun r = run("solve " + stack + " --out " + out);
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_NE(r.err.find("201 rows: 201 optimal"), std::string::npos) << r.err;
  std::ifstream in(out);
  std::string line;
  std::getline(in, line);
  const std::vector<std::string> header = fields(line);
  auto column = [&](const std::string& name) {
    return static_cast<size_t>(std::find(header.begin(), header.end(), name) - header.begin());
  };
  const size_t t = column("t"), fz = column("right_hand.fz"), phase = column("right_hand.phase"),
               limit = column("right_hand.normal_force_limit");
  ASSERT_LT(limit, header.size()) << line;
  double previous = 0, peak = 0;
  int rows = 0;
  while (std::getline(in, line)) {
    const std::vector<std::string> f = fields(line);
    const double time = std::stod(f[t]), force = std::stod(f[fz]);
    ++rows;
    if (time < 0.5 - 1e-9 || time > 1.7 + 1e-9) {
      EXPECT_EQ(force, 0.0) << line;  // off: exactly nothing
      EXPECT_EQ(f[phase], "off") << line;
    } else if (f[phase] == "ramping") {
      EXPECT_LE(force, std::stod(f[limit]) + 1e-6) << line;
    }
    EXPECT_LE(std::abs(force - previous), 7.5 + 1e-6) << line;
    previous = force;
    peak = std::max(peak, force);
  }
  EXPECT_EQ(rows, 201);
  EXPECT_GT(peak, 30.0);
}

TEST(Cli, SolveReportsEachCopMarginAndTheSmallest) {
  const std::string csv = scratch("margin.csv", "t,fx,fy,fz,nx,ny,nz\n0,0,0,588.6,30,-60,0\n");
  const CliRun r = run("solve " + kStack + " --wrenches " + csv);
  ASSERT_EQ(r.code, 0) << r.err;
  // The left foot's CoP and its distance to the nearest edge of its
  // rectangle, x in [−0.08, 0.14], y in [−0.06, 0.06].
  const auto cop = r.out.find("\"cop\":[");
  const auto at = r.out.find("\"cop_margin_m\":");
  ASSERT_NE(cop, std::string::npos) << r.out;
  ASSERT_NE(at, std::string::npos) << r.out;
  size_t used = 0;
  const double x = std::stod(r.out.substr(cop + 7), &used);
  const double y = std::stod(r.out.substr(cop + 7 + used + 1));
  const double margin = std::stod(r.out.substr(at + 15));
  EXPECT_NEAR(margin, std::min({0.14 - x, x + 0.08, 0.06 - y, y + 0.06}), 1e-9);
  EXPECT_NE(r.err.find("minimum CoP margin: left_foot"), std::string::npos) << r.err;
}

TEST(Cli, CompareWritesTheTableAndThePlot) {
  const std::string dir = std::string(FORCEDIST_BINARY_DIR) + "/test_cli_output/";
  const std::string margin = std::string(FORCEDIST_SOURCE_DIR) + "/examples/stacks/double_support_margin.yaml";
  const std::string csv = scratch("compare.csv",
                                  "t,fx,fy,fz,nx,ny,nz\n0,0,0,588.6,0,-17.6,0\n0.01,5,0,590,10,-40,1\n");
  const CliRun r = run("compare " + kStack + " " + margin + " --wrenches " + csv + " --labels 'none,r1 = 30' --plot " +
                       dir + "compare.svg --table " + dir + "compare.md");
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_NE(r.out.find("| none | left_foot |"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("| r1 = 30 | right_foot |"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("| 2 optimal |"), std::string::npos) << r.out;
  std::ifstream svg(dir + "compare.svg"), md(dir + "compare.md");
  std::stringstream s, t;
  s << svg.rdbuf();
  t << md.rdbuf();
  EXPECT_NE(s.str().find("<svg"), std::string::npos);
  EXPECT_NE(s.str().find("r1 = 30"), std::string::npos);
  EXPECT_NE(t.str().find("mean CoP margin"), std::string::npos);
  // A label per config, or none.
  EXPECT_EQ(run("compare " + kStack + " " + margin + " --labels 'just one'").code, 2);
  // Stacks with different contacts: matched by name, the others get no ratio.
  const std::string hands = std::string(FORCEDIST_SOURCE_DIR) + "/examples/stacks/hands_and_feet.yaml";
  const CliRun mixed = run("compare " + hands + " " + kStack + " --wrenches " + csv);
  EXPECT_EQ(mixed.code, 0) << mixed.err;
  EXPECT_NE(mixed.out.find("| double_support | left_foot |"), std::string::npos) << mixed.out;
}

// The paper's Table 1 in small: Foot CoPs (ipopt), Contact Vertices
// (interior_point) and the closed form on three rows, one of which breaks the
// closed form's assumptions (its ZMP is beyond the left ankle's perpendicular).
TEST(Cli, CompareTabulatesFormulationsAndTheAnalyticSolutionAnswersWhereItApplies) {
  const std::string dir = std::string(FORCEDIST_SOURCE_DIR) + "/examples/stacks/table1/";
  const std::string csv = scratch("table1.csv",
                                  "t,fx,fy,fz,nx,ny,nz\n0,0,0,588.6,0,-17.6,0\n0.01,0,0,588.6,88.3,-17.6,0\n"
                                  "0.02,3,-2,600,5,-20,0.5\n");
  const CliRun r = run("compare " + dir + "foot_cops.yaml " + kStack + " " + dir + "analytic.yaml --wrenches " + csv +
                       " --labels 'Foot CoPs,CV,analytic'");
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_NE(r.out.find("| Foot CoPs | ipopt | 12 | 20 | 3 of 3 |"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("| CV | interior_point | 24 | 14 | 3 of 3 |"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("| analytic | analytic | 12 | 20 | 2 of 3 |"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("1 not_applicable"), std::string::npos) << r.out;

  const CliRun solve = run("solve " + dir + "analytic.yaml --wrenches " + csv);
  EXPECT_EQ(solve.code, 2) << solve.err;  // a row outside the solver's assumptions
  EXPECT_NE(solve.err.find("line 3: t=0.01: not_applicable: the ZMP lies beyond the perpendicular"), std::string::npos)
      << solve.err;
  EXPECT_NE(solve.err.find("2 suboptimal, 1 not_applicable"), std::string::npos) << solve.err;
}

TEST(Cli, OutputThatCannotBeWrittenIsAnErrorAndNoInputIsOverwritten) {
  const std::string series = "t,fx,fy,fz,nx,ny,nz\n0,0,0,588.6,0,-17.6,0\n0.01,5,0,590,10,-40,1\n";
  const std::string csv = scratch("integrity.csv", series);
  const std::string solve = "solve " + kStack + " --wrenches " + csv;

  CliRun r = run(solve + " --out /dev/full");  // a full disk
  EXPECT_EQ(r.code, 1) << r.err;
  EXPECT_NE(r.err.find("/dev/full: writing failed"), std::string::npos) << r.err;

  // Standard output on a full device, and closed.
  const std::string cli = std::string(FORCEDIST_CLI) + " " + solve;
  for (const std::string& redirect : {std::string(" >/dev/full"), std::string(" >&-")}) {
    SCOPED_TRACE(redirect);
    const int status = std::system((cli + redirect + " 2>/dev/null").c_str());
    EXPECT_EQ(WEXITSTATUS(status), 1);
  }

  r = run(solve + " --out " + csv);  // the series itself
  EXPECT_EQ(r.code, 2) << r.err;
  EXPECT_NE(r.err.find("refusing to overwrite it"), std::string::npos) << r.err;
  std::ifstream in(csv);
  std::stringstream kept;
  kept << in.rdbuf();
  EXPECT_EQ(kept.str(), series);
  r = run(solve + " --out " + kStack);  // the stack
  EXPECT_EQ(r.code, 2) << r.err;

  // A plot path that cannot be written fails before any row is solved.
  r = run(solve + " --plot /nonexistent_dir/plot.svg");
  EXPECT_EQ(r.code, 2) << r.err;
  EXPECT_NE(r.err.find("/nonexistent_dir/plot.svg: cannot open for writing"), std::string::npos) << r.err;
  EXPECT_EQ(r.out, "");

  r = run("compare " + kStack + " --wrenches " + csv + " --table /dev/full");
  EXPECT_EQ(r.code, 1) << r.err;
  EXPECT_NE(r.err.find("/dev/full: writing failed"), std::string::npos) << r.err;
}

TEST(Cli, ABadPluginOnTheCommandLineAndADeviceAsSeriesAreInputErrors) {
  CliRun r = run("plugins --load " + kStack);  // not a shared library
  EXPECT_EQ(r.code, 2) << r.err;
  EXPECT_NE(r.err.find("--load: cannot load plugin library"), std::string::npos) << r.err;
  r = run("solve " + kStack + " --wrenches /dev/zero");  // would be read until memory runs out
  EXPECT_EQ(r.code, 2) << r.err;
  EXPECT_NE(r.err.find("/dev/zero: not a file"), std::string::npos) << r.err;
}

// The JSONL's certificates re-verify from the printed digits against the
// wrench as written, about its own reference point: read back, each still
// proves its row infeasible (every bit is printed).
TEST(Cli, PrintedCertificatesReverify) {
  const std::string csv = scratch("infeasible.csv",
                                  "t,fx,fy,fz,nx,ny,nz,px,py,pz\n"
                                  "0,0,0,-50,0,0,0,0,0,0\n"           // pulls
                                  "0.01,450,0,588.6,0,0,0,0,0,0\n"    // shear beyond μ = 0.7
                                  "0.02,0,0,588.6,0,150,0,0,0,0\n"    // ZMP 0.25 m behind the heels
                                  // the same ZMP, the moment given about a point 3 m away
                                  "0.03,0,0,588.6,1177.2,1915.8,0,3,-2,1\n");
  const CliRun r = run("solve " + kStack + " --wrenches " + csv + " --quiet");
  ASSERT_EQ(r.code, 2) << r.err;
  forcedist::Registries registries = forcedist::test::builtinRegistries();
  forcedist::Stack stack = forcedist::loadStack(kStack, registries);
  const auto rows = forcedist::readWrenchSeries(csv, stack.reference_point);
  std::istringstream lines(r.out);
  std::string line;
  size_t k = 0;
  while (std::getline(lines, line)) {
    ASSERT_LT(k, rows.size());
    const auto at = line.find("\"certificate\":[");
    ASSERT_NE(at, std::string::npos) << line;
    forcedist::Vector6d y;
    const char* p = line.c_str() + at + 15;
    for (int i = 0; i < 6; ++i) {
      char* end = nullptr;
      y[i] = std::strtod(p, &end);
      p = end + 1;  // past the comma
    }
    stack.program->setWrench(rows[k].wrench);
    EXPECT_GT(forcedist::infeasibilityMarginAbout(*stack.program, y, rows[k].wrench.reference_point), 0) << line;
    ++k;
  }
  EXPECT_EQ(k, rows.size());
}
