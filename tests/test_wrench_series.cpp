#include <gtest/gtest.h>

#include <fstream>

#include "forcedist/error.hpp"
#include "forcedist/series_reader.hpp"
#include "forcedist/series_run.hpp"
#include "forcedist/wrench_series.hpp"
#include "test_support.hpp"

using namespace forcedist;

TEST(WrenchSeries, ReadsRowsAndKeepsBadOnesWithTheirLine) {
  const std::string csv =
      "t,fx,fy,fz,nx,ny,nz\n"
      "0.0,0,0,600,1,2,3\n"
      "0.01,0,0,abc,0,0,0\n"
      "\n"
      "0.02,1,2\n"
      "0.03,0,0,nan,0,0,0\n"
      "0.04,0,0,590,0,0,0\n";
  const auto rows = parseWrenchSeries(csv, "w.csv", Vector3d(0, 0, 0.1));
  ASSERT_EQ(rows.size(), 5u);
  EXPECT_TRUE(rows[0].error.empty());
  EXPECT_EQ(rows[0].wrench.force.z(), 600);
  EXPECT_TRUE(rows[0].wrench.reference_point.isApprox(Vector3d(0, 0, 0.1)));
  EXPECT_EQ(rows[1].line, 3);
  EXPECT_NE(rows[1].error.find("'abc' is not a number (column 'fz')"), std::string::npos);
  EXPECT_EQ(rows[2].line, 5);
  EXPECT_NE(rows[2].error.find("3 fields, the header has 7"), std::string::npos);
  EXPECT_DOUBLE_EQ(rows[2].t, 0.02);
  // NaN parses: the solve reports it as invalid_input.
  EXPECT_TRUE(rows[3].error.empty());
  EXPECT_TRUE(std::isnan(rows[3].wrench.force.z()));
  EXPECT_EQ(rows[4].line, 7);
}

TEST(WrenchSeries, OptionalReferencePointColumns) {
  const auto rows = parseWrenchSeries("fz,t,fx,fy,nx,ny,nz,px,py,pz\n600,0,0,0,0,0,0,1,2,3\n", "w.csv", Vector3d::Zero());
  ASSERT_EQ(rows.size(), 1u);
  EXPECT_TRUE(rows[0].wrench.reference_point.isApprox(Vector3d(1, 2, 3)));
  EXPECT_EQ(rows[0].wrench.force.z(), 600);
}

TEST(WrenchSeries, HeaderProblemsAreFileErrors) {
  EXPECT_THROW(parseWrenchSeries("", "w.csv", Vector3d::Zero()), ConfigError);
  try {
    parseWrenchSeries("t,fx,fy,fz,nx,ny\n", "w.csv", Vector3d::Zero());
    FAIL();
  } catch (const ConfigError& e) {
    EXPECT_NE(std::string(e.what()).find("w.csv:1: header lacks column 'nz'"), std::string::npos);
  }
  EXPECT_THROW(parseWrenchSeries("t,fx,fy,fz,nx,ny,nz,px\n", "w.csv", Vector3d::Zero()), ConfigError);
  EXPECT_THROW(readWrenchSeries("/no/such/file.csv", Vector3d::Zero()), ConfigError);
}

TEST(WrenchSeries, NumbersAreDecimalAndTimesFinite) {
  const std::string csv =
      "t,fx,fy,fz,nx,ny,nz\n"
      "0.0,.5,5.,-1.5e-3,+2E+2,0,0\n"  // every decimal form
      "0.01,0,0,0x24C,0,0,0\n"        // hexadecimal: strtod would read 588
      "0.02,0,0,1e5x,0,0,0\n"
      "0.03,0,0,1e,0,0,0\n"
      "nan,0,0,590,0,0,0\n"
      "inf,0,0,590,0,0,0\n"
      "0.06,0,0,-INF,0,0,0\n";  // parses: the solve reports it as invalid_input
  const auto rows = parseWrenchSeries(csv, "w.csv", Vector3d::Zero());
  ASSERT_EQ(rows.size(), 7u);
  EXPECT_TRUE(rows[0].error.empty()) << rows[0].error;
  EXPECT_EQ(rows[0].wrench.force, Vector3d(0.5, 5.0, -1.5e-3));
  EXPECT_EQ(rows[0].wrench.moment.x(), 200);
  EXPECT_NE(rows[1].error.find("'0x24C' is not a number (column 'fz')"), std::string::npos) << rows[1].error;
  EXPECT_NE(rows[2].error.find("'1e5x' is not a number"), std::string::npos) << rows[2].error;
  EXPECT_NE(rows[3].error.find("'1e' is not a number"), std::string::npos) << rows[3].error;
  EXPECT_NE(rows[4].error.find("line 6: t = 'nan' is not a finite time"), std::string::npos) << rows[4].error;
  EXPECT_NE(rows[5].error.find("t = 'inf' is not a finite time"), std::string::npos) << rows[5].error;
  EXPECT_TRUE(rows[6].error.empty()) << rows[6].error;
  EXPECT_TRUE(std::isinf(rows[6].wrench.force.z()));
}

