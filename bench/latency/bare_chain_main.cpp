// bare_chain: the baseline of the end-to-end latency benchmark. The same hops as LeanGuard's
// critical path (plant -VehicleState-> road_map -RoadPosition-> risk_estimator
// -RiskAssessment-> warning_arbiter, which publishes a RiderWarning), with the same wire types
// (so the same sample sizes), the same transports and QoS profiles, but plain Fast DDS: each
// relay republishes from its listener callback, with no LeanGuard layer, no validation and no
// computation. What LeanGuard adds on top of this is its own cost.
//   bare_chain --stage source --rate 200 --count 12000     (publishes VehicleState)
//   bare_chain --stage map | risk                           (relays)
//   bare_chain --stage arbiter --count 12000 --out lat.txt  (ends the chain, records latency)
//   --dispatch listener (default) | waitset: relays work in the listener callback, or take in
//   their own thread from a WaitSet (what a thread hand-off per hop costs, docs/latency.md)
//   --topology pipeline (default) | chain: pipeline also delivers every VehicleState to the
//   risk stage, as LeanGuard's data flow does (risk_estimator joins it with the position);
//   chain is the three hops alone. Either way, no stage computes. The source does not read the
//   warnings back as the plant does: the bare arbiter writes one per sample, LeanGuard's
//   realtime arbiter only on a change and as a heartbeat, so a reader there would load the
//   bare side more.
//   bare_chain --stage ping --rate 200 --count 12000 --out rtt.txt   (the raw transport floor:
//   bare_chain --stage pong                                          a VehicleState out, a
//   RoadPosition echoed back by pong's listener, one at a time at the rate, each round trip
//   recorded; the chain's QoS profiles, no deadline QoS; half a round trip is one hop)
//   --topics bare (default) | leanguard: topic names bare/... or LeanGuard's own leanguard/v1/...
//   with its type names (the contract header, leanguard_idl/contract.h), so that bare stages can
//   stand in for LeanGuard nodes (what one node costs, docs/latency.md)
#include <time.h>
#include <fastdds/dds/core/condition/WaitSet.hpp>
#include <fastdds/dds/domain/DomainParticipant.hpp>
#include <fastdds/dds/domain/DomainParticipantFactory.hpp>
#include <fastdds/dds/publisher/DataWriter.hpp>
#include <fastdds/dds/publisher/Publisher.hpp>
#include <fastdds/dds/subscriber/DataReader.hpp>
#include <fastdds/dds/subscriber/DataReaderListener.hpp>
#include <fastdds/dds/subscriber/SampleInfo.hpp>
#include <fastdds/dds/subscriber/Subscriber.hpp>
#include <fastdds/dds/topic/Topic.hpp>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <csignal>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <memory>
#include <string>
#include <thread>
#include <type_traits>
#include <vector>

#include "leanguard_idl/RiderWarningPubSubTypes.h"
#include "leanguard_idl/RiskAssessmentPubSubTypes.h"
#include "leanguard_idl/RoadPositionPubSubTypes.h"
#include "leanguard_idl/VehicleStatePubSubTypes.h"
#include "leanguard_idl/contract.h"

namespace fdds = eprosima::fastdds::dds;
namespace msg = leanguard::msg;

