// MajorantGridTest: the cell footprint rules of MajorantGrid on synthetic values.
#include <gtest/gtest.h>

#include "scene/MajorantGrid.h"

using namespace ghost;

TEST(MajorantGrid, DomainCoversTheTrilinearSupport) {
    MajorantGrid m({0, 0, 0}, {20, 4, 9}, 8, 0.f);
    const MajorantGridHeader& h = m.header();
    EXPECT_EQ(h.origin, (int3{-1, -1, -1}));
    EXPECT_EQ(h.dims[0], 3u);  // [-1, 23) covers [-1, 21]
    EXPECT_EQ(h.dims[1], 1u);  // [-1, 7) covers [-1, 5]
    EXPECT_EQ(h.dims[2], 2u);  // [-1, 15) covers [-1, 10]
    EXPECT_EQ(m.cells().size(), 6u);
    EXPECT_EQ(m.maxValue(), 0.f);
}

TEST(MajorantGrid, AVoxelRaisesEveryCellWhoseWidenedFootprintHoldsIt) {
    // Cell c covers index [-1 + 8c, 7 + 8c); its lookups reach voxels [-1 + 8c, 7 + 8c], widened: [-2 + 8c, 8 + 8c].
    auto cellsRaisedBy = [](int x) {
        MajorantGrid m({0, 0, 0}, {40, 0, 0}, 8, 0.f);
        m.addValue({x, 0, 0}, {x, 0, 0}, 1.f);
        std::vector<uint32_t> raised;
        for (uint32_t c = 0; c < m.header().dims[0]; ++c)
            if (m.cells()[m.cellIndex(c, 0, 0)] == 1.f) raised.push_back(c);
        return raised;
    };
    EXPECT_EQ(cellsRaisedBy(10), (std::vector<uint32_t>{1}));
    EXPECT_EQ(cellsRaisedBy(7), (std::vector<uint32_t>{0, 1}));   // the first voxel of cell 1 is reached from cell 0
    EXPECT_EQ(cellsRaisedBy(8), (std::vector<uint32_t>{0, 1}));   // widened by one
    EXPECT_EQ(cellsRaisedBy(9), (std::vector<uint32_t>{1}));
    EXPECT_EQ(cellsRaisedBy(14), (std::vector<uint32_t>{1, 2}));  // widened low side of cell 2
    EXPECT_EQ(cellsRaisedBy(0), (std::vector<uint32_t>{0}));
}

TEST(MajorantGrid, TilesAndLookups) {
    MajorantGrid m({0, 0, 0}, {31, 31, 31}, 8, 0.f);
    m.addValue({0, 0, 0}, {3, 3, 3}, 2.f);        // a tile in the corner
    m.addValue({100, 100, 100}, {200, 200, 200}, 9.f);  // entirely outside: ignored
    m.addValue({16, 16, 16}, {16, 16, 16}, 0.5f);
    EXPECT_EQ(m.lookup({0.5f, 0.5f, 0.5f}), 2.f);
    EXPECT_EQ(m.lookup({-0.9f, 2.f, 2.f}), 2.f);
    EXPECT_EQ(m.lookup({30.f, 30.f, 30.f}), 0.f);
    EXPECT_EQ(m.lookup({16.2f, 15.9f, 16.f}), 0.5f);
    EXPECT_EQ(m.lookup({-5.f, 0.f, 0.f}), 0.f);  // outside the domain: the background
    EXPECT_EQ(m.maxValue(), 2.f);
    MajorantGrid fog({0, 0, 0}, {3, 3, 3}, 4, 0.25f);
    EXPECT_EQ(fog.lookup({100.f, 0.f, 0.f}), 0.25f);  // a non-zero background bounds everything
}
