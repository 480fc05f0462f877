// Tests of the one number formatter (src/vic/format_number.h): the default
// prints what `std::ostream << v` prints, infinities read the same whatever
// the format, and FormatExact reads back as the same double.

#include "vic/format_number.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>
#include <limits>
#include <random>
#include <sstream>
#include <string>

namespace vic {
namespace {

TEST(FormatNumber, DefaultPrintsWhatAStreamPrints) {
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> mantissa(-10.0, 10.0);
  std::uniform_int_distribution<int> exponent(-40, 40);
  for (int k = 0; k < 1000; ++k) {
    const double v = mantissa(rng) * std::pow(10.0, exponent(rng));
    std::ostringstream o;
    o << v;
    EXPECT_EQ(FormatNumber(v), o.str()) << "v = " << v;
  }
  for (double v : {0.0, 1.0, -2.5, 1e-300, 123456789.0, 0.1 + 0.2}) {
    std::ostringstream o;
    o << v;
    EXPECT_EQ(FormatNumber(v), o.str());
  }
}

TEST(FormatNumber, TheFormatIsAppliedToFiniteValues) {
  EXPECT_EQ(FormatNumber(3.14159, "%.3g"), "3.14");
  EXPECT_EQ(FormatNumber(0.5, "%+.2e"), "+5.00e-01");
  EXPECT_EQ(FormatNumber(2.0, "%6.1f"), "   2.0");
}

TEST(FormatNumber, InfinitiesReadTheSameWhateverTheFormat) {
  const double inf = std::numeric_limits<double>::infinity();
  for (const char* format : {"%.6g", "%+.4e", "%12.5g", "%.17g"}) {
    EXPECT_EQ(FormatNumber(inf, format), "inf") << format;
    EXPECT_EQ(FormatNumber(-inf, format), "-inf") << format;
  }
}

TEST(FormatNumber, FormatExactReadsBackAsTheSameDouble) {
  std::mt19937_64 rng(11);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  std::uniform_int_distribution<int> exponent(-300, 300);
  for (int k = 0; k < 2000; ++k) {
    const double v = std::ldexp(u(rng), exponent(rng));
    const std::string text = FormatExact(v);
    EXPECT_EQ(std::strtod(text.c_str(), nullptr), v) << text;
    // And beyond FormatNumber's 6 digits it is the shortest: one
    // significant digit fewer does not read back.
    const std::string mantissa = text.substr(0, text.find('e'));
    std::size_t first = mantissa.find_first_not_of("-0.");
    int digits = 0;
    for (std::size_t i = first; i < mantissa.size(); ++i)
      digits += mantissa[i] >= '0' && mantissa[i] <= '9';
    if (digits > 6) {
      char shorter[320];
      std::snprintf(shorter, sizeof shorter, "%.*g", digits - 1, v);
      EXPECT_NE(std::strtod(shorter, nullptr), v) << text << " -> " << shorter;
    }
  }
  EXPECT_EQ(FormatExact(333.3), "333.3");
  EXPECT_EQ(FormatExact(0.1), "0.1");
  EXPECT_EQ(FormatExact(500.0), "500");
  EXPECT_EQ(FormatExact(-2.5e-300), "-2.5e-300");
  // And a value the default rounds does not survive it (the test can fail).
  const double third = 1.0 / 3.0;
  EXPECT_NE(std::strtod(FormatNumber(third).c_str(), nullptr), third);
  EXPECT_EQ(std::strtod(FormatExact(third).c_str(), nullptr), third);
}

}  // namespace
}  // namespace vic
