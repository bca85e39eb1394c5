#pragma once
// What the integration drivers (tests/integration/tools/*_driver_main.cpp) share: waiting on a
// WaitSet until a condition holds, the node's health published after a run, latency
// percentiles, and the road library's horizon as the wire carries it (a driver that plays
// road_map computes it independently of road_map's own code). Comparisons bit for bit are the
// field tables' (fields::same_bits, fields::first_difference, wire::first_difference).

#include <fastdds/dds/core/condition/WaitSet.hpp>

#include <chrono>
#include <cstdint>
#include <optional>
#include <string_view>
#include <vector>

#include "components/common/dds/endpoints.hpp"
#include "components/common/dds/event_loop.hpp"
#include "components/road/horizon.hpp"
#include "leanguard_idl/ComponentHealth.h"
#include "leanguard_idl/RoadHorizon.h"

namespace leanguard::testing {

// Calls take(), then waits on `waitset` (50 ms at a time) and calls take() again until done()
// holds; false when `timeout_s` passed or a stop was requested first.
template <class Take, class Done>
bool wait_until(eprosima::fastdds::dds::WaitSet& waitset, const dds::EventLoop& loop,
                double timeout_s, Take&& take, Done&& done) {
  using namespace std::chrono;
  const auto deadline = steady_clock::now() + duration<double>(timeout_s);
  take();
  while (!done()) {
    if (steady_clock::now() > deadline || loop.stop_requested()) return false;
    eprosima::fastdds::dds::ConditionSeq active;
    waitset.wait(active, eprosima::fastrtps::Duration_t(0, 50'000'000));
    take();
  }
  return true;
}

// The health of `component` published after `after_ns` (CLOCK_MONOTONIC): the first sample that
// holds a whole run's counters. Nothing if none came within `timeout`.
std::optional<msg::ComponentHealth> health_after(
    dds::Reader<msg::ComponentHealth>& health, std::string_view component, std::int64_t after_ns,
    std::chrono::milliseconds timeout = std::chrono::seconds(5));

// The p-quantile (0..1) by rank of `values`, 0 when empty.
double percentile(std::vector<double> values, double p);

// One line on stdout: the latencies the driver measured from a state's publication to the
// node's `answer` (p50, p99, max), the node's own from its health, its drops and vehicles.
void print_latency(std::string_view tool, std::string_view answer,
                   const std::vector<double>& latencies_us,
                   const std::optional<msg::ComponentHealth>& health);

// One horizon sample, and a whole horizon, as road_map publishes them.
msg::HorizonSample to_wire(const road::HorizonSample& sample);
msg::RoadHorizon to_wire(std::uint32_t vehicle, std::uint64_t horizon_seq, const road::Horizon& h,
                         double road_length_m);

}  // namespace leanguard::testing
