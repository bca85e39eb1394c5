// The warning_arbiter node's core (components/warning_arbiter/warning_arbiter_core.hpp): what it
// publishes, when, and with which header. The decisions themselves are the arbiter library's
// (tests/unit/arbiter); here a second, independent arbiter::Arbiter fed the same inputs says
// what each decision is, and the node's rules are checked against their definitions: realtime
// publishes exactly when what the rider is told (level, cause, reason, advice) differs from what
// was last published; lockstep publishes every decision, then supervision's changes at the
// newest simulation time; a heartbeat comes once nothing was published for a period, and no
// later than one wake-up after; a vehicle whose assessments stop turns UNAVAILABLE after the
// risk deadline.
#include "components/warning_arbiter/warning_arbiter_core.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <limits>
#include <set>
#include <stdexcept>
#include <vector>

#include "components/warning_arbiter/arbiter_wire.hpp"
#include "tests/unit/arbiter/arbiter_test_support.hpp"

namespace leanguard::warning_arbiter {
namespace {

constexpr std::int64_t kMs = 1'000'000;
constexpr std::int64_t kPeriodNs = 10 * kMs;  // assessments at 100 Hz

using arbiter_test::calm;

// A hazard whose LOW envelope (19 m/s) the speed (20 m/s) exceeds: LOW with the advice to get
// down to safe_mps.
arbiter::Assessment hazard(std::uint64_t seq, double safe_mps) {
  arbiter::Assessment a = arbiter_test::with_envelopes(calm(seq), 19.0, 20.0, 20.0);
  a.hazard_safe_speed_mps = safe_mps;
  return a;
}

// The wire sample, with provenance stamps that identify it: the state's publication at
// seq ms, the assessment's 1 ms later.
msg::RiskAssessment wire(const arbiter::Assessment& a) {
  msg::RiskAssessment m;
  arbiter_wire::to_risk_assessment(a, m);
  m.header().source_stamp().monotonic_ns(static_cast<std::int64_t>(a.seq) * kMs);
  m.header().source_stamp().realtime_ns(static_cast<std::int64_t>(a.seq) * kMs + 7);
  m.header().publish_stamp().monotonic_ns(static_cast<std::int64_t>(a.seq + 1) * kMs);
  return m;
}

CoreConfig config(bool lockstep) {
  CoreConfig c;
  c.lockstep = lockstep;
  c.heartbeat_period_s = 0.1;
  c.arbiter.supervision.risk_deadline_s = 0.1;
  c.arbiter.supervision.state_deadline_s = 0.2;
  return c;
}

// What the rider is told, field by field (the definition of "a change").
bool tells_the_same(const arbiter::Warning& a, const arbiter::Warning& b) {
  return a.level == b.level && a.cause == b.cause && a.reason == b.reason &&
         a.has_recommendation == b.has_recommendation &&
         a.recommended_speed_mps == b.recommended_speed_mps;
}

void expect_header_of(const msg::RiderWarning& m, const msg::RiskAssessment& source) {
  EXPECT_EQ(m.header().source_seq(), source.header().source_seq());
  EXPECT_EQ(m.header().source_stamp().monotonic_ns(),
            source.header().source_stamp().monotonic_ns());
  EXPECT_EQ(m.header().source_stamp().realtime_ns(), source.header().source_stamp().realtime_ns());
  EXPECT_EQ(m.header().source_stamp().sim_time_s(), source.header().source_stamp().sim_time_s());
}

TEST(WarningArbiterCore, RealtimePublishesExactlyWhenWhatTheRiderIsToldChanges) {
  const CoreConfig c = config(false);
  WarningArbiterCore core(c);
  arbiter::Arbiter reference(c.arbiter);
  // Calm, then LOW on the present utilization, then a hazard with advice, a lower safe speed
  // (new advice), and calm again (de-escalation after the hold).
  std::vector<arbiter::Assessment> inputs;
  for (std::uint64_t k = 1; k <= 400; ++k) {
    arbiter::Assessment a = calm(k);
    if (k > 50 && k <= 100) a.util_now_front = 0.65;
    if (k > 100 && k <= 150) a = hazard(k, 15.0);
    if (k > 150 && k <= 200) a = hazard(k, 14.0);
    inputs.push_back(a);
  }
  AssessmentOutcome out;
  arbiter::Warning last_published;
  bool any_published = false;
  std::set<std::uint64_t> published_seqs;
  for (const arbiter::Assessment& a : inputs) {
    const std::int64_t now_ns = static_cast<std::int64_t>(a.seq) * kPeriodNs;
    const msg::RiskAssessment in = wire(a);
    core.on_assessment(in, now_ns, out);
    ASSERT_FALSE(out.dropped());
    // Realtime decides on the clock it is given, not on the simulation time.
    const arbiter::Warning expected = reference.decide(a, static_cast<double>(now_ns) * 1e-9);
    EXPECT_TRUE(tells_the_same(out.decision, expected)) << "seq " << a.seq;
    const bool change = !any_published || !tells_the_same(expected, last_published);
    ASSERT_EQ(out.decision_published(), change) << "seq " << a.seq;
    ASSERT_EQ(out.publications.size(), change ? 1u : 0u) << "seq " << a.seq;
    if (!change) continue;
    const Publication& p = out.publications.front();
    EXPECT_EQ(p.kind, PublicationKind::kDecision);
    EXPECT_FALSE(p.message.heartbeat());
    EXPECT_EQ(static_cast<int>(p.message.level()), static_cast<int>(expected.level));
    EXPECT_EQ(p.message.has_recommendation(), expected.has_recommendation);
    EXPECT_EQ(p.message.recommended_speed_mps(), expected.recommended_speed_mps);
    expect_header_of(p.message, in);
    EXPECT_EQ(p.message.header().publish_stamp().sim_time_s(), a.source_stamp.sim_time_s);
    last_published = expected;
    any_published = true;
    published_seqs.insert(a.seq);
  }
  // The first decision, the escalation to LOW, the advice and the new advice come at once.
  for (std::uint64_t seq : {1u, 51u, 101u, 151u}) EXPECT_TRUE(published_seqs.count(seq)) << seq;
  // ... and a level held unchanged is not repeated.
  EXPECT_LT(published_seqs.size(), 10u);
}

TEST(WarningArbiterCore, LockstepPublishesEveryDecisionThenSupervisionAtTheNewestSimTime) {
  WarningArbiterCore core(config(true));
  AssessmentOutcome out;
  msg::RiskAssessment last_of_vehicle_2;
  // Both vehicles to sim time 0.50 s; then vehicle 1 alone. Vehicle 2's last assessment is
  // 0.50 s old at sim time 0.50 + risk_deadline (0.1 s): UNAVAILABLE at the first vehicle-1
  // assessment past that, sim time 0.61 s (seq 61), whatever the wall clock says.
  for (std::uint64_t k = 1; k <= 80; ++k) {
    const std::int64_t wall_ns = 5'000 * kMs + static_cast<std::int64_t>(k);  // nearly frozen
    if (k <= 50) {
      last_of_vehicle_2 = wire(calm(k, 2));
      core.on_assessment(last_of_vehicle_2, wall_ns, out);
      ASSERT_EQ(out.publications.size(), 1u);
    }
    const msg::RiskAssessment in = wire(calm(k, 1));
    core.on_assessment(in, wall_ns, out);
    ASSERT_TRUE(out.decision_published()) << "seq " << k;  // unchanged, published anyway
    expect_header_of(out.publications.front().message, in);
    if (k != 61) {
      EXPECT_EQ(out.publications.size(), 1u) << "seq " << k;
      continue;
    }
    ASSERT_EQ(out.publications.size(), 2u);
    const Publication& change = out.publications[1];
    EXPECT_EQ(change.kind, PublicationKind::kChange);
    EXPECT_EQ(change.message.vehicle_id(), 2u);
    EXPECT_EQ(change.message.level(), msg::WARNING_UNAVAILABLE);
    EXPECT_EQ(change.message.unavailable_reason(), msg::REASON_RISK_MISSING);
    expect_header_of(change.message, last_of_vehicle_2);  // vehicle 2's newest decided on
  }
  // Lockstep ticks publish nothing, however long the wall clock stands still: no supervision
  // (a stalled simulation is not a warning) and no heartbeat (every decision is published).
  std::vector<Publication> periodic;
  core.on_tick(3'600'000 * kMs, periodic);
  EXPECT_TRUE(periodic.empty());
}

// The node sleeps until next_due_ns: woken there, a heartbeat goes out exactly one period after
// the last publication; woken a nanosecond before (any earlier wake-up), nothing does.
TEST(WarningArbiterCore, HeartbeatsComeAtTheInstantNextDueNames) {
  CoreConfig c = config(false);
  c.heartbeat_period_s = 0.1;
  c.arbiter.supervision.risk_deadline_s = 30.0;  // no supervision change in this test
  c.arbiter.supervision.state_deadline_s = 30.0;
  WarningArbiterCore core(c);
  const std::int64_t period_ns = 100 * kMs;
  std::vector<Publication> periodic;
  EXPECT_EQ(core.next_due_ns(), WarningArbiterCore::kNothingDue);  // no vehicle: nothing due

  AssessmentOutcome out;
  const std::int64_t start_ns = 1'000 * kMs;
  core.on_assessment(wire(calm(1)), start_ns, out);
  ASSERT_TRUE(out.decision_published());
  EXPECT_LE(core.earliest_due_after_input_ns(start_ns), core.next_due_ns());
  std::int64_t last_sent_ns = start_ns;
  int heartbeats = 0;
  while (last_sent_ns < start_ns + 2'000 * kMs) {
    const std::int64_t due_ns = core.next_due_ns();
    EXPECT_EQ(due_ns, last_sent_ns + period_ns);
    core.on_tick(due_ns - 1, periodic);
    EXPECT_TRUE(periodic.empty());
    core.on_tick(due_ns, periodic);
    ASSERT_EQ(periodic.size(), 1u);
    EXPECT_EQ(periodic[0].kind, PublicationKind::kHeartbeat);
    EXPECT_TRUE(periodic[0].message.heartbeat());
    EXPECT_EQ(periodic[0].message.level(), msg::WARNING_NONE);
    EXPECT_EQ(periodic[0].message.header().source_seq(), 1u);
    last_sent_ns = due_ns;
    ++heartbeats;
  }
  EXPECT_EQ(heartbeats, 20);
  // A decision that is published restarts the period: no heartbeat right after it.
  const std::int64_t later_ns = last_sent_ns + period_ns / 2;
  arbiter::Assessment low = calm(2);
  low.util_now_front = 0.65;
  core.on_assessment(wire(low), later_ns, out);
  ASSERT_TRUE(out.decision_published());
  EXPECT_EQ(core.next_due_ns(), later_ns + period_ns);
  core.on_tick(later_ns + period_ns - 1, periodic);
  EXPECT_TRUE(periodic.empty());
  core.on_tick(later_ns + period_ns, periodic);
  ASSERT_EQ(periodic.size(), 1u);
  EXPECT_EQ(periodic[0].message.level(), msg::WARNING_LOW);
}

// The risk deadline, then the idle expiry, each the next due instant in turn: woken there,
// on_tick does what it says, and woken before, nothing; then nothing is due until an input
// comes. Lockstep is never due. (The arbiter's own deadlines: tests/unit/arbiter.)
TEST(WarningArbiterCore, NextDueNamesEachDeadlineAndNothingOnceTheyAllPassed) {
  CoreConfig c = config(false);  // risk deadline 0.1 s
  c.heartbeat_period_s = 10.0;   // out of the way
  c.vehicles.idle_expiry_s = 1.0;
  WarningArbiterCore core(c);
  AssessmentOutcome out;
  const std::int64_t t0_ns = 1'000 * kMs;
  core.on_assessment(wire(calm(5)), t0_ns, out);
  EXPECT_LE(core.earliest_due_after_input_ns(t0_ns), core.next_due_ns());
  std::vector<Publication> periodic;
  std::int64_t due_ns = core.next_due_ns();
  EXPECT_GT(due_ns, t0_ns + 100 * kMs);  // just past the deadline
  EXPECT_LT(due_ns, t0_ns + 101 * kMs);
  core.on_tick(t0_ns + 99 * kMs, periodic);
  EXPECT_TRUE(periodic.empty());
  core.on_tick(due_ns, periodic);
  ASSERT_EQ(periodic.size(), 1u);
  EXPECT_EQ(periodic[0].message.unavailable_reason(), msg::REASON_RISK_MISSING);
  EXPECT_EQ(core.unavailable_count(), 1u);
  // Nothing more can change; the idle expiry is left (the heartbeat is 10 s away).
  due_ns = core.next_due_ns();
  EXPECT_EQ(due_ns, t0_ns + 1'000 * kMs + 1);
  core.on_tick(due_ns - 1, periodic);
  EXPECT_EQ(core.vehicle_count(), 1u);
  core.on_tick(due_ns, periodic);
  EXPECT_EQ(core.vehicle_count(), 0u);
  EXPECT_EQ(core.unavailable_count(), 0u);
  EXPECT_EQ(core.next_due_ns(), WarningArbiterCore::kNothingDue);

  WarningArbiterCore lockstep(config(true));
  lockstep.on_assessment(wire(calm(5)), t0_ns, out);
  EXPECT_EQ(lockstep.next_due_ns(), WarningArbiterCore::kNothingDue);
  EXPECT_EQ(lockstep.earliest_due_after_input_ns(t0_ns), WarningArbiterCore::kNothingDue);
}

TEST(WarningArbiterCore, StaleInputTurnsUnavailableAfterTheRiskDeadlineAndRecovers) {
  WarningArbiterCore core(config(false));  // risk deadline 0.1 s
  AssessmentOutcome out;
  const std::int64_t t0_ns = 1'000 * kMs;
  const msg::RiskAssessment last = wire(calm(7));
  core.on_assessment(last, t0_ns, out);
  std::vector<Publication> periodic;
  core.on_tick(t0_ns + 99 * kMs, periodic);  // within the deadline
  EXPECT_TRUE(periodic.empty());
  core.on_tick(t0_ns + 101 * kMs, periodic);
  ASSERT_EQ(periodic.size(), 1u);
  EXPECT_EQ(periodic[0].kind, PublicationKind::kChange);
  EXPECT_EQ(periodic[0].message.level(), msg::WARNING_UNAVAILABLE);
  EXPECT_EQ(periodic[0].message.unavailable_reason(), msg::REASON_RISK_MISSING);
  EXPECT_FALSE(periodic[0].message.heartbeat());
  expect_header_of(periodic[0].message, last);
  core.on_tick(t0_ns + 150 * kMs, periodic);  // reported once, not again
  EXPECT_TRUE(periodic.empty());
  // Assessments return: published at once (a change), available again.
  core.on_assessment(wire(calm(8)), t0_ns + 160 * kMs, out);
  ASSERT_TRUE(out.decision_published());
  EXPECT_EQ(out.publications.front().message.level(), msg::WARNING_NONE);
  EXPECT_EQ(out.publications.front().message.unavailable_reason(), msg::REASON_NONE);
}

TEST(WarningArbiterCore, AVehicleWhoseStatesComeButNoAssessmentIsToldUnavailable) {
  CoreConfig c = config(false);  // risk deadline 0.1 s
  c.report_unserved = true;
  WarningArbiterCore core(c);
  std::vector<Publication> out, periodic;
  const std::int64_t t0_ns = 1'000 * kMs;
  msg::SampleHeader state;
  state.source_seq(1);
  state.source_incarnation(0x51);
  state.publish_stamp().sim_time_s(0.005);
  // Vehicle 3: states, never an assessment (no shard serves it). Vehicle 1: states and an
  // assessment within the deadline (served).
  for (int k = 0; k < 30; ++k) {
    state.source_seq(static_cast<std::uint64_t>(k + 1));
    core.on_state(3, state, t0_ns + k * 5 * kMs, out);
    EXPECT_TRUE(out.empty());
    core.on_state(1, state, t0_ns + k * 5 * kMs, out);
  }
  AssessmentOutcome decided;
  core.on_assessment(wire(calm(1)), t0_ns + 50 * kMs, decided);
  core.on_tick(t0_ns + 99 * kMs, periodic);  // within the deadline of vehicle 3's first state
  for (const Publication& p : periodic) EXPECT_NE(p.message.vehicle_id(), 3u);
  core.on_tick(t0_ns + 101 * kMs, periodic);
  std::vector<const Publication*> for_3;
  for (const Publication& p : periodic) {
    if (p.message.vehicle_id() == 3) for_3.push_back(&p);
    EXPECT_NE(p.message.vehicle_id(), 1u);  // vehicle 1 is assessed: nothing changes for it
  }
  ASSERT_EQ(for_3.size(), 1u);
  EXPECT_EQ(for_3[0]->kind, PublicationKind::kChange);
  EXPECT_EQ(for_3[0]->message.level(), msg::WARNING_UNAVAILABLE);
  EXPECT_EQ(for_3[0]->message.unavailable_reason(), msg::REASON_RISK_MISSING);
  EXPECT_EQ(for_3[0]->message.header().source_incarnation(), 0x51u);  // names its first state
  core.on_tick(t0_ns + 140 * kMs, periodic);  // told once; then heartbeats as any vehicle
  for (const Publication& p : periodic) EXPECT_NE(p.message.vehicle_id(), 3u);
  core.on_tick(t0_ns + 210 * kMs, periodic);
  bool heartbeat = false;
  for (const Publication& p : periodic) {
    if (p.message.vehicle_id() == 3) {
      heartbeat =
          p.kind == PublicationKind::kHeartbeat && p.message.level() == msg::WARNING_UNAVAILABLE;
    }
  }
  EXPECT_TRUE(heartbeat);
  // Without report_unserved, states are ignored: nothing is ever said of vehicle 3.
  WarningArbiterCore quiet(config(false));
  quiet.on_state(3, state, t0_ns, out);
  quiet.on_tick(t0_ns + 500 * kMs, periodic);
  EXPECT_TRUE(periodic.empty());
}

TEST(WarningArbiterCore, ItsHealthSummaryCountsTheVehiclesItToldUnavailable) {
  WarningArbiterCore core(config(false));  // risk deadline 0.1 s
  AssessmentOutcome out;
  const std::int64_t t0_ns = 1'000 * kMs;
  EXPECT_EQ(core.unavailable_summary(), "");  // no vehicle yet
  arbiter::Assessment a = calm(7), b = calm(7), c = calm(7);
  a.vehicle_id = 4;
  b.vehicle_id = 9;
  c.vehicle_id = 2;
  core.on_assessment(wire(a), t0_ns, out);
  core.on_assessment(wire(b), t0_ns, out);
  core.on_assessment(wire(c), t0_ns + 90 * kMs, out);
  std::vector<Publication> periodic;
  core.on_tick(t0_ns + 50 * kMs, periodic);
  EXPECT_EQ(core.unavailable_summary(), "");  // all three within their deadline
  // Past the deadline of 4 and 9, not of 2: two of three UNAVAILABLE, 4 the lowest of those.
  core.on_tick(t0_ns + 150 * kMs, periodic);
  std::size_t told_unavailable = 0;
  for (const Publication& p : periodic)
    told_unavailable += p.message.level() == msg::WARNING_UNAVAILABLE;
  ASSERT_EQ(told_unavailable, 2u);
  EXPECT_EQ(core.unavailable_summary(), "UNAVAILABLE for 2 of 3 vehicles; vehicle 4: risk_missing");
  // Vehicle 4 is back: only 9 is left.
  a.seq = 8;
  core.on_assessment(wire(a), t0_ns + 160 * kMs, out);
  EXPECT_EQ(core.unavailable_summary(), "UNAVAILABLE for 1 of 3 vehicles; vehicle 9: risk_missing");
  b.seq = 8;
  core.on_assessment(wire(b), t0_ns + 170 * kMs, out);
  EXPECT_EQ(core.unavailable_summary(), "");
}

TEST(WarningArbiterCore, InvalidSamplesAreDroppedNamingTheField) {
  WarningArbiterCore core(config(false));
  AssessmentOutcome out;
  arbiter::Assessment nan = calm(1);
  nan.util_now_rear = std::numeric_limits<double>::quiet_NaN();
  core.on_assessment(wire(nan), kMs, out);
  ASSERT_TRUE(out.dropped());
  EXPECT_STREQ(out.invalid_field, "util_now_rear");
  EXPECT_TRUE(out.publications.empty());
  msg::RiskAssessment bad_enum = wire(calm(2));
  bad_enum.status(static_cast<msg::RiskStatus>(17));
  core.on_assessment(bad_enum, 2 * kMs, out);
  ASSERT_TRUE(out.dropped());
  EXPECT_STREQ(out.invalid_field, "status");
  EXPECT_STREQ(out.invalid_reason, "enum out of range");
  EXPECT_EQ(core.vehicle_count(), 0u);  // nothing was decided
  core.on_assessment(wire(calm(3)), 3 * kMs, out);
  EXPECT_FALSE(out.dropped());
  EXPECT_EQ(core.vehicle_count(), 1u);
}

constexpr std::uint64_t kPlant = 0x5eed;
constexpr std::uint64_t kRestartedPlant = 0x7e57a27;
constexpr std::uint64_t kForgedSeq = 1'000'000'000;

msg::RiskAssessment wire_of(std::uint64_t incarnation, arbiter::Assessment a) {
  a.incarnation = incarnation;
  return wire(a);
}

// Feeds vehicle 1's assessments seq first..last at 100 Hz from now_ns on, ticking at every
// one; returns the number of UNAVAILABLE warnings published (decisions and changes).
int ride(WarningArbiterCore& core, std::uint64_t incarnation, std::uint64_t first,
         std::uint64_t last, std::int64_t& now_ns) {
  AssessmentOutcome out;
  std::vector<Publication> periodic;
  int unavailable = 0;
  for (std::uint64_t k = first; k <= last; ++k, now_ns += kPeriodNs) {
    core.on_assessment(wire_of(incarnation, calm(k)), now_ns, out);
    EXPECT_FALSE(out.dropped()) << k;
    EXPECT_NE(out.decision.level, arbiter::Level::kUnavailable) << k;
    core.on_tick(now_ns + kPeriodNs / 2, periodic);
    for (const Publication& p : periodic)
      unavailable += p.message.level() == msg::WARNING_UNAVAILABLE;
  }
  return unavailable;
}

TEST(WarningArbiterCore, AForgedHighSeqFromTheSameWriterIsDroppedAndBlindsNothing) {
  WarningArbiterCore core(config(false));  // state deadline 0.2 s
  std::int64_t now_ns = 1'000 * kMs;
  EXPECT_EQ(ride(core, kPlant, 1, 50, now_ns), 0);
  AssessmentOutcome out;
  const msg::RiskAssessment forged = wire_of(kPlant, calm(kForgedSeq));
  core.on_assessment(forged, now_ns, out);
  ASSERT_TRUE(out.dropped());
  EXPECT_STREQ(out.invalid_field, "source_seq");
  // Seqs 51.. are behind the forged one; 2 s of them (ten state deadlines) stay available.
  EXPECT_EQ(ride(core, kPlant, 51, 250, now_ns), 0);
}

TEST(WarningArbiterCore, ARestartedPlantIsAvailableAgainAtItsFirstAssessment) {
  WarningArbiterCore core(config(false));
  std::int64_t now_ns = 1'000 * kMs;
  EXPECT_EQ(ride(core, kPlant, 1, 5000, now_ns), 0);
  AssessmentOutcome out;
  core.on_assessment(wire_of(kPlant, calm(kForgedSeq)), now_ns, out);
  EXPECT_TRUE(out.dropped());
  // The plant dies: UNAVAILABLE after the risk deadline.
  std::vector<Publication> periodic;
  now_ns += 300 * kMs;
  core.on_tick(now_ns, periodic);
  ASSERT_EQ(periodic.size(), 1u);
  EXPECT_EQ(periodic[0].message.level(), msg::WARNING_UNAVAILABLE);
  // Its successor counts from 1: the first decision is available, published at once, with its
  // header, and no state deadline passes unnoticed as "not advancing".
  const msg::RiskAssessment first = wire_of(kRestartedPlant, calm(1));
  core.on_assessment(first, now_ns, out);
  ASSERT_TRUE(out.decision_published());
  EXPECT_EQ(out.publications.front().message.level(), msg::WARNING_NONE);
  EXPECT_EQ(out.publications.front().message.header().source_incarnation(), kRestartedPlant);
  expect_header_of(out.publications.front().message, first);
  now_ns += kPeriodNs;
  EXPECT_EQ(ride(core, kRestartedPlant, 2, 200, now_ns), 0);
  // A forger of another incarnation is a writer too, and takes nothing from the real one.
  core.on_assessment(wire_of(0, calm(kForgedSeq)), now_ns, out);
  EXPECT_FALSE(out.dropped());
  now_ns += kPeriodNs;
  EXPECT_EQ(ride(core, kRestartedPlant, 201, 400, now_ns), 0);
}

TEST(WarningArbiterCore, AFloodOfVehicleIdsNeverSilencesARealVehicle) {
  WarningArbiterCore core(config(false));  // the default table: 1024 vehicles
  AssessmentOutcome out;
  const std::int64_t now_ns = 1'000 * kMs;
  int told_unavailable = 0;
  for (std::uint32_t v = 1; v <= 1100; ++v) {
    core.on_assessment(wire(calm(1, 100000 + v)), now_ns, out);
    ASSERT_TRUE(out.decision_published());
    for (const Publication& p : out.publications)
      if (p.kind == PublicationKind::kChange) {
        EXPECT_EQ(p.message.level(), msg::WARNING_UNAVAILABLE);
        EXPECT_EQ(p.message.unavailable_reason(), msg::REASON_RISK_MISSING);
        ++told_unavailable;
      }
  }
  // Each phantom that made room was told so, never left with its last decision in force.
  EXPECT_EQ(told_unavailable, 1100 - 1024);
  core.on_assessment(wire(calm(1, 7)), now_ns, out);
  ASSERT_TRUE(out.decision_published());
  EXPECT_EQ(out.publications.front().message.vehicle_id(), 7u);
  EXPECT_EQ(out.publications.front().message.level(), msg::WARNING_NONE);
  EXPECT_EQ(core.vehicle_count(), 1024u);
  EXPECT_EQ(core.evictions(), 1101u - 1024u);
}

TEST(WarningArbiterCore, HeartbeatsStopForExpiredVehicles) {
  CoreConfig c = config(false);
  c.vehicles.idle_expiry_s = 1.0;
  WarningArbiterCore core(c);
  AssessmentOutcome out;
  std::vector<Publication> periodic;
  const std::int64_t t0_ns = 1'000 * kMs;
  core.on_assessment(wire(calm(1, 1)), t0_ns, out);
  std::set<std::uint32_t> heard_after_expiry;
  for (std::int64_t now_ns = t0_ns; now_ns <= t0_ns + 3'000 * kMs; now_ns += 25 * kMs) {
    core.on_assessment(wire(calm(static_cast<std::uint64_t>(now_ns / kMs), 2)), now_ns, out);
    core.on_tick(now_ns, periodic);
    for (const Publication& p : periodic) {
      if (now_ns > t0_ns + 1'000 * kMs) heard_after_expiry.insert(p.message.vehicle_id());
      // Silent past the risk deadline: UNAVAILABLE until it expires.
      if (p.message.vehicle_id() == 1 && now_ns > t0_ns + 150 * kMs) {
        EXPECT_EQ(p.message.level(), msg::WARNING_UNAVAILABLE);
      }
    }
  }
  EXPECT_EQ(heard_after_expiry, std::set<std::uint32_t>{2});
  EXPECT_EQ(core.vehicle_count(), 1u);
  EXPECT_EQ(core.expirations(), 1u);
}

TEST(WarningArbiterCore, RejectsAHeartbeatPeriodThatIsNotPositive) {
  for (double period_s : {0.0, -0.1, std::numeric_limits<double>::infinity(),
                          std::numeric_limits<double>::quiet_NaN()}) {
    CoreConfig c = config(false);
    c.heartbeat_period_s = period_s;
    EXPECT_THROW(WarningArbiterCore{c}, std::invalid_argument) << period_s;
  }
}

}  // namespace
}  // namespace leanguard::warning_arbiter
