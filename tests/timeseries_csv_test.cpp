// Tests of the time-series CSV writer (io/timeseries_csv.h): comments,
// header, one row per sample, a stopped run said in a comment, and a file
// written whole and never overwritten unasked.

#include "vic/io/timeseries_csv.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <sstream>
#include <string>
#include <vector>

#include "io_test_support.h"
#include "test_support.h"

namespace vic::io {
namespace {

using vic::testing::ExpectInputError;
using vic::testing::ReadText;
using vic::testing::SyntheticResult;
using vic::testing::TempDir;

std::vector<std::string> SplitCsv(const std::string& line) {
  std::vector<std::string> out;
  std::istringstream in(line);
  for (std::string cell; std::getline(in, cell, ',');) out.push_back(cell);
  return out;
}

TEST(TimeSeriesCsv, CommentsThenHeaderThenOneRowPerSample) {
  const sim::SimulationResult r = SyntheticResult(25, true);
  std::ostringstream out;
  WriteTimeSeriesCsv(out, "my run", r);
  std::istringstream in(out.str());
  std::string line;
  int comments = 0;
  while (std::getline(in, line) && line.rfind("#", 0) == 0) {
    if (comments == 0) {
      EXPECT_NE(line.find("my run"), std::string::npos) << line;
    }
    ++comments;
  }
  EXPECT_GE(comments, 2);
  EXPECT_NE(out.str().find("in m"), std::string::npos) << "units are stated";
  const std::vector<std::string> header = SplitCsv(line);
  EXPECT_EQ(header, TimeSeriesCsvColumns());
  ASSERT_EQ(header.size(), 28u);
  EXPECT_EQ(header.front(), "t_s");
  EXPECT_EQ(header[26], "swing");
  EXPECT_EQ(header.back(), "body_z_m");
  int rows = 0;
  while (std::getline(in, line)) {
    const std::vector<std::string> cells = SplitCsv(line);
    ASSERT_EQ(cells.size(), header.size()) << line;
    const sim::Sample& s = r.samples[rows];
    // The file's documented precision: 10 significant digits, so half a
    // unit in the 10th digit relative to the value.
    constexpr double kCsvRelTol = 5e-10;
    auto expect_cell = [&](int column, double value) {
      EXPECT_NEAR(std::stod(cells[column]), value, kCsvRelTol * std::abs(value))
          << header[column] << " row " << rows;
    };
    expect_cell(0, s.t_s);
    for (int k = 0; k < 3; ++k) {
      expect_cell(1 + k, s.desired_foot_m[k]);
      expect_cell(4 + k, s.foot_m[k]);
      expect_cell(7 + k, s.error_m[k]);
      expect_cell(10 + k, s.theta_rad[k]);
      expect_cell(13 + k, s.thetad_rad_per_s[k]);
      expect_cell(16 + k, s.tau_Nm[k]);
      expect_cell(19 + k, s.force_N[k]);
      expect_cell(22 + k, s.force_hat_N[k]);
    }
    expect_cell(25, s.lyapunov_V);
    EXPECT_EQ(cells[26], s.swing ? "1" : "0");
    if (s.swing) {
      EXPECT_EQ(cells[27], "0");
    } else {
      expect_cell(27, s.body_z_m);
    }
    ++rows;
  }
  EXPECT_EQ(rows, 25);
}

TEST(TimeSeriesCsv, StoppedRunSaysWhenAndWhyInAComment) {
  std::ostringstream out;
  WriteTimeSeriesCsv(out, "diverging\nname", SyntheticResult(3, false));
  const std::string text = out.str();
  EXPECT_NE(text.find("# RUN STOPPED EARLY at t = 0.003 s: joint speed 250"), std::string::npos)
      << text;
  // A line break in the name must not start an uncommented line.
  EXPECT_NE(text.find("'diverging name'"), std::string::npos) << text;
}

TEST(TimeSeriesCsv, FileIsWrittenWholeAndNeverOverwrittenUnasked) {
  TempDir dir("csv");
  const std::string path = dir / "run.csv";
  WriteTimeSeriesCsv(path, "run", SyntheticResult(10, true), false);
  const std::string first = ReadText(path);
  EXPECT_EQ(std::count(first.begin(), first.end(), '\n'), 10 + 1 + 3);  // rows, header, comments
  ExpectInputError([&] { WriteTimeSeriesCsv(path, "run", SyntheticResult(5, true), false); },
                   {path, "exists"}, "existing CSV");
  EXPECT_EQ(ReadText(path), first);
  WriteTimeSeriesCsv(path, "run", SyntheticResult(5, true), true);
  EXPECT_NE(ReadText(path), first);
  EXPECT_EQ(dir.Files(), std::vector<std::string>{"run.csv"}) << "no temporary file left";
}

}  // namespace
}  // namespace vic::io
