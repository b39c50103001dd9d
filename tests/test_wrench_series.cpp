#include <gtest/gtest.h>

#include "forcedist/error.hpp"
#include "forcedist/wrench_series.hpp"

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
