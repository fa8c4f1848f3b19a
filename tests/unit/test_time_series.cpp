#include <gtest/gtest.h>

#include <cstdio>
#include <fstream>
#include <sstream>
#include <string>

#include "io/time_series.hpp"

using wingbeat::io::TimeSeriesFile;

TEST(TimeSeriesFile, WritesFlusiHeaderAndEs158Columns) {
  const std::string path = ::testing::TempDir() + "wingbeat_series.t";
  {
    TimeSeriesFile f(path, {"time", "E"});
    f.append({0.5, -1.25e-3});
    EXPECT_THROW(f.append({1.0}), std::invalid_argument);
  }
  std::ifstream in(path);
  std::string header, row;
  std::getline(in, header);
  std::getline(in, row);
  // FLUSI's (N(es15.8,1x)): one blank before a positive first value, one after each value; the
  // names right-aligned above their columns.
  EXPECT_EQ(header, "%          time               E ");
  EXPECT_EQ(row, " 5.00000000E-01 -1.25000000E-03 ");
  EXPECT_EQ(header.size(), row.size());
  std::remove(path.c_str());
}

TEST(TimeSeriesFile, UnwritablePathIsAClearError) {
  try {
    TimeSeriesFile f("/nonexistent-dir/x.t", {"time"});
    FAIL() << "no exception";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("/nonexistent-dir/x.t"), std::string::npos);
  }
}

TEST(TimeSeriesFile, ResumingKeepsWholeRowsUpToTheCheckpointOnly) {
  const std::string path = ::testing::TempDir() + "wingbeat_resume.t";
  {
    std::ofstream out(path);
    // Rows to t = 3 on disk, a row cut short inside its last number (no newline: killed while
    // writing), and before it a row cut inside its time — its "1.5" must not pass for t = 1.5.
    out << "% time E\n 1.0e+00 1\n 2.0e+00 2\n 1.5\n 3.0e+00 3\n 1.0e+01 4\n 1.1e+01 5.2";
  }
  {
    TimeSeriesFile resumed(path, {"time", "E"}, 3.0);
    resumed.append({4.0, 6.0});
  }
  std::ifstream in(path);
  std::stringstream all;
  all << in.rdbuf();
  EXPECT_EQ(all.str(), "% time E\n 1.0e+00 1\n 2.0e+00 2\n 3.0e+00 3\n 4.00000000E+00  6.00000000E+00 \n");
}
