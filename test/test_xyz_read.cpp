/*
 * pcl_gamma - gamma-neighborhood graph constriction for the Point Cloud Library
 * SPDX-License-Identifier: BSD-3-Clause
 */
// readXyz and parseXyz read a number where strtod would, the same number:
// checked against a reader of this test's own, line by line with strtod,
// on awkward lines and on many random ones, whole and through a stream
// (which reads in blocks).

#include <pcl_gamma/xyz_io.h>

#include <gtest/gtest.h>

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <random>
#include <sstream>
#include <string>
#include <vector>

namespace
{

/** The reference: getline, then strtod three times on the line as a C string. */
bool
referenceRead(const std::string& text, std::vector<double>& xyz, std::string& error)
{
  xyz.clear();
  std::istringstream in(text);
  std::string line;
  for (std::size_t line_no = 1; std::getline(in, line); ++line_no) {
    const char* s = line.c_str();
    while (*s == ' ' || *s == '\t' || *s == '\r')
      ++s;
    if (*s == '\0' || *s == '#')
      continue;
    for (int k = 0; k < 3; ++k) {
      char* end = nullptr;
      errno = 0;
      const double value = std::strtod(s, &end);
      if (end == s || (errno == ERANGE && std::fabs(value) == HUGE_VAL)) {
        error = "f:" + std::to_string(line_no) + ": expected three numbers";
        xyz.clear();
        return false;
      }
      xyz.push_back(value);
      s = end;
    }
  }
  return true;
}

bool
sameBits(const std::vector<double>& a, const std::vector<double>& b)
{
  return a.size() == b.size() &&
         (a.empty() || std::memcmp(a.data(), b.data(), a.size() * sizeof(double)) == 0);
}

void
expectLikeStrtod(const std::string& text)
{
  std::vector<double> want, got, streamed;
  std::string want_error, got_error, stream_error;
  const bool want_ok = referenceRead(text, want, want_error);
  const bool got_ok = pcl_gamma::parseXyz(text.data(), text.size(), "f", got, &got_error);
  std::istringstream in(text);
  const bool stream_ok = pcl_gamma::readXyz(in, "f", streamed, &stream_error);
  const std::string shown = text.size() < 200 ? text : text.substr(0, 200) + "...";
  ASSERT_EQ(want_ok, got_ok) << shown;
  ASSERT_EQ(want_ok, stream_ok) << shown;
  if (!want_ok) {
    EXPECT_EQ(want_error, got_error) << shown;
    EXPECT_EQ(want_error, stream_error) << shown;
    EXPECT_TRUE(got.empty());
    return;
  }
  EXPECT_TRUE(sameBits(want, got)) << shown;
  EXPECT_TRUE(sameBits(want, streamed)) << shown;
}

} // namespace

TEST(XyzRead, AwkwardLinesLikeStrtod)
{
  const char* const cases[] = {
      "1 2 3\n",
      "1 2 3",                       // no newline at the end
      "1 2 3\n\n   \n\t\r\n4 5 6\n", // blank lines
      "# comment\n 1 2 3 # more\n",
      "1,2,3\n",               // commas: not numbers
      "1 2\n3 4 5\n",          // a short line: strtod must not read on
      "+1 -2 +3e0\n",          // '+' is for strtod only
      "0x10 0x1p-3 -0X.8p1\n", // hexadecimal, which from_chars does not read
      "1e400 0 0\n",           // overflow: an error
      "1e-400 4e-320 -0\n",    // underflow and subnormals are kept
      "nan inf -infinity\n",   // read as such
      "NaN(123) INF 1\n",
      "1.5.3 2 3\n", // the first number stops at the second dot
      "1 2 3abc\n",  // junk after the third is ignored
      "1abc 2 3\n",  // junk before it is not
      "\v1 2 3\n",   // a blank that only strtod skips
      "1\v2\f3\n",
      "1 2 3\r\n4 5 6\r\n", // CRLF
      "  .5 -.5 5.\n",
      "1e 2 3\n", // an exponent without digits
      "0000000000000000000000000001.0000000000000000000000000001 2 3\n",
      "1.7976931348623157e308 2.2250738585072014e-308 4.9406564584124654e-324\n",
      "0.1000000000000000055511151231257827021181583404541015625 1 1\n",
  };
  for (const char* text : cases)
    expectLikeStrtod(text);
  // Embedded NULs end a line's text.
  expectLikeStrtod(std::string("1 2 3\0 junk\n4 5 6\n", 19));
  expectLikeStrtod(std::string("\0\n1 2 3\n", 8));
  expectLikeStrtod(std::string("1 2\0 3\n", 7));
}

TEST(XyzRead, RandomLinesLikeStrtod)
{
  const char* const tokens[] = {"1",  "-2.5", "3e7", "+4",   "0x1A", "1e-320", "1e999", " ",
                                "\t", "\v",   "\r",  "#",    "nan",  "inf",    ".",     "e",
                                "-",  "12.",  ".75", "1e+5", "x",    ",",      "0",     "-0"};
  std::mt19937 rng(7);
  std::uniform_int_distribution<int> pick(0, int(sizeof tokens / sizeof *tokens) - 1);
  std::uniform_int_distribution<int> length(0, 9);
  for (int trial = 0; trial < 2000; ++trial) {
    std::string text;
    const int lines = 1 + trial % 5;
    for (int l = 0; l < lines; ++l) {
      for (int t = length(rng); t > 0; --t) {
        text += tokens[pick(rng)];
        if (rng() % 2)
          text += ' ';
      }
      if (l + 1 < lines || rng() % 2)
        text += '\n';
    }
    expectLikeStrtod(text);
    if (::testing::Test::HasFatalFailure())
      return;
  }
}

TEST(XyzRead, LinesAcrossTheStreamsBlocks)
{
  // Over 2 MB with lines of every length mod the block: some cross the
  // boundaries of the 1 MiB blocks readXyz(istream) reads.
  std::string text;
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> u(-1e3, 1e3);
  char line[128];
  while (text.size() < (std::size_t(5) << 19)) {
    std::snprintf(line, sizeof line, "%.17g %.9g %.3g\n", u(rng), u(rng), u(rng));
    text += line;
  }
  expectLikeStrtod(text);
  // An error far down names its line.
  const std::size_t lines = std::size_t(std::count(text.begin(), text.end(), '\n'));
  text += "1 2\n";
  std::vector<double> xyz;
  std::string error;
  std::istringstream in(text);
  EXPECT_FALSE(pcl_gamma::readXyz(in, "f", xyz, &error));
  EXPECT_EQ(error, "f:" + std::to_string(lines + 1) + ": expected three numbers");
  EXPECT_TRUE(xyz.empty());
}
