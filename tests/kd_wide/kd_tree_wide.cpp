// The k-d tree's tests again with its wide-vector code path (64-point buckets, 64-bit comparison
// masks) forced on, whatever the instruction set this is compiled for: the default test build
// has no AVX2, so its test_planning covers only the narrow path. A separate executable, so that
// the two variants of the tree's inline functions never meet in one program; tests/CMakeLists.txt
// defines PROXEMICS_KD_WIDE_VECTORS=1 for it, before any header.
#include <proxemics/planning/detail/kd_tree.hpp>
#if !PROXEMICS_KD_WIDE_VECTORS
#error "test_kd_wide must be built with PROXEMICS_KD_WIDE_VECTORS=1"
#endif
#include "../planning/kd_tree.cpp"

#include <catch2/catch.hpp>

TEST_CASE("the wide path is the one under test") {
  STATIC_REQUIRE(proxemics::planning::detail::KdTree<2>::bucket_size == 64);
}
