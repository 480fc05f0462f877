// Tests of the YAML helpers (io/yaml_util.h): typo suggestions and numbers
// that read back exactly.

#include "vic/io/yaml_util.h"

#include <gtest/gtest.h>
#include <unistd.h>
#include <yaml-cpp/yaml.h>

#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <limits>
#include <random>
#include <string>
#include <vector>

#include "vic/io/input_error.h"
#include "vic/limits.h"

namespace vic::io {
namespace {

TEST(YamlUtil, ClosestMatchSuggestsTyposOnly) {
  const std::vector<std::string> keys = {"stiffness_N_per_m", "height_m", "mass_kg"};
  EXPECT_EQ(ClosestMatch("stifness_N_per_m", keys), "stiffness_N_per_m");
  EXPECT_EQ(ClosestMatch("Height_m", keys), "height_m");
  EXPECT_EQ(ClosestMatch("mass", keys), "mass_kg");
  EXPECT_EQ(ClosestMatch("colour", keys), "");
}

TEST(YamlUtil, FormattedNumbersReadBackExactly) {
  for (double v : {0.15, 0.1 + 0.2, 1e-5, -0.482, 23.7, 1.0 / 3.0, 6.02214076e23, 0.0}) {
    EXPECT_EQ(std::strtod(FormatYamlNumber(v).c_str(), nullptr), v) << FormatYamlNumber(v);
  }
  EXPECT_EQ(FormatYamlNumber(0.15), "0.15");
  EXPECT_EQ(FormatYamlNumber(std::numeric_limits<double>::infinity()), ".inf");
}

// As a user types numbers: plain decimal where it is short (no "5e+02"
// for 500), mantissa and exponent for the very small and the very large,
// and never a bit lost: every spelling reads back as the same double,
// through yaml-cpp as through strtod.
TEST(YamlUtil, FormattedNumbersAreSpeltAsAUserTypesThem) {
  const std::pair<double, const char*> cases[] = {{500.0, "500"},
                                                  {20000.0, "20000"},
                                                  {0.15, "0.15"},
                                                  {-0.0002, "-0.0002"},
                                                  {1e-4, "0.0001"},
                                                  {1e-5, "1e-5"},
                                                  {2.5e20, "2.5e20"},
                                                  {1e15, "1000000000000000"},
                                                  {1e16, "1e16"},
                                                  {-3.0, "-3"},
                                                  {0.0, "0"},
                                                  {150.5, "150.5"},
                                                  {1.0 / 3.0, "0.3333333333333333"},
                                                  {6.02214076e23, "6.02214076e23"},
                                                  {5e-324, "5e-324"},
                                                  {0.1 + 0.2, "0.30000000000000004"}};
  for (const auto& [v, spelt] : cases) EXPECT_EQ(FormatYamlNumber(v), spelt) << v;
  std::mt19937_64 random(7);
  for (int i = 0; i < 20000; ++i) {
    double v;
    const std::uint64_t bits = random();
    std::memcpy(&v, &bits, sizeof v);
    if (!std::isfinite(v)) continue;
    const std::string text = FormatYamlNumber(v);
    EXPECT_EQ(std::strtod(text.c_str(), nullptr), v) << text;
    EXPECT_EQ(std::signbit(std::strtod(text.c_str(), nullptr)), std::signbit(v)) << text;
    if (i % 100 == 0) {
      EXPECT_EQ(YAML::Load(text).as<double>(), v) << text;
    }
  }
  for (double scale : {1e-6, 1e-3, 1.0, 1e3, 1e6, 1e12}) {  // typical decimals
    for (int k = 1; k < 200; ++k) {
      const double v = k * 0.37 * scale;
      EXPECT_EQ(std::strtod(FormatYamlNumber(v).c_str(), nullptr), v) << FormatYamlNumber(v);
    }
  }
}

// Each way an input file can be wrong has its own message (issue 9: a
// folder and /proc/self/mem were "an empty document", a symlink loop a raw
// filesystem error, /dev/zero a read without end).
class InputFiles : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = std::filesystem::temp_directory_path() /
           ("vic_yaml_util_" + std::to_string(::getpid()) + "_" +
            ::testing::UnitTest::GetInstance()->current_test_info()->name());
    std::filesystem::create_directories(dir_);
  }
  void TearDown() override { std::filesystem::remove_all(dir_); }
  // The message of the InputError LoadFile(path) throws ("" if none).
  static std::string LoadError(const std::string& path) {
    try {
      YamlNode::LoadFile(path);
    } catch (const InputError& e) {
      EXPECT_EQ(e.file(), path);
      return e.what();
    }
    ADD_FAILURE() << path << " loaded";
    return "";
  }
  std::filesystem::path dir_;
};

