#include "manava/core/bitset.h"

#include <gtest/gtest.h>

#include "manava/core/random.h"

namespace manava {
namespace {

TEST(Bitset, SetTestCountAcrossWordBoundary) {
  Bitset b(130);
  b.set(0);
  b.set(63);
  b.set(64);
  b.set(129);
  EXPECT_EQ(b.count(), 4u);
  EXPECT_TRUE(b.test(63));
  EXPECT_FALSE(b.test(62));
  b.reset(63);
  EXPECT_EQ(b.count(), 3u);
}

TEST(Bitset, FillAndFlipKeepTailZero) {
  Bitset b(70);
  b.fill();
  EXPECT_EQ(b.count(), 70u);
  b.flip();
  EXPECT_EQ(b.count(), 0u);
  b.set(3);
  EXPECT_EQ((~b).count(), 69u);
}

TEST(Bitset, AlgebraMatchesSetSemanticsOnRandomSets) {
  Rng rng(7);
  for (int trial = 0; trial < 20; ++trial) {
    const std::size_t n = 1 + static_cast<std::size_t>(rng.uniformInt(0, 300));
    Bitset a(n), b(n);
    std::vector<bool> va(n), vb(n);
    for (std::size_t i = 0; i < n; ++i) {
      va[i] = rng.bernoulli(0.4);
      vb[i] = rng.bernoulli(0.4);
      a.assign(i, va[i]);
      b.assign(i, vb[i]);
    }
    const Bitset u = a | b, x = a & b;
    Bitset d = a;
    d.subtract(b);
    std::size_t nu = 0, nx = 0;
    for (std::size_t i = 0; i < n; ++i) {
      EXPECT_EQ(u.test(i), va[i] || vb[i]);
      EXPECT_EQ(x.test(i), va[i] && vb[i]);
      EXPECT_EQ(d.test(i), va[i] && !vb[i]);
      nu += va[i] || vb[i];
      nx += va[i] && vb[i];
    }
    EXPECT_EQ(u.count(), nu);
    EXPECT_EQ(a.countAnd(b), nx);
    EXPECT_TRUE(x.isSubsetOf(a));
    EXPECT_TRUE(a.isSubsetOf(u));
  }
}

TEST(Bitset, ForEachVisitsInOrder) {
  Bitset b(200);
  for (std::size_t i : {5u, 64u, 65u, 199u}) b.set(i);
  std::vector<std::size_t> seen;
  b.forEach([&](std::size_t i) { seen.push_back(i); });
  EXPECT_EQ(seen, (std::vector<std::size_t>{5, 64, 65, 199}));
}

}  // namespace
}  // namespace manava
