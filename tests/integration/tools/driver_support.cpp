#include "tests/integration/tools/driver_support.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>
#include <thread>

#include "components/road_map/road_map_wire.hpp"

namespace leanguard::testing {

std::optional<msg::ComponentHealth> health_after(dds::Reader<msg::ComponentHealth>& health,
                                                 std::string_view component, std::int64_t after_ns,
                                                 std::chrono::milliseconds timeout) {
  std::optional<msg::ComponentHealth> fresh;
  const auto deadline = std::chrono::steady_clock::now() + timeout;
  while (!fresh && std::chrono::steady_clock::now() < deadline) {
    health.take_each([&](const msg::ComponentHealth& h, const auto&) {
      if (fresh || std::string_view(h.component_name().c_str()) != component) return;
      if (h.header().publish_stamp().monotonic_ns() <= after_ns) return;
      fresh = h;
    });
    if (!fresh) std::this_thread::sleep_for(std::chrono::milliseconds(50));
  }
  return fresh;
}

double percentile(std::vector<double> values, double p) {
  if (values.empty()) return 0.0;
  std::sort(values.begin(), values.end());
  const auto rank = static_cast<std::size_t>(std::ceil(p * static_cast<double>(values.size())));
  return values[std::min(values.size() - 1, rank == 0 ? 0 : rank - 1)];
}

void print_latency(std::string_view tool, std::string_view answer, const std::vector<double>& lat,
                   const std::optional<msg::ComponentHealth>& h) {
  std::printf(
      "%.*s: state publish -> %.*s received p50 %.0f us, p99 %.0f us, max %.0f us (%zu); "
      "node-side latency p50/p99/max %.0f/%.0f/%.0f us; node dropped %llu, vehicles %u\n",
      static_cast<int>(tool.size()), tool.data(), static_cast<int>(answer.size()), answer.data(),
      percentile(lat, 0.5), percentile(lat, 0.99), percentile(lat, 1.0), lat.size(),
      h ? h->latency_p50_us() : 0.0, h ? h->latency_p99_us() : 0.0, h ? h->latency_max_us() : 0.0,
      static_cast<unsigned long long>(h ? h->samples_dropped() : 0), h ? h->vehicles() : 0u);
}

msg::HorizonSample to_wire(const road::HorizonSample& in) {
  return road_map::to_message(in);
}

msg::RoadHorizon to_wire(std::uint32_t vehicle, std::uint64_t horizon_seq, const road::Horizon& h,
                         double road_length_m) {
  msg::RoadHorizon out;
  out.vehicle_id(vehicle);
  out.horizon_seq(horizon_seq);
  out.first_index(h.first_index);
  out.ds_m(h.ds_m);
  out.road_length_m(road_length_m);
  for (const road::HorizonSample& in : h.samples) out.samples().push_back(to_wire(in));
  return out;
}

}  // namespace leanguard::testing
