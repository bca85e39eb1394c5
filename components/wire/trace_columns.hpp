#pragma once
// The risk and warning columns of trace.csv, formatted from the wire samples: the rows of the
// field tables that have a trace cell (components/fields/risk_assessment.hpp and
// rider_warning.hpp name each column, its position and when it is empty). The batch runner builds
// the very same wire samples in-process (through the nodes' own cores and conversions) and a
// distributed run's merged trace reads them back from the recorder's CSVs; both format them here,
// so a lockstep run and a batch run can be compared byte for byte.
//
// Cells: doubles as %.17g; enums as their IDL names (RISK_OK, WARNING_STRONG, CAUSE_CURVE_AHEAD);
// an empty cell where there is nothing to say:
//   preview_exceed_distance_m, preview_exceed_time_s   empty unless an exceedance lies ahead
//   preview_peak_util, safe_speed_mps, required_decel_mps2
//                                                       empty when no usable horizon
//                                                       (MISSING/STALE)
//   hazard_*, envelope_*                                empty unless a hazard lies ahead
//   recommended_speed_mps, warning_hazard_*             empty unless the warning recommends
//                                                       (has_recommendation): never a number
//                                                       the rider is not told

#include <string>
#include <vector>

#include "leanguard_idl/RiderWarning.h"
#include "leanguard_idl/RiskAssessment.h"

namespace leanguard::wire {

// "%.17g": enough digits to read back the same double.
std::string format_double(double value);

const std::vector<std::string>& risk_column_names();
std::vector<std::string> risk_cells(const msg::RiskAssessment& assessment);

const std::vector<std::string>& warning_column_names();
std::vector<std::string> warning_cells(const msg::RiderWarning& warning);

}  // namespace leanguard::wire
