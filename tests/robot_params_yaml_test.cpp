// Tests of io/robot_params_yaml.h: the robot parameter file reads back as
// the table it was written from, bit for bit, diagonal or full, certified
// or not; the status is stated; a damaged file names the field.

#include "vic/io/robot_params_yaml.h"

#include <gtest/gtest.h>

#include <string>

#include "gain_table_fixture.h"
#include "io_test_support.h"
#include "vic/io/input_error.h"

namespace vic::io {
namespace {

using vic::testing::Edit;
using vic::testing::ExpectInputError;
using vic::testing::ExpectSameTable;
using vic::testing::FixtureTable;

TEST(RobotParamsYaml, RoundTripsBitForBit) {
  for (bool full : {false, true}) {
    for (bool certified : {true, false}) {
      const RobotGainTable t = FixtureTable(full, certified);
      const std::string text = RobotParamsYamlText(t, "test leg");
      ExpectSameTable(ParseRobotParamsYaml(text, "params.yaml"), t);
      EXPECT_NE(text.find(certified ? "certified: true" : "certified: false"), std::string::npos);
      if (!certified) {
        EXPECT_NE(text.find("NOT CERTIFIED"), std::string::npos);
      }
    }
  }
}

TEST(RobotParamsYaml, ADamagedFileNamesTheField) {
  const std::string text = RobotParamsYamlText(FixtureTable(false), "test leg");
  const auto parse = [](const std::string& t) {
    return [t] { ParseRobotParamsYaml(t, "params.yaml"); };
  };
  ExpectInputError(parse(Edit(text, "rows: 100", "rows: 99")), {"params.yaml", "rows"},
                   "rows that are not rate x period");
  ExpectInputError(parse(Edit(text, "format_version: 1", "format_version: 2")),
                   {"params.yaml", "format_version"}, "an unknown format version");
  ExpectInputError(parse(Edit(text, "entries: diagonal", "entries: full")),
                   {"params.yaml", "H_kg", "expected 6 entries"}, "rows of the wrong width");
  ExpectInputError(parse(Edit(text, "alpha_per_s:", "alpha:")), {"params.yaml", "alpha"},
                   "a renamed key");
}

}  // namespace
}  // namespace vic::io
