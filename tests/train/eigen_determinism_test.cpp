// The training tools pin Eigen's cache sizes at compile time (editor_tools/CMakeLists.txt):
// Eigen sizes the blocks of its products, and so the order of their sums, from them, and
// would otherwise read them from the CPU, giving other weights on another machine.
#include <gtest/gtest.h>

#include <Eigen/Core>

namespace {

TEST(EigenDeterminism, CacheSizesArePinnedNotReadFromTheCpu) {
  EXPECT_EQ(Eigen::l1CacheSize(), 49152);
  EXPECT_EQ(Eigen::l2CacheSize(), 2097152);
  EXPECT_EQ(Eigen::l3CacheSize(), 2097152);
}

}  // namespace
