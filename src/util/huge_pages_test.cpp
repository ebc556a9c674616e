#include "util/huge_pages.hpp"

#include <gtest/gtest.h>

#include <cstdint>
#include <numeric>
#include <vector>

namespace nicemesh::util {
namespace {

TEST(HugePageAllocator, LargeArraysAreAlignedToHugePagesAndHoldTheirValues) {
  std::vector<std::uint32_t, HugePageAllocator<std::uint32_t>> big(5'000'000);  // 20 MB
  std::iota(big.begin(), big.end(), 0u);
#if defined(__linux__) && defined(MADV_HUGEPAGE)
  EXPECT_EQ(reinterpret_cast<std::uintptr_t>(big.data()) % HugePageAllocator<std::uint32_t>::kHuge, 0u);
#endif
  big.resize(9'000'000);  // grows through a second large block
  EXPECT_EQ(big[4'999'999], 4'999'999u);
  EXPECT_EQ(big[8'999'999], 0u);
  std::vector<int, HugePageAllocator<int>> small(10, 7);  // plain operator new
  EXPECT_EQ(small[9], 7);
}

TEST(UninitArray, KeepsWhatIsWrittenAndMoves) {
  UninitArray<std::uint64_t> a(3'000'000);
  a[0] = 1;
  a[2'999'999] = 2;
  UninitArray<std::uint64_t> b = std::move(a);
  EXPECT_EQ(a.size(), 0u);
  EXPECT_EQ(b.size(), 3'000'000u);
  EXPECT_EQ(b[0], 1u);
  EXPECT_EQ(b[2'999'999], 2u);
  b = UninitArray<std::uint64_t>(4);
  b[3] = 5;
  EXPECT_EQ(b[3], 5u);
}

}  // namespace
}  // namespace nicemesh::util