namespace {

std::atomic<bool> g_stop{false};
extern "C" void on_stop_signal(int) {
  g_stop = true;
}

std::int64_t now_ns() {
  timespec ts{};
  clock_gettime(CLOCK_MONOTONIC, &ts);
  return static_cast<std::int64_t>(ts.tv_sec) * 1'000'000'000 + ts.tv_nsec;
}

struct Options {
  std::string stage;
  std::string profiles;
  std::string participant_profile = "localhost";  // $LEANGUARD_DDS_PROFILE
  int domain = 0;
  double rate_hz = 200.0;
  long count = 12000;
  std::string out;
  bool waitset =
      false;  // --dispatch waitset: take in the stage's own thread, like a LeanGuard node
  bool pipeline = true;                // --topology pipeline: LeanGuard's side deliveries too
  std::string topic_prefix = "bare/";  // --topics leanguard: LeanGuard's own topic names
  std::string topic(const char* name) const { return topic_prefix + name; }
  bool leanguard_names() const { return topic_prefix != "bare/"; }
};

// LeanGuard's DDS name of a type (the IDL name and the type's hash, topics.hpp).
template <class T>
const char* contract_type_name() {
  if constexpr (std::is_same_v<T, msg::VehicleState>) {
    return LEANGUARD_TYPE_NAME_VehicleState;
  } else if constexpr (std::is_same_v<T, msg::RoadPosition>) {
    return LEANGUARD_TYPE_NAME_RoadPosition;
  } else if constexpr (std::is_same_v<T, msg::RiskAssessment>) {
    return LEANGUARD_TYPE_NAME_RiskAssessment;
  } else {
    static_assert(std::is_same_v<T, msg::RiderWarning>, "a type the bare chain does not use");
    return LEANGUARD_TYPE_NAME_RiderWarning;
  }
}

// One of a flag's two values: true for `first`, false for `second`; anything else exits 2.
bool either(const std::string& key, const std::string& value, const char* first,
            const char* second) {
  if (value != first && value != second) {
    std::fprintf(stderr, "bare_chain: %s must be %s or %s, not %s\n", key.c_str(), first, second,
                 value.c_str());
    std::exit(2);
  }
  return value == first;
}

Options parse(int argc, char** argv) {
  Options o;
  if (const char* d = std::getenv("LEANGUARD_DOMAIN")) o.domain = std::atoi(d);
  // The participant profile LeanGuard's nodes read from the same variable: both sides alike.
  if (const char* p = std::getenv("LEANGUARD_DDS_PROFILE"); p != nullptr && *p != '\0')
    o.participant_profile = p;
  for (int i = 1; i + 1 < argc; i += 2) {
    const std::string key = argv[i];
    const std::string value = argv[i + 1];
    if (key == "--stage")
      o.stage = value;
    else if (key == "--dds-profiles")
      o.profiles = value;
    else if (key == "--domain")
      o.domain = std::atoi(value.c_str());
    else if (key == "--rate")
      o.rate_hz = std::atof(value.c_str());
    else if (key == "--count")
      o.count = std::atol(value.c_str());
    else if (key == "--out")
      o.out = value;
    else if (key == "--dispatch")
      o.waitset = !either(key, value, "listener", "waitset");
    else if (key == "--topology")
      o.pipeline = either(key, value, "pipeline", "chain");
    else if (key == "--topics")
      o.topic_prefix =
          either(key, value, "bare", "leanguard") ? "bare/" : LEANGUARD_TOPIC_PREFIX_VehicleState;
    else {
      std::fprintf(stderr, "bare_chain: unknown flag %s\n", key.c_str());
      std::exit(2);
    }
  }
  if (argc % 2 == 0) {  // flags come in pairs: a last flag without its value
    std::fprintf(stderr, "bare_chain: %s needs a value\n", argv[argc - 1]);
    std::exit(2);
  }
  if (o.stage.empty() || o.profiles.empty()) {
    std::fprintf(stderr, "bare_chain: --stage and --dds-profiles are required\n");
    std::exit(2);
  }
  return o;
}

// The plain Fast DDS recipe: participant, publisher, subscriber, topics from profiles.
struct Dds {
  fdds::DomainParticipant* participant = nullptr;
  fdds::Publisher* publisher = nullptr;
  fdds::Subscriber* subscriber = nullptr;

  bool leanguard_names = false;

  Dds(const Options& o) : leanguard_names(o.leanguard_names()) {
    auto* factory = fdds::DomainParticipantFactory::get_instance();
    factory->load_XML_profiles_file(o.profiles);
    participant = factory->create_participant_with_profile(o.domain, o.participant_profile);
    if (!participant) std::exit(1);
    publisher = participant->create_publisher(fdds::PUBLISHER_QOS_DEFAULT);
    subscriber = participant->create_subscriber(fdds::SUBSCRIBER_QOS_DEFAULT);
  }
  ~Dds() {
    participant->delete_contained_entities();
    fdds::DomainParticipantFactory::get_instance()->delete_participant(participant);
  }
  template <class PubSub>
  fdds::Topic* topic(const std::string& name) {
    auto* pub_sub = new PubSub();
    if (leanguard_names) pub_sub->setName(contract_type_name<typename PubSub::type>());
    fdds::TypeSupport type(pub_sub);
    type.register_type(participant);
    return participant->create_topic(name, type.get_type_name(), fdds::TOPIC_QOS_DEFAULT);
  }
};

// Takes In, stamps Out with In's provenance and writes it: one hop.
template <class In, class Out>
class Relay : public fdds::DataReaderListener {
 public:
  Relay(fdds::DataWriter* writer, std::vector<std::int64_t>* latencies_ns = nullptr)
      : writer_(writer), latencies_ns_(latencies_ns) {}
  void on_data_available(fdds::DataReader* reader) override {
    fdds::SampleInfo info;
    while (reader->take_next_sample(&in_, &info) ==
           eprosima::fastrtps::types::ReturnCode_t::RETCODE_OK) {
      if (!info.valid_data) continue;
      out_.vehicle_id(in_.vehicle_id());
      out_.header().source_seq(in_.header().source_seq());
      // The origin's publication time travels along the chain, as LeanGuard's source_stamp.
      const bool from_state = std::is_same_v<In, msg::VehicleState>;
      out_.header().source_stamp(from_state ? in_.header().publish_stamp()
                                            : in_.header().source_stamp());
      const std::int64_t t = now_ns();
      out_.header().publish_stamp().monotonic_ns(t);
      writer_->write(&out_);
      if (latencies_ns_) latencies_ns_->push_back(t - out_.header().source_stamp().monotonic_ns());
      ++received;
    }
  }
  std::atomic<long> received{0};

