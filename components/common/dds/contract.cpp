#include "components/common/dds/contract.hpp"

#include <fastcdr/Cdr.h>
#include <fastcdr/FastBuffer.h>
#include <fastcdr/exceptions/Exception.h>
#include <spdlog/fmt/fmt.h>
#include <spdlog/spdlog.h>

#include <utility>

namespace leanguard::dds {
namespace {

const std::string kCause = "contract mismatch";

// The peer in the node's health detail (at most 128 characters in all).
std::string short_text(const msg::ComponentHealth& peer) {
  return fmt::format("{} (instance {}) {}", peer.component_name().to_string(), peer.instance_id(),
                     to_string(contract_of(peer)));
}

}  // namespace

namespace detail {

bool decode_health_prefix(eprosima::fastrtps::rtps::SerializedPayload_t* payload,
                          msg::ComponentHealth* health) {
  using eprosima::fastcdr::Cdr;
  try {
    eprosima::fastcdr::FastBuffer buffer(reinterpret_cast<char*>(payload->data), payload->length);
    Cdr cdr(buffer, Cdr::DEFAULT_ENDIAN, Cdr::DDS_CDR);
    cdr.read_encapsulation();
    std::uint32_t version = 0;
    std::uint64_t hash = 0;
    std::string name;
    std::uint32_t instance = 0;
    cdr >> version >> hash >> name >> instance;
    if (Contract{version, hash} == kContract) return false;  // ours, and yet malformed
    *health = msg::ComponentHealth();
    health->contract_version(version);
    health->contract_hash(hash);
    health->component_name(name.substr(0, 32));
    health->instance_id(instance);
    return true;
  } catch (const eprosima::fastcdr::exception::Exception&) {
    return false;
  }
}

}  // namespace detail

std::string to_string(const Contract& contract) {
  return fmt::format("v{} hash {:016x}", contract.version, contract.hash);
}

Contract contract_of(const msg::ComponentHealth& health) {
  return {health.contract_version(), health.contract_hash()};
}

std::optional<std::string> contract_refusal(const msg::ComponentHealth& peer,
                                            const std::string& this_process, const Contract& ours) {
  const Contract theirs = contract_of(peer);
  if (theirs == ours) return std::nullopt;
  return fmt::format("{} (instance {}) speaks contract {}, this process ({}) {}: refused",
                     peer.component_name().to_string(), peer.instance_id(), to_string(theirs),
                     this_process, to_string(ours));
}

ContractWatch::ContractWatch(Participant& participant, health::HealthCounters& counters,
                             std::string this_process)
    : counters_(counters),
      this_process_(this_process),
      peers_(participant, nullptr, std::move(this_process), [this] { take_gone(); }) {
  // Only ever from the listener's thread, which holds the reader's lock: taking from the
  // constructor's thread under mutex_ could deadlock against it. Samples that came before the
  // handler are taken with the next one (each peer publishes health at least every 0.5 s).
  peers_.reader().set_data_handler([this] { take(); });
}

std::uint64_t ContractWatch::refused() const {
  std::lock_guard lock(mutex_);
  return refused_total_;
}

void ContractWatch::take() {
  std::lock_guard lock(mutex_);
  peers_.take({}, [this](const msg::ComponentHealth& peer, const std::string& refusal) {
    spdlog::error("{}", refusal);
    ++refused_total_;
    refused_now_.insert(short_text(peer));
    update_cause();
  });
}

void ContractWatch::take_gone() {
  std::lock_guard lock(mutex_);
  bool changed = false;
  for (const PeerHealth::Gone& gone : peers_.take_gone()) {
    if (gone.refused) changed |= refused_now_.erase(short_text(gone.last)) > 0;
  }
  if (changed) update_cause();
}

void ContractWatch::update_cause() {
  if (refused_now_.empty()) {
    counters_.clear_degraded_cause(kCause);
    return;
  }
  std::string text = kCause + ":";
  for (const std::string& refusal : refused_now_) text += " " + refusal + ";";
  text.pop_back();
  counters_.set_degraded_cause(kCause, text);
}

}  // namespace leanguard::dds
