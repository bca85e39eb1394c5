#pragma once
// Common.idl's Stamp as a plain struct, and the SampleHeader's rows that every field table starts
// with (after its key). The cores carry a sample's provenance as `seq` (header.source_seq),
// `incarnation` (header.source_incarnation) and `source_stamp`; the publish stamp is the writer's
// (dds::Writer stamps its wall clocks), and its simulation time is the source's, as every node
// publishes it.

#include <cstdint>
#include <tuple>

#include "components/fields/field_table.hpp"

namespace leanguard::fields {

struct Stamp {
  double sim_time_s = 0.0;
  std::int64_t monotonic_ns = 0;
  std::int64_t realtime_ns = 0;
};

namespace detail {

// A core path one member further, or none when there is no core.
template <class Core, class Member>
constexpr auto then(Core core, Member member) {
  if constexpr (std::is_same_v<Core, WireOnly>) {
    return kWireOnly;
  } else {
    return path(core, member);
  }
}

template <class Member>
constexpr auto start(Member member) {
  if constexpr (std::is_same_v<Member, WireOnly>) {
    return kWireOnly;
  } else {
    return path(member);
  }
}

}  // namespace detail

// The header's eight rows. `seq`, `incarnation` and `source_stamp` are the core's members
// (kWireOnly for a type no core carries).
template <class Seq, class Incarnation, class SourceStamp>
constexpr auto header_fields(Seq seq, Incarnation incarnation, SourceStamp source_stamp) {
  return std::tuple{
      field("source_seq", detail::start(seq),
            [](auto& m) -> decltype(auto) { return m.header().source_seq(); }),
      field("source_incarnation", detail::start(incarnation),
            [](auto& m) -> decltype(auto) { return m.header().source_incarnation(); }),
      field(
          "source_sim_time_s", detail::then(source_stamp, &Stamp::sim_time_s),
          [](auto& m) -> decltype(auto) { return m.header().source_stamp().sim_time_s(); },
          finite()),
      field("source_monotonic_ns", detail::then(source_stamp, &Stamp::monotonic_ns),
            [](auto& m) -> decltype(auto) { return m.header().source_stamp().monotonic_ns(); }),
      field("source_realtime_ns", detail::then(source_stamp, &Stamp::realtime_ns),
            [](auto& m) -> decltype(auto) { return m.header().source_stamp().realtime_ns(); }),
      field("publish_sim_time_s", detail::then(source_stamp, &Stamp::sim_time_s),
            [](auto& m) -> decltype(auto) { return m.header().publish_stamp().sim_time_s(); })
          .to_wire_only(),
      field("publish_monotonic_ns", kWireOnly,
            [](auto& m) -> decltype(auto) { return m.header().publish_stamp().monotonic_ns(); }),
      field("publish_realtime_ns", kWireOnly,
            [](auto& m) -> decltype(auto) { return m.header().publish_stamp().realtime_ns(); }),
  };
}

// A vehicle's key and the header: the first rows of every type keyed by vehicle_id.
template <class Id, class Seq, class Incarnation, class SourceStamp>
constexpr auto vehicle_header_fields(Id vehicle_id, Seq seq, Incarnation incarnation,
                                     SourceStamp source_stamp) {
  return std::tuple_cat(std::tuple{field("vehicle_id", detail::start(vehicle_id),
                                         [](auto& m) -> decltype(auto) { return m.vehicle_id(); })},
                        header_fields(seq, incarnation, source_stamp));
}

}  // namespace leanguard::fields
