#pragma once
// The tally of a cell-by-cell check of an imported grid against sampled shape coverage
// (tiled_objects_test, tiled_tile_shapes_test): a cell is judged only where the sampled
// truth is sure (must and may block agree), and every judged mismatch fails the test.
#include <gtest/gtest.h>

namespace sgrl::test {

struct CoverageVerdict {
  int checked = 0, skipped = 0, blocked = 0, mismatches = 0;

  /// One cell (column, row in the map's own top-down rows) that the import blocked or not.
  void record(bool blockedCell, bool mustBlock, bool mayBlock, int column, int row) {
    blocked += blockedCell;
    if (mustBlock != mayBlock) {
      ++skipped;
      return;
    }
    ++checked;
    mismatches += blockedCell != mustBlock;
    if (blockedCell != mustBlock) ADD_FAILURE() << "tile (" << column << ", " << row << ") blocked " << blockedCell;
  }
};

}  // namespace sgrl::test
