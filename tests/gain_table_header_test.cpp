// Tests of io/gain_table_header.h: the C header reads back as the table it
// was written from, bit for bit; it compiles as strict C99 and a C program
// built on it sees the same doubles; a damaged header names the #define or
// array.

#include "vic/io/gain_table_header.h"

#include <gtest/gtest.h>

#include <cstdlib>
#include <sstream>
#include <string>

#include "gain_table_fixture.h"
#include "io_test_support.h"
#include "test_support.h"
#include "vic/io/input_error.h"

namespace vic::io {
namespace {

using vic::testing::Edit;
using vic::testing::ExpectInputError;
using vic::testing::ExpectSameTable;
using vic::testing::FixtureTable;
using vic::testing::RunCommand;
using vic::testing::TempDir;
using vic::testing::WriteText;

// A leg name that would end the comment, open a nested one, break the line
// and look like the header's own #defines and arrays.
const char* const kHostileLeg =
    "leg \"*/ x /* vic_gain_table_H_kg[2] = {\n#define VIC_GAIN_TABLE_ROWS 3 ";

TEST(GainTableHeader, RoundTripsBitForBit) {
  for (bool full : {false, true}) {
    for (bool certified : {true, false}) {
      const RobotGainTable t = FixtureTable(full, certified);
      ExpectSameTable(ParseGainTableHeader(GainTableHeaderText(t, kHostileLeg), "gains.h"), t);
    }
  }
}

TEST(GainTableHeader, CompilesAsStrictC99AndCarriesTheSameDoubles) {
  if (RunCommand("command -v cc").exit_code != 0) GTEST_SKIP() << "no C compiler";
  for (bool full : {false, true}) {
    const RobotGainTable t = FixtureTable(full);
    TempDir dir("header");
    WriteText(dir / "gains.h", GainTableHeaderText(t, kHostileLeg));
    // Prints every entry of K with 17 digits: the same doubles as the table.
    WriteText(dir / "use.c",
              "#include <stdio.h>\n"
              "#include \"gains.h\"\n"
              "int main(void) {\n"
              "  int k, q;\n"
              "  printf(\"%d %d %d\\n\", VIC_GAIN_TABLE_ROWS, VIC_GAIN_TABLE_ENTRIES,\n"
              "         VIC_GAIN_TABLE_CERTIFIED);\n"
              "  for (k = 0; k < VIC_GAIN_TABLE_ROWS; ++k)\n"
              "    for (q = 0; q < VIC_GAIN_TABLE_ENTRIES; ++q)\n"
              "      printf(\"%.17g\\n\", vic_gain_table_K_N_per_m[k][q]);\n"
              "  return 0;\n"
              "}\n");
    const std::string build =
        "cc -std=c99 -Wall -Wextra -Werror -pedantic " + (dir / "use.c") + " -o " + (dir / "use");
    const testing::CommandResult b = RunCommand(build);
    ASSERT_EQ(b.exit_code, 0) << build << "\n" << b.out << b.err;
    const testing::CommandResult r = RunCommand(dir / "use");
    ASSERT_EQ(r.exit_code, 0) << r.err;
    std::istringstream in(r.out);
    int rows = 0, width = 0, certified = 0;
    in >> rows >> width >> certified;
    EXPECT_EQ(rows, t.rows());
    EXPECT_EQ(width, full ? 6 : 3);
    EXPECT_EQ(certified, 1);
    const auto entries = GainTableRowEntries(full);
    for (int k = 0; k < t.rows(); ++k) {
      for (const auto& [i, j] : entries) {
        std::string v;
        in >> v;
        EXPECT_EQ(std::strtod(v.c_str(), nullptr), t.K[k](i, j)) << "row " << k;
      }
    }
  }
}

TEST(GainTableHeader, ADamagedHeaderNamesTheDefineOrArray) {
  const std::string text = GainTableHeaderText(FixtureTable(false), "test leg");
  const auto parse = [](const std::string& h) {
    return [h] { ParseGainTableHeader(h, "gains.h"); };
  };
  ExpectInputError(
      parse(Edit(text, "#define VIC_GAIN_TABLE_ROWS 100", "#define VIC_GAIN_TABLE_ROWS 99")),
      {"gains.h", "vic_gain_table_H_kg", "expected 99 rows"}, "a wrong row count");
  ExpectInputError(
      parse(Edit(text, "#define VIC_GAIN_TABLE_ENTRIES 3", "#define VIC_GAIN_TABLE_ENTRIES 4")),
      {"gains.h", "VIC_GAIN_TABLE_ENTRIES", "3 or 6"}, "a wrong width");
  ExpectInputError(parse(Edit(text, "#define VIC_GAIN_TABLE_RATE_HZ ", "#define VIC_RATE ")),
                   {"gains.h", "VIC_GAIN_TABLE_RATE_HZ", "missing"}, "a missing #define");
}

}  // namespace
}  // namespace vic::io