 private:
  fdds::DataWriter* writer_;
  std::vector<std::int64_t>* latencies_ns_;
  In in_;
  Out out_;
};

// Takes every sample of a side delivery in the listener callback and keeps the newest, as a
// LeanGuard node keeps what it joins later.
template <class T>
class Sink : public fdds::DataReaderListener {
 public:
  void on_data_available(fdds::DataReader* reader) override {
    fdds::SampleInfo info;
    while (reader->take_next_sample(&sample_, &info) ==
           eprosima::fastrtps::types::ReturnCode_t::RETCODE_OK) {
    }
  }

 private:
  T sample_;
};

// With --topology pipeline, a reader of `topic` whose samples go to a Sink; else nothing.
template <class T, class PubSub>
struct SideDelivery {
  SideDelivery(const Options& o, Dds& dds, const std::string& topic, const char* qos) : dds_(dds) {
    if (!o.pipeline) return;
    reader_ = dds.subscriber->create_datareader_with_profile(dds.topic<PubSub>(topic), qos, &sink_,
                                                             fdds::StatusMask::all());
  }
  ~SideDelivery() {
    if (reader_) dds_.subscriber->delete_datareader(reader_);
  }
  SideDelivery(const SideDelivery&) = delete;
  SideDelivery& operator=(const SideDelivery&) = delete;

 private:
  Dds& dds_;
  Sink<T> sink_;
  fdds::DataReader* reader_ = nullptr;
};

template <class In, class Out, class InPubSub, class OutPubSub>
int relay(const Options& o, const std::string& in_topic, const std::string& out_topic,
          const char* in_qos, const char* out_qos, bool last) {
  Dds dds(o);
  // The risk stage joins the position with the state, as risk_estimator does.
  std::unique_ptr<SideDelivery<msg::VehicleState, msg::VehicleStatePubSubType>> states;
  if constexpr (std::is_same_v<In, msg::RoadPosition>) {
    states = std::make_unique<SideDelivery<msg::VehicleState, msg::VehicleStatePubSubType>>(
        o, dds, o.topic("vehicle_state"), "vehicle_state.realtime");
  }
  auto* writer =
      dds.publisher->create_datawriter_with_profile(dds.topic<OutPubSub>(out_topic), out_qos);
  std::vector<std::int64_t> latencies;
  latencies.reserve(static_cast<std::size_t>(o.count));
  Relay<In, Out> listener(writer, last ? &latencies : nullptr);
  auto* reader = dds.subscriber->create_datareader_with_profile(
      dds.topic<InPubSub>(in_topic), in_qos, o.waitset ? nullptr : &listener,
      o.waitset ? fdds::StatusMask::none() : fdds::StatusMask::all());
  fdds::WaitSet waitset;
  if (o.waitset) {
    reader->get_statuscondition().set_enabled_statuses(fdds::StatusMask::data_available());
    waitset.attach_condition(reader->get_statuscondition());
  }
  const auto start = std::chrono::steady_clock::now();
  // Relays run until killed; the last stage until it saw the whole run (or a generous timeout).
  while ((!last && !g_stop) ||
         (last && !g_stop && listener.received < o.count &&
          std::chrono::steady_clock::now() - start <
              std::chrono::seconds(static_cast<long>(static_cast<double>(o.count) / o.rate_hz) +
                                   60))) {
    if (o.waitset) {
      fdds::ConditionSeq active;
      waitset.wait(active, eprosima::fastrtps::Duration_t(0, 20'000'000));
      if (!active.empty()) listener.on_data_available(reader);
    } else {
      std::this_thread::sleep_for(std::chrono::milliseconds(20));
    }
  }
  if (o.waitset) waitset.detach_condition(reader->get_statuscondition());
  dds.subscriber->delete_datareader(reader);
  if (!o.out.empty()) {
    std::ofstream out(o.out);
    for (auto ns : latencies) out << ns << "\n";
  }
  std::printf("bare_chain: %ld samples through the chain\n", static_cast<long>(listener.received));
  return 0;
}

// Waits until a reader matched (as the plant waits for its readers) and 1 s more for the rest,
// then publishes --count VehicleStates on absolute deadlines at --rate, each stamped just
// before its write, and lets the last ones through.
void publish_states(const Options& o, fdds::DataWriter* writer) {
  fdds::PublicationMatchedStatus matched;
  for (int i = 0; i < 2000 && matched.current_count == 0 && !g_stop; ++i) {
    writer->get_publication_matched_status(matched);
    std::this_thread::sleep_for(std::chrono::milliseconds(5));
  }
  std::this_thread::sleep_for(std::chrono::seconds(1));
  msg::VehicleState state;
  state.vehicle_id(1);
  const auto period_ns = static_cast<std::int64_t>(1e9 / o.rate_hz);
  timespec next{};
  clock_gettime(CLOCK_MONOTONIC, &next);
  for (long k = 1; k <= o.count && !g_stop; ++k) {
    next.tv_nsec += period_ns;
    while (next.tv_nsec >= 1'000'000'000) {
      next.tv_nsec -= 1'000'000'000;
      ++next.tv_sec;
    }
    clock_nanosleep(CLOCK_MONOTONIC, TIMER_ABSTIME, &next, nullptr);
    state.header().source_seq(static_cast<std::uint64_t>(k));
    state.header().publish_stamp().monotonic_ns(now_ns());
    writer->write(&state);
  }
  std::this_thread::sleep_for(std::chrono::milliseconds(500));
}

int source(const Options& o) {
  Dds dds(o);
  auto* writer = dds.publisher->create_datawriter_with_profile(
      dds.topic<msg::VehicleStatePubSubType>(o.topic("vehicle_state")), "vehicle_state.realtime");
  publish_states(o, writer);
  return 0;
}

// Records each echo's round trip: now less the ping's publication stamp it carries back.
class RoundTrip : public fdds::DataReaderListener {
 public:
  explicit RoundTrip(std::vector<std::int64_t>& round_trips_ns) : round_trips_ns_(round_trips_ns) {}
  void on_data_available(fdds::DataReader* reader) override {
    fdds::SampleInfo info;
    while (reader->take_next_sample(&echo_, &info) ==
           eprosima::fastrtps::types::ReturnCode_t::RETCODE_OK) {
      if (!info.valid_data) continue;
      round_trips_ns_.push_back(now_ns() - echo_.header().source_stamp().monotonic_ns());
      ++received;
    }
  }
  std::atomic<long> received{0};

