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

}  // namespace
}  // namespace nicemesh::util
