// Tests of io/robot_gain_table.h: the rows of an export (rate x period,
// whole, within the limit, refused at --rate), and the table read back
// from the CSV: row k holds the schedule at t = k / rate to the CSV's 17
// digits, diagonal or full, with the CSV's SHA-256.

#include "vic/io/robot_gain_table.h"

#include <gtest/gtest.h>

#include <string>

#include "gain_table_fixture.h"
#include "vic/io/input_error.h"
#include "vic/io/sha256.h"
#include "vic/limits.h"

namespace vic::io {
namespace {

using vic::testing::FixtureSchedule;

TEST(GainTableRows, AreRateTimesPeriodAndMustBeWhole) {
  ImpedanceSchedule s = FixtureSchedule(false);
  s.omega_rad_per_s = 2.0 * M_PI;  // period 1 s
  EXPECT_EQ(GainTableRows(s, 500.0), 500);
  EXPECT_EQ(GainTableRows(s, 1000.0), 1000);
  EXPECT_THROW(GainTableRows(s, 333.3), InputError);
  EXPECT_THROW(GainTableRows(s, 0.0), InputError);
  // 1e8 Hz is 10^8 whole rows: 4 GB were written before (issue 9).
  try {
    GainTableRows(s, 1e8);
    ADD_FAILURE() << "1e8 rows accepted";
  } catch (const InputError& e) {
    EXPECT_EQ(e.field(), "rate_Hz");  // the library's name; `vic export` says --rate
    EXPECT_NE(std::string(e.what()).find("beyond the limit"), std::string::npos) << e.what();
    EXPECT_EQ(std::string(e.what()).find("--"), std::string::npos) << e.what();
  }
  EXPECT_EQ(GainTableRows(s, limits::kMaxGainTableRows), limits::kMaxGainTableRows);
}

TEST(RobotGainTable, RowKHoldsTheScheduleAtKOverRate) {
  for (bool full : {false, true}) {
    const ImpedanceSchedule s = FixtureSchedule(full);
    const std::string csv = GainTableCsvText(s, 25.0, true);
    const RobotGainTable t = TableFromCsv(csv, 25.0, true);
    EXPECT_EQ(t.full, full);
    EXPECT_EQ(t.period_s, s.period_s());
    EXPECT_EQ(t.alpha_per_s, s.alpha);
    EXPECT_EQ(t.table_sha256, Sha256Hex(csv));
    ASSERT_EQ(t.rows(), 100);  // 25 Hz * 4 s, the closing row dropped
    for (int k = 0; k < t.rows(); k += 7) {
      const double time_s = k / 25.0;
      const Matrix3d* m[3] = {&t.H[k], &t.D[k], &t.K[k]};
      const FourierMatrixSeries<double>* a[3] = {&s.H, &s.D, &s.K};
      for (int q = 0; q < 3; ++q) {
        const Matrix3d expected = a[q]->Evaluate(s.omega_rad_per_s, time_s);
        // 17 significant digits read back as the same double.
        EXPECT_TRUE(m[q]->isApprox(expected, 1e-15)) << "row " << k << ", matrix " << q;
      }
    }
  }
}

TEST(RobotGainTable, RowEntriesAndTheirMatrixInvertEachOther) {
  for (bool full : {false, true}) {
    const auto entries = GainTableRowEntries(full);
    ASSERT_EQ(entries.size(), full ? 6u : 3u);
    std::vector<double> row;
    for (std::size_t q = 0; q < entries.size(); ++q) row.push_back(1.0 + q);
    const Matrix3d A = MatrixFromGainTableRow(row, full);
    EXPECT_EQ(A, A.transpose());
    for (std::size_t q = 0; q < entries.size(); ++q)
      EXPECT_EQ(A(entries[q].first, entries[q].second), row[q]);
    if (!full) {
      EXPECT_EQ(A(0, 1), 0.0);
    }
  }
}

}  // namespace
}  // namespace vic::io