TEST(WrenchSeries, ByteOrderMarkQuotedHeaderAndCarriageReturnLinesAreRead) {
  const auto rows = parseWrenchSeries("\xEF\xBB\xBF\"t\",\"fx\",\"fy\",\"fz\",\"nx\",\"ny\",\"nz\"\r0,0,0,600,0,0,0\r0.01,0,0,590,0,0,0\r",
                                      "w.csv", Vector3d::Zero());
  ASSERT_EQ(rows.size(), 2u);
  EXPECT_TRUE(rows[1].error.empty()) << rows[1].error;
  EXPECT_EQ(rows[1].wrench.force.z(), 590);
  EXPECT_EQ(rows[1].line, 3);
}

TEST(WrenchSeries, AHeaderWithoutRowsIsAnError) {
  try {
    parseWrenchSeries("t,fx,fy,fz,nx,ny,nz\n# nothing yet\n\n", "w.csv", Vector3d::Zero());
    ADD_FAILURE() << "accepted";
  } catch (const ConfigError& e) {
    EXPECT_NE(std::string(e.what()).find("w.csv: no data rows after the header (line 1)"), std::string::npos) << e.what();
  }
}

namespace {

std::string scratchFile(const std::string& name, const std::string& text) {
  const std::string path = std::string(FORCEDIST_BINARY_DIR) + "/test_series_" + name;
  std::ofstream(path, std::ios::binary) << text;
  return path;
}

/// A two-foot program, for the reader's switching columns.
Program twoFeet() {
  Registries registries = test::builtinRegistries();
  Stack stack = test::stackFromYaml("contacts:\n" + test::twoFeetContacts() + "objectives: [{type: ankle_effort}]\n",
                                    registries);
  return Program(stack.program->contacts(), {});
}

}  // namespace

TEST(SeriesReader, StreamsTheRowsTheWholeFileReaderReads) {
  const std::string text =
      "\xEF\xBB\xBF"
      "t,fx,fy,fz,nx,ny,nz\r\n0,0,0,600,1,2,3\r\n# comment\r\n0.01,0,0,abc,0,0,0\r\n\r\n0.02,1,2\r\n0.03,0,0,590,0,0,0";
  const std::string path = scratchFile("stream.csv", text);
  const Program program = twoFeet();
  const std::vector<WrenchRow> whole = readWrenchSeries(path, Vector3d(0, 0, 0.1));
  SeriesReader reader(path, program, nullptr, Vector3d(0, 0, 0.1));
  size_t k = 0;
  for (; reader.next(); ++k) {
    ASSERT_LT(k, whole.size());
    EXPECT_EQ(reader.line(), whole[k].line);
    EXPECT_EQ(reader.error(), whole[k].error);
    EXPECT_EQ(reader.wrenchRow().wrench.force, whole[k].wrench.force);
    EXPECT_EQ(reader.wrenchRow().wrench.reference_point, whole[k].wrench.reference_point);
    EXPECT_EQ(reader.activity(), nullptr);  // no switching columns
  }
  EXPECT_EQ(k, 4u);
  EXPECT_DOUBLE_EQ(reader.progress(), 1.0);
  // Old Mac line ends, line for line as the whole-file reader.
  const std::string mac = scratchFile("mac.csv", "t,fx,fy,fz,nx,ny,nz\r0,0,0,600,0,0,0\r0.01,0,0,590,0,0,0\r");
  SeriesReader cr(mac, program, nullptr, Vector3d::Zero());
  ASSERT_TRUE(cr.next());
  ASSERT_TRUE(cr.next());
  EXPECT_EQ(cr.line(), 3);
  EXPECT_EQ(cr.wrenchRow().wrench.force.z(), 590);
  EXPECT_FALSE(cr.next());
}

