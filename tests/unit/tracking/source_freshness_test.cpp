// tracking::SourceFreshness against its rule (components/common/tracking/source_freshness.hpp):
// accepted exactly when the seq moves ahead within the bound in one incarnation, or the
// incarnation changes; an implausible seq leaves the track alone; an implausible anchor costs
// one good sample, never more.
#include "components/common/tracking/source_freshness.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cstdint>
#include <random>

namespace leanguard::tracking {
namespace {

constexpr std::uint64_t kA = 0xA11CE;
constexpr std::uint64_t kB = 0xB0B;
constexpr std::uint64_t kForged = 1'000'000'000;

TEST(SourceFreshness, AStreamInOrderIsAcceptedWithGapsWithinTheBound) {
  SourceFreshness f(100);
  EXPECT_EQ(f.judge(kA, 5), Freshness::kFirst);  // a consumer may join mid-ride
  EXPECT_EQ(f.judge(kA, 6), Freshness::kNewer);
  EXPECT_EQ(f.judge(kA, 106), Freshness::kNewer);  // 99 samples lost: the bound itself
  EXPECT_EQ(f.judge(kA, 106), Freshness::kRepeat);
  EXPECT_EQ(f.judge(kA, 100), Freshness::kOlder);
  EXPECT_EQ(f.newest_seq(), 106u);
}

TEST(SourceFreshness, AForgedSeqFromTheSameWriterIsRejectedAndGoodOnesKeepFlowing) {
  SourceFreshness f;
  for (std::uint64_t k = 1; k <= 50; ++k) ASSERT_TRUE(accepted(f.judge(kA, k)));
  EXPECT_EQ(f.judge(kA, kForged), Freshness::kImplausible);
  for (std::uint64_t k = 51; k <= 100; ++k) ASSERT_EQ(f.judge(kA, k), Freshness::kNewer) << k;
  EXPECT_EQ(f.newest_seq(), 100u);
  // Below zero by more than the bound is as implausible (a seq far behind).
  SourceFreshness g(10);
  for (std::uint64_t k = 1; k <= 50; ++k) g.judge(kA, k);
  EXPECT_EQ(g.judge(kA, 3), Freshness::kImplausible);
  EXPECT_EQ(g.judge(kA, 51), Freshness::kNewer);
}

TEST(SourceFreshness, ANewWriterIsAcceptedAtOnceWhateverItsSeq) {
  SourceFreshness f;
  for (std::uint64_t k = 1; k <= 5000; ++k) f.judge(kA, k);
  EXPECT_EQ(f.judge(kA, kForged), Freshness::kImplausible);
  // The restarted plant counts from 1 again: its first sample is in.
  EXPECT_EQ(f.judge(kB, 1), Freshness::kNewIncarnation);
  EXPECT_TRUE(restarted(Freshness::kNewIncarnation));
  EXPECT_EQ(f.judge(kB, 2), Freshness::kNewer);
  EXPECT_EQ(f.incarnation(), kB);
  // A forged sample of yet another incarnation is a writer too; the real one takes over again
  // at its next sample.
  EXPECT_EQ(f.judge(kA, kForged), Freshness::kNewIncarnation);
  EXPECT_EQ(f.judge(kB, 3), Freshness::kNewIncarnation);
  EXPECT_EQ(f.judge(kB, 4), Freshness::kNewer);
}

TEST(SourceFreshness, AnImplausibleAnchorCostsOneGoodSample) {
  // The first sample this consumer sees is forged, with the real writer's incarnation.
  SourceFreshness f;
  EXPECT_EQ(f.judge(kA, kForged), Freshness::kFirst);
  EXPECT_EQ(f.judge(kA, 700), Freshness::kImplausible);
  EXPECT_EQ(f.judge(kA, 701), Freshness::kReanchored);
  for (std::uint64_t k = 702; k <= 800; ++k) ASSERT_EQ(f.judge(kA, k), Freshness::kNewer);
  // A forged seq ahead within the bound was accepted: the good ones behind it are older, and
  // the second of them re-anchors.
  SourceFreshness g(10000);
  for (std::uint64_t k = 1; k <= 10; ++k) g.judge(kA, k);
  EXPECT_EQ(g.judge(kA, 9000), Freshness::kNewer);
  EXPECT_EQ(g.judge(kA, 11), Freshness::kOlder);
  EXPECT_EQ(g.judge(kA, 12), Freshness::kReanchored);
  EXPECT_EQ(g.judge(kA, 13), Freshness::kNewer);
}

TEST(SourceFreshness, WhateverCameBeforeAtMostOneGoodSampleIsLost) {
  // Random forged samples (random seqs, plausible ones too, of the real incarnation or others)
  // interleaved with the real stream; once they stop, at most the first good sample is
  // rejected and every one after it is accepted.
  std::mt19937_64 rng(7);
  for (int trial = 0; trial < 2000; ++trial) {
    SourceFreshness f(10000);
    std::uint64_t k = 1;
    const int attacked = static_cast<int>(rng() % 200);
    for (int i = 0; i < attacked; ++i, ++k) {
      for (int n = static_cast<int>(rng() % 4); n > 0; --n) {
        const std::uint64_t incarnation = rng() % 3 ? kA : rng() % 4;
        const std::uint64_t seq = rng() % 2 ? rng() : k + rng() % 20000 - rng() % 20;
        f.judge(incarnation, seq);
      }
      f.judge(kA, k);
    }
    int rejected = 0;
    for (int i = 0; i < 20; ++i, ++k) {
      if (!accepted(f.judge(kA, k))) {
        ++rejected;
        ASSERT_EQ(i, 0) << "trial " << trial << ": good sample " << i << " rejected";
      }
    }
    EXPECT_LE(rejected, 1);
  }
}

}  // namespace
}  // namespace leanguard::tracking
