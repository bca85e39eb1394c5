#pragma once
// Whether a sample is newer than what a consumer has of its source (docs/system.md,
// "Freshness"): judged by the writer incarnation and the sequence number its header carries
// (header.source_incarnation, header.source_seq), per vehicle and per input stream. One rule for
// road_map, risk_estimator and warning_arbiter, so that no input can make one of them drop a
// vehicle's later samples as stale while the others serve it:
//
// - Another incarnation than the track's is a restarted (or replaced) writer: accepted at once,
//   and the consumer forgets what it kept of the old one. Incarnations are random numbers with
//   no order, so the last one seen is the current one.
// - Within one incarnation, seq moves by at most max_seq_step either way (best-effort loss skips
//   seqs, never millions). A sample beyond it is implausible, forged or corrupted: rejected and
//   counted, and it leaves the track alone.
// - A track that was anchored on an implausible sample (the first one a consumer saw was forged,
//   or a forged seq ahead within the bound was accepted) must not blind the vehicle: a sample
//   that continues the rejected sample before it (ahead of it within the bound) re-anchors the
//   track. Once forged samples stop, one good sample is lost, never more.
//
// Pure and allocation-free; the caller keeps one per vehicle and stream.

#include <cstdint>

namespace leanguard::tracking {

// Largest seq step within one incarnation: 10 s of samples at 1 kHz, the fastest output rate.
inline constexpr std::uint64_t kDefaultMaxSeqStep = 10000;

enum class Freshness {
  kFirst,           // the track's first sample: accepted, the track's anchor
  kNewer,           // same incarnation, ahead of the newest within the bound: accepted
  kNewIncarnation,  // another incarnation: accepted; what the old one left is to be forgotten
  kReanchored,      // agrees with the rejected sample before it: accepted as a new anchor
  kRepeat,          // the newest seq again
  kOlder,           // behind the newest, within the bound
  kImplausible,     // beyond the bound either way: rejected, counted
};

inline bool accepted(Freshness f) {
  return f == Freshness::kFirst || f == Freshness::kNewer || f == Freshness::kNewIncarnation ||
         f == Freshness::kReanchored;
}

// The track starts over: what was kept under the old anchor no longer compares with the new one.
inline bool restarted(Freshness f) {
  return f == Freshness::kNewIncarnation || f == Freshness::kReanchored;
}

inline const char* to_string(Freshness f) {
  switch (f) {
    case Freshness::kFirst:
      return "first";
    case Freshness::kNewer:
      return "newer";
    case Freshness::kNewIncarnation:
      return "new incarnation";
    case Freshness::kReanchored:
      return "re-anchored";
    case Freshness::kRepeat:
      return "repeated seq";
    case Freshness::kOlder:
      return "older seq";
    case Freshness::kImplausible:
      return "implausible seq jump";
  }
  return "?";
}

class SourceFreshness {
 public:
  SourceFreshness() = default;
  explicit SourceFreshness(std::uint64_t max_seq_step) : max_step_(max_seq_step) {}

  // Judges one sample and, when it is accepted, makes it the newest.
  Freshness judge(std::uint64_t incarnation, std::uint64_t seq) {
    if (!anchored_) return anchor(incarnation, seq, Freshness::kFirst);
    if (incarnation != incarnation_) return anchor(incarnation, seq, Freshness::kNewIncarnation);
    if (seq > newest_ && seq - newest_ <= max_step_) {
      newest_ = seq;
      return Freshness::kNewer;
    }
    // Not ahead of the newest: unless it continues the rejected sample before it (then the
    // newest was the implausible one), it is rejected, and the one the next rejected sample is
    // compared with. A repeat never becomes that sample: a writer repeating itself must not
    // re-anchor its own track.
    if (has_candidate_ && seq > candidate_seq_ && seq - candidate_seq_ <= max_step_)
      return anchor(incarnation, seq, Freshness::kReanchored);
    if (seq == newest_) return Freshness::kRepeat;
    has_candidate_ = true;
    candidate_seq_ = seq;
    return seq < newest_ && newest_ - seq <= max_step_ ? Freshness::kOlder
                                                       : Freshness::kImplausible;
  }

  bool anchored() const { return anchored_; }
  std::uint64_t incarnation() const { return incarnation_; }
  std::uint64_t newest_seq() const { return newest_; }

 private:
  Freshness anchor(std::uint64_t incarnation, std::uint64_t seq, Freshness why) {
    anchored_ = true;
    incarnation_ = incarnation;
    newest_ = seq;
    has_candidate_ = false;
    return why;
  }

  std::uint64_t max_step_ = kDefaultMaxSeqStep;
  bool anchored_ = false;
  std::uint64_t incarnation_ = 0;
  std::uint64_t newest_ = 0;
  bool has_candidate_ = false;
  std::uint64_t candidate_seq_ = 0;
};

// A new writer incarnation for a state source's run (the plant's, a replay's): nonzero and
// random, so that consumers tell this run's seqs from a previous run's by it. It must differ
// between runs, not be secret.
std::uint64_t new_writer_incarnation();

}  // namespace leanguard::tracking