 private:
  std::vector<std::int64_t>& round_trips_ns_;
  msg::RoadPosition echo_;
};

// The raw floor's ping side: one VehicleState per period, as the source; the echo's round trip
// recorded by the listener (so the echo wakes a sleeping reader, as every hop of the chain
// does).
int ping(const Options& o) {
  Dds dds(o);
  auto* writer = dds.publisher->create_datawriter_with_profile(
      dds.topic<msg::VehicleStatePubSubType>(o.topic("ping")), "vehicle_state.realtime");
  std::vector<std::int64_t> round_trips;
  round_trips.reserve(static_cast<std::size_t>(o.count));
  RoundTrip listener(round_trips);
  auto* reader = dds.subscriber->create_datareader_with_profile(
      dds.topic<msg::RoadPositionPubSubType>(o.topic("pong")), "road_position.realtime", &listener,
      fdds::StatusMask::all());
  publish_states(o, writer);
  dds.subscriber->delete_datareader(reader);
  if (!o.out.empty()) {
    std::ofstream out(o.out);
    for (auto ns : round_trips) out << ns << "\n";
  }
  std::printf("bare_chain: %ld round trips of %ld\n", static_cast<long>(listener.received),
              o.count);
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  const Options o = parse(argc, argv);
  std::signal(SIGTERM, on_stop_signal);
  std::signal(SIGINT, on_stop_signal);
  if (o.stage == "source") return source(o);
  if (o.stage == "map") {
    return relay<msg::VehicleState, msg::RoadPosition, msg::VehicleStatePubSubType,
                 msg::RoadPositionPubSubType>(o, o.topic("vehicle_state"), o.topic("road_position"),
                                              "vehicle_state.realtime", "road_position.realtime",
                                              false);
  }
  if (o.stage == "risk") {
    return relay<msg::RoadPosition, msg::RiskAssessment, msg::RoadPositionPubSubType,
                 msg::RiskAssessmentPubSubType>(o, o.topic("road_position"), o.topic("risk"),
                                                "road_position.realtime", "risk.realtime", false);
  }
  if (o.stage == "arbiter") {
    return relay<msg::RiskAssessment, msg::RiderWarning, msg::RiskAssessmentPubSubType,
                 msg::RiderWarningPubSubType>(o, o.topic("risk"), o.topic("warning"),
                                              "risk.realtime", "warning.realtime", true);
  }
  if (o.stage == "ping") return ping(o);
  if (o.stage == "pong") {
    return relay<msg::VehicleState, msg::RoadPosition, msg::VehicleStatePubSubType,
                 msg::RoadPositionPubSubType>(o, o.topic("ping"), o.topic("pong"),
                                              "vehicle_state.realtime", "road_position.realtime",
                                              false);
  }
  std::fprintf(stderr, "bare_chain: --stage must be source, map, risk, arbiter, ping or pong\n");
  return 2;
}
