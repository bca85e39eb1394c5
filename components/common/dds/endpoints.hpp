#pragma once
// Typed writers and readers of the wire types, with their QoS from the named XML profile of
// the topic (topics.hpp). They count what they move in the process's HealthCounters and count
// deadline misses in their listener; a reader's listener also runs the data handler
// EventLoop::on_data gives it.

#include <fastdds/dds/core/condition/StatusCondition.hpp>
#include <fastdds/dds/core/condition/WaitSet.hpp>
#include <fastdds/dds/publisher/DataWriter.hpp>
#include <fastdds/dds/publisher/DataWriterListener.hpp>
#include <fastdds/dds/subscriber/DataReader.hpp>
#include <fastdds/dds/subscriber/DataReaderListener.hpp>
#include <fastdds/dds/subscriber/SampleInfo.hpp>

#include <atomic>
#include <chrono>
#include <cstddef>
#include <cstdint>
#include <functional>
#include <mutex>
#include <string>
#include <thread>
#include <utility>
#include <vector>

#include "components/common/dds/clock.hpp"
#include "components/common/dds/participant.hpp"
#include "components/common/dds/topics.hpp"
#include "components/common/health/health_counters.hpp"

namespace leanguard::dds {

namespace detail {

class WriterDeadlineCounter : public eprosima::fastdds::dds::DataWriterListener {
 public:
  explicit WriterDeadlineCounter(health::HealthCounters* counters) : counters_(counters) {}
  void on_offered_deadline_missed(
      eprosima::fastdds::dds::DataWriter*,
      const eprosima::fastdds::dds::OfferedDeadlineMissedStatus& status) override {
    if (counters_)
      counters_->deadline_misses += static_cast<std::uint64_t>(status.total_count_change);
  }

 private:
  health::HealthCounters* counters_;
};

// Counts deadline misses and, once a data handler is set, calls it on new data (in the Fast
// DDS thread that delivered the sample; EventLoop::on_data serialises it with the node).
class ReaderListener : public eprosima::fastdds::dds::DataReaderListener {
 public:
  explicit ReaderListener(health::HealthCounters* counters) : counters_(counters) {}
  void on_requested_deadline_missed(
      eprosima::fastdds::dds::DataReader*,
      const eprosima::fastdds::dds::RequestedDeadlineMissedStatus& status) override {
    if (counters_)
      counters_->deadline_misses += static_cast<std::uint64_t>(status.total_count_change);
  }
  void on_data_available(eprosima::fastdds::dds::DataReader*) override {
    if (on_data) on_data();
  }
  void on_liveliness_changed(
      eprosima::fastdds::dds::DataReader*,
      const eprosima::fastdds::dds::LivelinessChangedStatus& status) override {
    // A writer lost its liveliness, or went away while alive (a clean delete): it is gone.
    // (A writer removed after it had lost liveliness was reported when it lost it.)
    const bool gone = status.not_alive_count_change > 0 ||
                      (status.alive_count_change < 0 && status.not_alive_count_change == 0);
    if (!gone) return;
    {
      std::lock_guard<std::mutex> lock(gone_mutex_);
      gone_writers_.push_back(status.last_publication_handle);
    }
    if (on_gone) on_gone();
  }
  std::vector<eprosima::fastdds::dds::InstanceHandle_t> take_gone_writers() {
    std::lock_guard<std::mutex> lock(gone_mutex_);
    return std::exchange(gone_writers_, {});
  }
  std::function<void()> on_data;  // set once, before Fast DDS may call on_data_available
  std::function<void()> on_gone;  // the same, for a gone writer (after it is listed)