TEST_F(InputFiles, FoldersDevicesLoopsAndUnreadableFilesSayWhatTheyAre) {
  EXPECT_NE(LoadError(dir_.string()).find("is a folder, expected a file"), std::string::npos);
  EXPECT_NE(LoadError("/dev/zero").find("is a character device"), std::string::npos);
  const std::filesystem::path a = dir_ / "a.yaml", b = dir_ / "b.yaml";
  std::filesystem::create_symlink(b, a);
  std::filesystem::create_symlink(a, b);
  EXPECT_NE(LoadError(a.string()).find("symlink loop"), std::string::npos);
  EXPECT_NE(LoadError((dir_ / "none.yaml").string()).find("no such file"), std::string::npos);
  const std::string mem = LoadError("/proc/self/mem");
  EXPECT_NE(mem.find("cannot read the file"), std::string::npos) << mem;
}

TEST_F(InputFiles, AFileBeyondTheByteLimitIsRefused) {
  const std::filesystem::path big = dir_ / "big.yaml";
  {
    std::ofstream out(big);
    const std::string line = "# " + std::string(1022, 'x') + "\n";
    for (std::int64_t n = 0; n <= limits::kMaxYamlFileBytes; n += 1024) out << line;
  }
  EXPECT_NE(
      LoadError(big.string())
          .find("larger than the limit of " + std::to_string(limits::kMaxYamlFileBytes) + " bytes"),
      std::string::npos);
}

// Found by fuzz/schedule_yaml: yaml-cpp's LoadAll never returned on this
// malformed text (unclosed flow sequences); the loader must end with an
// InputError or a document, never hang.
TEST(YamlUtil, MalformedFlowSequencesDoNotHangTheLoader) {
  const std::string text =
      ", 1, 1], [[ [[1, 1, hao{nocstant: [3, 3, 3], sin: [[5, 1, 1], [[ [[1, 1, 1], 0],"
      "[0, 0, 0.5]]]}\n";
  // Not valid YAML: the loader must return (this test would time out
  // otherwise) with an InputError that names the file.
  try {
    YamlNode::LoadString(text, "fuzz.yaml");
    ADD_FAILURE() << "malformed YAML accepted";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("fuzz.yaml"), std::string::npos) << e.what();
  }
}

// A second document used to be dropped without a word.
TEST(YamlUtil, ASecondDocumentIsAnError) {
  try {
    YamlNode::LoadString("a: 1\n---\na: 2\n", "two.yaml");
    ADD_FAILURE() << "a second document was accepted";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("more than one YAML document"), std::string::npos)
        << e.what();
    EXPECT_NE(std::string(e.what()).find("line 2"), std::string::npos) << e.what();
  }
  // One document with its optional start marker is fine.
  EXPECT_TRUE(YamlNode::LoadString("---\na: 1\n", "one.yaml").IsMap());
}

TEST(YamlUtil, NumbersADoubleCannotHoldSaySo) {
  auto error = [](const std::string& text) {
    try {
      YamlNode::LoadString("v: " + text, "n.yaml").Required("v").Number("m");
    } catch (const InputError& e) {
      return std::string(e.what());
    }
    return std::string();
  };
  EXPECT_NE(error("1e-400").find("underflows a double"), std::string::npos) << error("1e-400");
  EXPECT_NE(error("1e400").find("out of range"), std::string::npos) << error("1e400");
  EXPECT_EQ(error("1e-300"), "");
}

}  // namespace
}  // namespace vic::io
