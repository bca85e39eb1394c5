// CsvWriter's rows read back as printf would have written them: doubles as %.17g (the text the
// recorded runs are compared on, byte for byte), integers as %lld / %llu, CSV quoting of text.
#include <gtest/gtest.h>

#include <unistd.h>
#include <cinttypes>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <limits>
#include <random>
#include <sstream>
#include <string>
#include <vector>

#include "components/wire/csv_writer.hpp"

namespace {

std::string printf_text(double value) {
  char text[64];
  std::snprintf(text, sizeof text, "%.17g", value);
  return text;
}

std::string temp_path(const char* name) {
  return (std::filesystem::temp_directory_path() /
          ("leanguard_" + std::to_string(::getpid()) + "_" + name))
      .string();
}

std::vector<std::string> read_lines(const std::string& path) {
  std::ifstream in(path);
  std::vector<std::string> lines;
  for (std::string line; std::getline(in, line);) lines.push_back(line);
  return lines;
}

}  // namespace

TEST(CsvWriter, DoublesAreWrittenAsPrintfWouldWithSeventeenDigits) {
  std::vector<double> values = {0.0,
                                -0.0,
                                1.0,
                                0.1,
                                -2.5e-7,
                                1e300,
                                std::numeric_limits<double>::denorm_min(),
                                std::numeric_limits<double>::min(),
                                std::numeric_limits<double>::max(),
                                -std::numeric_limits<double>::max(),
                                std::numeric_limits<double>::infinity(),
                                -std::numeric_limits<double>::infinity(),
                                std::numeric_limits<double>::quiet_NaN()};
  std::mt19937_64 random(20261215);
  std::uniform_int_distribution<std::uint64_t> bits;
  while (values.size() < 5000) {  // any bit pattern: every exponent, sign and mantissa
    const std::uint64_t b = bits(random);
    double v;
    std::memcpy(&v, &b, sizeof v);
    if (!std::isnan(v)) values.push_back(v);
  }
  const std::string path = temp_path("csv_doubles.csv");
  {
    leanguard::wire::CsvWriter csv(path);
    for (double v : values) csv.write_row([&](auto&& put) { put(std::string("x"), v); });
    EXPECT_EQ(csv.rows(), values.size());
  }
  const auto lines = read_lines(path);
  ASSERT_EQ(lines.size(), values.size());
  for (std::size_t i = 0; i < values.size(); ++i) {
    ASSERT_EQ(lines[i], printf_text(values[i])) << "value " << i;
    if (std::isfinite(values[i])) {
      const double back = std::strtod(lines[i].c_str(), nullptr);
      ASSERT_EQ(std::memcmp(&back, &values[i], sizeof back), 0)
          << lines[i] << " does not round-trip";
    }
  }
  std::filesystem::remove(path);
}

TEST(CsvWriter, IntegersBoolsAndTextInOneRow) {
  const std::string path = temp_path("csv_mixed.csv");
  {
    leanguard::wire::CsvWriter csv(path);
    csv.write_header_once([&](auto&& put) {
      put(std::string("a_s"), 0.0);
      put(std::string("b"), 0);
    });
    csv.write_header_once([&](auto&& put) { put(std::string("twice"), 0.0); });  // ignored
    csv.write_row([&](auto&& put) {
      put(std::string("i64"), std::numeric_limits<std::int64_t>::min());
      put(std::string("u64"), std::numeric_limits<std::uint64_t>::max());
      put(std::string("u32"), std::uint32_t{7});
      put(std::string("flag"), true);
      put(std::string("off"), false);
      put(std::string("plain"), std::string_view("MATCH_ON_MAP"));
      put(std::string("quoted"), std::string_view("say \"hi\", twice"));
      put(std::string("d"), 0.30000000000000004);
    });
  }
  char expected[256];
  std::snprintf(expected, sizeof expected, "%" PRId64 ",%" PRIu64 ",%u,1,0,MATCH_ON_MAP,%s,%.17g",
                std::numeric_limits<std::int64_t>::min(), std::numeric_limits<std::uint64_t>::max(),
                7u, "\"say \"\"hi\"\", twice\"", 0.30000000000000004);
  const auto lines = read_lines(path);
  ASSERT_EQ(lines.size(), 2u);
  EXPECT_EQ(lines[0], "a_s,b");
  EXPECT_EQ(lines[1], expected);
  std::filesystem::remove(path);
}
