// RiskAssessment as warning_arbiter takes it: deserialized, then WarningArbiterCore's
// on_assessment (conversion, enum and field checks, and the decision on an accepted sample).
#include "components/arbiter/arbiter_config.hpp"
#include "components/warning_arbiter/warning_arbiter_core.hpp"
#include "tests/fuzz/wire_fuzz_support.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  namespace lg = leanguard;
  return lg::fuzz::fuzz_payload<lg::msg::RiskAssessment>(
      data, size, [](const lg::msg::RiskAssessment& assessment) {
        for (const bool lockstep : {true, false}) {
          lg::warning_arbiter::WarningArbiterCore core(
              lg::warning_arbiter::core_config(lg::arbiter::ArbiterNodeConfig{}, lockstep));
          lg::warning_arbiter::AssessmentOutcome outcome;
          core.on_assessment(assessment, 1'000'000'000, outcome);
        }
      });
}
