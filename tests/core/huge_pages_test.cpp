#include "core/huge_pages.h"

#include <cstdint>
#include <cstring>

#include <gtest/gtest.h>

namespace bumpview::core {
namespace {

TEST(HugePages, RoundUpKeepsSmallBlocksAndRoundsLargeOnesToWholePages) {
    EXPECT_EQ(hugePageRoundUp(0), 0u);
    EXPECT_EQ(hugePageRoundUp(4096), 4096u);
    EXPECT_EQ(hugePageRoundUp(kHugePageBytes / 2 - 1), kHugePageBytes / 2 - 1);
    EXPECT_EQ(hugePageRoundUp(kHugePageBytes / 2), kHugePageBytes);
    EXPECT_EQ(hugePageRoundUp(kHugePageBytes), kHugePageBytes);
    EXPECT_EQ(hugePageRoundUp(kHugePageBytes + 1), 2 * kHugePageBytes);
    EXPECT_EQ(hugePageRoundUp(7 * kHugePageBytes / 2), 4 * kHugePageBytes);
}

TEST(HugePages, LargeBlocksAreAlignedToAHugePageAndWritable) {
    for (const std::size_t bytes : {std::size_t{64}, kHugePageBytes - 16, kHugePageBytes, 3 * kHugePageBytes}) {
        SCOPED_TRACE(bytes);
        void* p = allocateHugePageBlock(bytes, 64);
        ASSERT_NE(p, nullptr);
        const auto address = reinterpret_cast<std::uintptr_t>(p);
        EXPECT_EQ(address % 64, 0u);
        if (bytes >= kHugePageBytes) {
            EXPECT_EQ(address % kHugePageBytes, 0u);
        }
        std::memset(p, 0xab, bytes);
        EXPECT_EQ(static_cast<unsigned char*>(p)[bytes - 1], 0xab);
        freeHugePageBlock(p, bytes, 64);
    }
}

}  // namespace
}  // namespace bumpview::core
