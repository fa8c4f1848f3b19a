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
  EXPECT_EQ(header, "% time E");
  EXPECT_EQ(row, "  5.00000000e-01 -1.25000000e-03");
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
