// The trace's risk and warning cells: every double read back gives the same bits, enums by their
// IDL names, and the empty-cell rules of trace_columns.hpp.
#include <gtest/gtest.h>

#include <bit>
#include <cmath>
#include <cstdlib>
#include <limits>
#include <random>

#include "components/wire/trace_columns.hpp"

namespace msg = leanguard::msg;
using leanguard::wire::format_double;

TEST(TraceColumns, DoublesReadBackBitForBit) {
  std::mt19937_64 random(2014);
  for (int i = 0; i < 100000; ++i) {
    const double value = std::bit_cast<double>(random());
    if (!std::isfinite(value)) continue;
    const double parsed = std::strtod(format_double(value).c_str(), nullptr);
    ASSERT_EQ(std::bit_cast<std::uint64_t>(parsed), std::bit_cast<std::uint64_t>(value))
        << format_double(value);
  }
  EXPECT_EQ(format_double(-0.0), "-0");
  EXPECT_EQ(format_double(0.1), "0.10000000000000001");
}

TEST(TraceColumns, RiskCellsFollowTheEmptyCellRules) {
  msg::RiskAssessment a;
  a.status(msg::RISK_NO_ADMISSIBLE_LEAN);
  a.horizon_status(msg::HORIZON_OK);
  a.phi_equ_rad(-0.25);
  a.exceedance_ahead(false);
  a.exceed_distance_m(12.0);
  a.peak_util(0.5);
  a.safe_speed_mps(20.0);
  const auto names = leanguard::wire::risk_column_names();
  auto cells = leanguard::wire::risk_cells(a);
  ASSERT_EQ(cells.size(), names.size());
  const auto cell = [&](const std::vector<std::string>& c, const std::string& name) {
    for (std::size_t i = 0; i < names.size(); ++i) {
      if (names[i] == name) return c[i];
    }
    ADD_FAILURE() << "no column " << name;
    return std::string();
  };
  EXPECT_EQ(cell(cells, "risk_status"), "RISK_NO_ADMISSIBLE_LEAN");
  EXPECT_EQ(cell(cells, "phi_equ_rad"), "-0.25");
  EXPECT_EQ(cell(cells, "preview_exceed_distance_m"), "");  // no exceedance ahead
  EXPECT_EQ(cell(cells, "preview_peak_util"), "0.5");
  EXPECT_EQ(cell(cells, "safe_speed_mps"), "20");

  a.exceedance_ahead(true);
  a.horizon_status(msg::HORIZON_MISSING);
  cells = leanguard::wire::risk_cells(a);
  EXPECT_EQ(cell(cells, "preview_exceed_distance_m"), "12");
  EXPECT_EQ(cell(cells, "safe_speed_mps"), "");  // nothing known ahead
  EXPECT_EQ(cell(cells, "required_decel_mps2"), "");

  // The hazard's cells only with a hazard ahead.
  a.envelope_medium_mps(17.25);
  a.hazard_safe_speed_mps(15.0);
  cells = leanguard::wire::risk_cells(a);
  EXPECT_EQ(cell(cells, "envelope_medium_mps"), "");
  EXPECT_EQ(cell(cells, "hazard_safe_speed_mps"), "");
  a.hazard_ahead(true);
  cells = leanguard::wire::risk_cells(a);
  EXPECT_EQ(cell(cells, "envelope_medium_mps"), "17.25");
  EXPECT_EQ(cell(cells, "hazard_safe_speed_mps"), "15");
}

TEST(TraceColumns, WarningCells) {
  msg::RiderWarning w;
  w.level(msg::WARNING_STRONG);
  w.cause(msg::CAUSE_CURVE_AHEAD);
  w.recommended_speed_mps(13.5);
  w.hazard_end_distance_m(40.0);
  // No recommendation: no number, whatever the field holds.
  auto cells = leanguard::wire::warning_cells(w);
  ASSERT_EQ(cells.size(), leanguard::wire::warning_column_names().size());
  EXPECT_EQ(cells[0], "WARNING_STRONG");
  EXPECT_EQ(cells[1], "CAUSE_CURVE_AHEAD");
  EXPECT_EQ(cells[2], "");
  EXPECT_EQ(cells[6], "");
  w.has_recommendation(true);
  cells = leanguard::wire::warning_cells(w);
  EXPECT_EQ(cells[2], "13.5");
  EXPECT_EQ(leanguard::wire::warning_column_names()[6], "warning_hazard_end_distance_m");
  EXPECT_EQ(cells[6], "40");
}