 private:
  health::HealthCounters* counters_;
  std::mutex gone_mutex_;
  std::vector<eprosima::fastdds::dds::InstanceHandle_t> gone_writers_;  // guarded by gone_mutex_
};

// Blocks on a status condition until `done()` holds or the timeout passes.
template <class Entity, class Done>
bool wait_for_status(Entity& entity, eprosima::fastdds::dds::StatusMask mask, Done done,
                     std::chrono::milliseconds timeout) {
  using namespace eprosima::fastdds::dds;
  StatusCondition& condition = entity.get_statuscondition();
  condition.set_enabled_statuses(mask);
  WaitSet waitset;
  waitset.attach_condition(condition);
  const auto deadline = std::chrono::steady_clock::now() + timeout;
  while (!done()) {
    const auto left = deadline - std::chrono::steady_clock::now();
    if (left <= std::chrono::nanoseconds::zero()) return false;
    ConditionSeq active;
    const auto left_ns = std::chrono::duration_cast<std::chrono::nanoseconds>(left).count();
    waitset.wait(active, eprosima::fastrtps::Duration_t(
                             static_cast<std::int32_t>(left_ns / 1'000'000'000),
                             static_cast<std::uint32_t>(left_ns % 1'000'000'000)));
  }
  return true;
}

}  // namespace detail

// ROS 2 naming's one QoS rule (topics.hpp): a best-effort writer (the realtime per-sample
// topics) becomes reliable, its history unchanged (keep last 1 per vehicle, so it never waits),
// for ROS subscribers, reliable by default, to match it.
inline void apply_naming(const ParticipantConfig& config,
                         eprosima::fastdds::dds::DataWriterQos& qos) {
  if (config.naming == Naming::kRos2 &&
      qos.reliability().kind == eprosima::fastdds::dds::BEST_EFFORT_RELIABILITY_QOS) {
    qos.reliability().kind = eprosima::fastdds::dds::RELIABLE_RELIABILITY_QOS;
  }
}

template <class T>
class Writer {
 public:
  Writer(Participant& participant, health::HealthCounters* counters = nullptr)
      : participant_(participant), listener_(counters), counters_(counters) {
    const std::string profile = qos_profile_name<T>(participant.config().mode);
    eprosima::fastdds::dds::DataWriterQos qos;
    if (participant.publisher().get_datawriter_qos_from_profile(profile, qos) ==
        eprosima::fastrtps::types::ReturnCode_t::RETCODE_OK) {
      apply_naming(participant.config(), qos);
      writer_ = participant.publisher().create_datawriter(
          &participant.topic<T>(), qos, &listener_,
          eprosima::fastdds::dds::StatusMask::offered_deadline_missed());
    }
    if (writer_ == nullptr) {
      throw SetupError(participant.config().profiles_file + ": cannot create a writer for " +
                       topic_name<T>(participant.config().naming) + " from data_writer profile '" +
                       profile + "'" + participant.refusal_hint());
    }
  }
  // Fast DDS 2.9 releases a reliable writer's samples while the writer's periodic heartbeat may
  // still fire, and a heartbeat that fires then walks the half-released history holding the
  // writer's mutex for seconds (an arbiter ignored SIGTERM so, stacks in hand). The heartbeat
  // fires one period after the last sample and is not rearmed once every reader acknowledged
  // everything: so wait for the acknowledgements, then for that last period to pass.
  ~Writer() {
    const eprosima::fastdds::dds::DataWriterQos qos = writer_->get_qos();
    if (qos.reliability().kind == eprosima::fastdds::dds::RELIABLE_RELIABILITY_QOS &&
        matched_readers() > 0) {
      if (wait_for_acknowledgments(kTeardownAckTimeout)) {
        const auto& period = qos.reliable_writer_qos().times.heartbeatPeriod;
        std::this_thread::sleep_for(std::chrono::seconds(period.seconds) +
                                    std::chrono::nanoseconds(period.nanosec) +
                                    std::chrono::milliseconds(10));
      }
    }
    participant_.publisher().delete_datawriter(writer_);
  }
  Writer(const Writer&) = delete;
  Writer& operator=(const Writer&) = delete;

  // Stamps the sample's publish_stamp with the wall clocks (its sim_time_s is the caller's) and
  // writes it. False when Fast DDS refused (for example a reliable writer blocked too long).
  bool write(T& sample) {
    auto& stamp = sample.header().publish_stamp();
    stamp.monotonic_ns(monotonic_ns());
    stamp.realtime_ns(realtime_ns());
    const bool ok = writer_->write(&sample);
    if (ok && counters_) ++counters_->samples_out;
    return ok;
  }

  int matched_readers() const {
    eprosima::fastdds::dds::PublicationMatchedStatus status;
    writer_->get_publication_matched_status(status);
    return status.current_count;
  }

  // Waits (on the writer's matched status, not by sleeping) until at least `count` readers match.
  bool wait_for_readers(int count, std::chrono::milliseconds timeout) {
    return detail::wait_for_status(
        *writer_, eprosima::fastdds::dds::StatusMask::publication_matched(),
        [&] { return matched_readers() >= count; }, timeout);
  }

  // Reliable writers: waits until every matched reader acknowledged every sample.
  bool wait_for_acknowledgments(std::chrono::milliseconds timeout) {
    const auto ms = timeout.count();
    return writer_->wait_for_acknowledgments(eprosima::fastrtps::Duration_t(
               static_cast<std::int32_t>(ms / 1000),
               static_cast<std::uint32_t>((ms % 1000) * 1'000'000))) ==
           eprosima::fastrtps::types::ReturnCode_t::RETCODE_OK;
  }

  eprosima::fastdds::dds::DataWriter& get() { return *writer_; }

 private:
  // Bounded so that a reader that died unannounced delays a shutdown only this much.
  static constexpr std::chrono::milliseconds kTeardownAckTimeout{300};
  Participant& participant_;
  detail::WriterDeadlineCounter listener_;
  health::HealthCounters* counters_;
  eprosima::fastdds::dds::DataWriter* writer_ = nullptr;
};

template <class T>
class Reader {
 public:
  Reader(Participant& participant, health::HealthCounters* counters = nullptr)
      : participant_(participant), listener_(counters), counters_(counters) {
    const std::string profile = qos_profile_name<T>(participant.config().mode);
    reader_ = participant.subscriber().create_datareader_with_profile(
        &participant.reader_topic<T>(), profile, &listener_,
        eprosima::fastdds::dds::StatusMask::requested_deadline_missed());
    if (reader_ == nullptr) {
      throw SetupError(participant.config().profiles_file + ": cannot create a reader for " +
                       topic_name<T>(participant.config().naming) + " from data_reader profile '" +
                       profile + "'" + participant.refusal_hint());
    }
    reader_->get_statuscondition().set_enabled_statuses(
        eprosima::fastdds::dds::StatusMask::data_available());
  }
  ~Reader() {
    reader_->set_listener(nullptr);
    participant_.subscriber().delete_datareader(reader_);
  }
  Reader(const Reader&) = delete;
  Reader& operator=(const Reader&) = delete;

  // Calls `handler` from Fast DDS's delivering thread on new data; use EventLoop::on_data,
  // which wraps it in the node lock.
  void set_data_handler(std::function<void()> handler) {
    listener_.on_data = std::move(handler);
    listener_mask_ << eprosima::fastdds::dds::StatusMask::data_available();
    reader_->set_listener(&listener_, listener_mask_);
  }

  // Triggers while samples wait to be taken; attach it to an EventLoop.
  eprosima::fastdds::dds::StatusCondition& data_condition() {
    return reader_->get_statuscondition();
  }

  // Takes every waiting sample and calls handle(sample, info) for those carrying data.
  // Returns how many samples with data were taken. No allocation for plain types. A sample
  // whose bytes do not decode (CheckedPubSubType) never reaches `handle`: it counts in
  // samples_dropped and in undecodable().
  template <class Handle>
  std::size_t take_each(Handle&& handle) {
    std::size_t taken = 0;
    eprosima::fastdds::dds::SampleInfo info;
    while (true) {
      const std::uint64_t refused_before = detail::refused_payloads;
      const auto code = reader_->take_next_sample(&sample_, &info);
      if (const std::uint64_t refused = detail::refused_payloads - refused_before) {
        undecodable_ += refused;
        if (counters_) counters_->samples_dropped += refused;
      }
      if (code != eprosima::fastrtps::types::ReturnCode_t::RETCODE_OK) break;
      if (!info.valid_data) continue;
      ++taken;
      if (counters_) ++counters_->samples_in;
      handle(static_cast<const T&>(sample_),
             static_cast<const eprosima::fastdds::dds::SampleInfo&>(info));
    }
    return taken;
  }

  int matched_writers() const {
    eprosima::fastdds::dds::SubscriptionMatchedStatus status;
    reader_->get_subscription_matched_status(status);
    return status.current_count;
  }

  bool wait_for_writers(int count, std::chrono::milliseconds timeout) {
    const bool ok = detail::wait_for_status(
        *reader_, eprosima::fastdds::dds::StatusMask::subscription_matched(),
        [&] { return matched_writers() >= count; }, timeout);
    reader_->get_statuscondition().set_enabled_statuses(
        eprosima::fastdds::dds::StatusMask::data_available());
    return ok;
  }

  // From now on, remember each matched writer that loses its liveliness or goes away while
  // alive; take_gone_writers() hands them over (their handles: SampleInfo::publication_handle
  // of their samples). Thread-safe. `on_gone`, when given, is called in Fast DDS's thread
  // each time one is listed.
  void watch_writer_liveliness(std::function<void()> on_gone = {}) {
    listener_.on_gone = std::move(on_gone);
    listener_mask_ << eprosima::fastdds::dds::StatusMask::liveliness_changed();
    reader_->set_listener(&listener_, listener_mask_);
  }
  std::vector<eprosima::fastdds::dds::InstanceHandle_t> take_gone_writers() {
    return listener_.take_gone_writers();
  }

  // Samples dropped because their bytes did not decode, since the reader was created.
  std::uint64_t undecodable() const { return undecodable_.load(std::memory_order_relaxed); }

  eprosima::fastdds::dds::DataReader& get() { return *reader_; }

 private:
  Participant& participant_;
  detail::ReaderListener listener_;
  health::HealthCounters* counters_;
  eprosima::fastdds::dds::DataReader* reader_ = nullptr;
  T sample_;
  std::atomic<std::uint64_t> undecodable_{0};  // taken in Fast DDS's thread, read in the node's
  // What listener_ is called for (deadline misses from the start; set_data_handler and
  // watch_writer_liveliness add theirs).
  eprosima::fastdds::dds::StatusMask listener_mask_ =
      eprosima::fastdds::dds::StatusMask::requested_deadline_missed();
};

}  // namespace leanguard::dds
