// Sum tree and samplers: eq. (8) by a statistical test with a fixed seed.
#include <gtest/gtest.h>

#include <cmath>
#include <map>

#include "trackgym/replay/sampler.h"
#include "trackgym/replay/sum_tree.h"

namespace trackgym::replay {
namespace {

TEST(SumTreeTest, FindsTheSlotOfEachPrefixSumInterval) {
  SumTree tree(4);
  tree.Set(0, 1);
  tree.Set(1, 0);
  tree.Set(2, 3);
  tree.Set(3, 2);
  EXPECT_DOUBLE_EQ(tree.total(), 6);
  EXPECT_EQ(tree.Find(0.5), 0u);
  EXPECT_EQ(tree.Find(1.0), 2u);  // slot 1 is empty
  EXPECT_EQ(tree.Find(3.99), 2u);
  EXPECT_EQ(tree.Find(4.0), 3u);
  EXPECT_EQ(tree.Find(5.99), 3u);
  tree.Set(9, 4);  // grows
  EXPECT_GE(tree.capacity(), 10u);
  EXPECT_DOUBLE_EQ(tree.total(), 10);
  EXPECT_EQ(tree.Find(7.0), 9u);
  EXPECT_DOUBLE_EQ(tree.Get(2), 3);
}

// Chi-square statistic of observed counts against expected probabilities.
double ChiSquare(const std::map<uint64_t, int>& counts, const std::map<uint64_t, double>& expected, int n) {
  double chi = 0;
  for (const auto& [key, p] : expected) {
    const double e = p * n;
    const double o = counts.count(key) ? counts.at(key) : 0;
    chi += (o - e) * (o - e) / e;
  }
  return chi;
}

TEST(PrioritizedSamplerTest, FrequenciesMatchEquation8) {
  const double xi = 0.6;
  auto sampler = MakePrioritizedSampler(xi);
  const std::map<uint64_t, double> priorities{{11, 1.0}, {12, 2.0}, {13, 3.0}, {14, 4.0}, {15, 10.0}, {16, 0.5}};
  for (const auto& [k, p] : priorities) sampler->Insert(k, p);
  sampler->Insert(99, 7.0);
  sampler->Delete(99);  // a deleted key is never drawn
  sampler->Update(16, 0.25);
  std::map<uint64_t, double> expected;
  double total = 0;
  for (auto [k, p] : priorities) total += std::pow(k == 16 ? 0.25 : p, xi);
  for (auto [k, p] : priorities) expected[k] = std::pow(k == 16 ? 0.25 : p, xi) / total;

  std::mt19937_64 rng(2024);
  constexpr int kDraws = 200000;
  std::map<uint64_t, int> counts;
  for (int i = 0; i < kDraws; ++i) {
    const SampledKey s = sampler->Sample(rng);
    ASSERT_NE(s.key, 99u);
    ASSERT_NEAR(s.probability, expected.at(s.key), 1e-12) << "reported P(i) is eq. (8)";
    ++counts[s.key];
  }
  // 5 degrees of freedom: P(χ² > 20.5) = 0.001.
  EXPECT_LT(ChiSquare(counts, expected, kDraws), 20.5);
}

TEST(PrioritizedSamplerTest, ExponentZeroIsUniform) {
  auto sampler = MakePrioritizedSampler(0.0);
  for (uint64_t k = 0; k < 4; ++k) sampler->Insert(k, 1.0 + 10.0 * k);
  std::mt19937_64 rng(7);
  EXPECT_DOUBLE_EQ(sampler->Sample(rng).probability, 0.25);
}

TEST(UniformSamplerTest, FrequenciesAreUniformAfterDeletes) {
  auto sampler = MakeUniformSampler();
  for (uint64_t k = 0; k < 6; ++k) sampler->Insert(k, 100.0 * k);
  sampler->Delete(0);
  sampler->Delete(3);
  std::mt19937_64 rng(3);
  std::map<uint64_t, int> counts;
  constexpr int kDraws = 100000;
  for (int i = 0; i < kDraws; ++i) {
    const SampledKey s = sampler->Sample(rng);
    ASSERT_DOUBLE_EQ(s.probability, 0.25);
    ++counts[s.key];
  }
  EXPECT_EQ(counts.count(0), 0u);
  EXPECT_EQ(counts.count(3), 0u);
  EXPECT_LT(ChiSquare(counts, {{1, .25}, {2, .25}, {4, .25}, {5, .25}}, kDraws), 16.3);  // df 3, p 0.001
}

}  // namespace
}  // namespace trackgym::replay