TEST(SeriesReader, ALineLongerThanTheLimitIsARefusedRowNotMemory) {
  const std::string path = scratchFile("long.csv", "t,fx,fy,fz,nx,ny,nz\n0," + std::string(3 << 20, '1') +
                                                       ",0,600,0,0,0\n0.01,0,0,590,0,0,0\n");
  const Program program = twoFeet();
  SeriesReader reader(path, program, nullptr, Vector3d::Zero());
  ASSERT_TRUE(reader.next());
  EXPECT_NE(reader.error().find("line 2: longer than 1048576 bytes"), std::string::npos) << reader.error().substr(0, 200);
  ASSERT_TRUE(reader.next());  // the next line is read again
  EXPECT_TRUE(reader.error().empty()) << reader.error();
  EXPECT_EQ(reader.wrenchRow().wrench.force.z(), 590);
}

TEST(SeriesReader, FileLevelProblemsAreConfigErrors) {
  const Program program = twoFeet();
  EXPECT_THROW(SeriesReader("/dev/zero", program, nullptr, Vector3d::Zero()), ConfigError);
  EXPECT_THROW(SeriesReader("/no/such.csv", program, nullptr, Vector3d::Zero()), ConfigError);
  EXPECT_THROW(SeriesReader(scratchFile("bad_header.csv", "t,fx\n0,1\n"), program, nullptr, Vector3d::Zero()),
               ConfigError);
  SeriesReader empty(scratchFile("empty.csv", "t,fx,fy,fz,nx,ny,nz\n# nothing\n"), program, nullptr, Vector3d::Zero());
  EXPECT_THROW(empty.next(), ConfigError);  // a header alone is not "all solved"
}

// The loop every command runs: an unreadable row is handed on with its error
// and the rows after it are still solved; before_solve sees each readable
// row's instance already set.
TEST(SeriesRun, EveryRowIsHandedOnAndAnUnreadableOneIsNotTheEnd) {
  Registries registries = test::builtinRegistries();
  Stack stack = test::stackFromYaml("contacts:\n" + test::twoFeetContacts() + "objectives: [{type: ankle_effort}]\n",
                                    registries);
  std::vector<WrenchRow> rows(4);
  for (int k = 0; k < 4; ++k) {
    rows[k].line = k + 2;
    rows[k].t = 0.1 * k;
    rows[k].wrench.force = Vector3d(0, 0, 500 + 10 * k);
  }
  rows[1].error = "line 3: column fz: not a number";
  rows[2].wrench.force = Vector3d(0, 0, -100);  // pulls: infeasible, not the end either
  WrenchRows source(rows);
  Solution solution = makeSolution(*stack.program);
  std::vector<Status> statuses;
  std::vector<std::string> errors;
  std::vector<double> normal_forces, set_before;
  solveSeries(
      stack, source, solution,
      [&](const SeriesRow& row) {
        EXPECT_EQ(row.index, statuses.size() + 1);
        EXPECT_EQ(row.line, rows[row.index - 1].line);
        statuses.push_back(row.status);
        errors.push_back(row.error);
        normal_forces.push_back(row.error.empty() && isFeasible(row.status)
                                    ? solution.contacts[0].normal_force + solution.contacts[1].normal_force
                                    : std::nan(""));
      },
      [&] { set_before.push_back(stack.program->wrench().force.z()); });
  EXPECT_EQ(statuses, (std::vector<Status>{Status::optimal, Status::invalid_input, Status::infeasible, Status::optimal}));
  EXPECT_EQ(errors[1], rows[1].error);
  EXPECT_TRUE(errors[0].empty() && errors[2].empty() && errors[3].empty());
  EXPECT_EQ(set_before, (std::vector<double>{500, -100, 530}));
  EXPECT_NEAR(normal_forces[0], 500, 1e-6);
  EXPECT_NEAR(normal_forces[3], 530, 1e-6);
}
