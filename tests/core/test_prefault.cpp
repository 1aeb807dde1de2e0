// Tests plugin/src/core/prefault.cpp: filling pages ahead must never change what is in them, on
// any alignment; reservePrefaulted must behave as reserve and resizePrefaulted as resize.
#include "castor/core/prefault.hpp"

#include <gtest/gtest.h>

#include <cstdint>
#include <numeric>
#include <vector>

namespace castor {
namespace {

TEST(Prefault, KeepsTheContentsOfTheRangeAndAroundIt) {
  // 5 MB of a counting pattern (past the allocator's mmap threshold, so whole fresh pages), then
  // ranges that start and end inside pages, and an empty one.
  std::vector<std::uint32_t> v(5 << 18);
  std::iota(v.begin(), v.end(), 7u);
  prefaultPages(v.data(), v.size() * sizeof(std::uint32_t));
  prefaultPages(v.data() + 1001, 3 * 4096 + 17);
  prefaultPages(v.data() + 5, 0);
  for (std::size_t i = 0; i < v.size(); ++i)
    if (v[i] != 7u + i) FAIL() << "element " << i << " changed to " << v[i];
}

TEST(Prefault, ResizePrefaultedIsResize) {
  struct Terms {
    double a = 1.5;
    int b = -3;
  };
  std::vector<Terms> v;
  resizePrefaulted(v, 100000);
  ASSERT_EQ(v.size(), 100000u);
  EXPECT_GE(v.capacity(), v.size());
  for (const Terms& t : v) ASSERT_TRUE(t.a == 1.5 && t.b == -3);
  v[123].a = 2.0;
  resizePrefaulted(v, 200);  // shrinking keeps the first elements
  ASSERT_EQ(v.size(), 200u);
  EXPECT_EQ(v[123].a, 2.0);
  resizePrefaulted(v, 300000);  // growing keeps them too
  EXPECT_EQ(v[123].a, 2.0);
  EXPECT_EQ(v[299999].b, -3);
}

TEST(Prefault, ReservePrefaultedIsReserve) {
  // A table grown to the reserved size one element at a time keeps its buffer (views into it
  // stay valid, leg_terms_table.cpp) and its contents.
  std::vector<double> v = {0.25, -4.0};
  reservePrefaulted(v, 300000);
  ASSERT_EQ(v.size(), 2u);
  EXPECT_GE(v.capacity(), 300000u);
  EXPECT_EQ(v[0], 0.25);
  EXPECT_EQ(v[1], -4.0);
  const double* const buffer = v.data();
  for (std::size_t i = 2; i < 300000; ++i) v.push_back(0.5 * static_cast<double>(i));
  EXPECT_EQ(v.data(), buffer);
  EXPECT_EQ(v[299999], 0.5 * 299999.0);
  reservePrefaulted(v, 10);  // a smaller reserve changes nothing
  EXPECT_EQ(v.size(), 300000u);
  EXPECT_EQ(v.data(), buffer);
}

}  // namespace
}  // namespace castor
