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

// The occupancy bits against their definition, counted by brute force: dual cell d is occupied when one of the
// voxels d + {0,1}^3 holds a value above 0. Random sparse voxels (a few negative or zero, which occupy nothing)
// and a tile, for several brick sizes (rows of one and two words); a bit set or missed for any dual cell of the
// domain fails it.
TEST(MajorantGrid, OccupancyBitsMarkTheDualCellsWithACornerAboveZero) {
    for (uint32_t brick : {2u, 3u, 4u, 8u}) {
        SCOPED_TRACE("brick " + std::to_string(brick));
        const int3 lo{-3, 2, 5}, hi{40, 12, 20};  // rows of 48-56 dual cells: two words
        MajorantGrid m(lo, hi, brick, 0.f);
        ASSERT_TRUE(m.hasOccupancy());
        ASSERT_EQ(m.occupancyWordsPerRow(), 2u);
        std::vector<std::pair<int3, float>> voxels;
        uint32_t state = 12345u;
        auto next = [&state](int n) {
            state = state * 1664525u + 1013904223u;
            return int((state >> 8) % uint32_t(n));
        };
        for (int i = 0; i < 80; ++i) {
            const int3 c{lo[0] + next(hi[0] - lo[0] + 1), lo[1] + next(hi[1] - lo[1] + 1), lo[2] + next(hi[2] - lo[2] + 1)};
            const float v = i % 8 == 0 ? -1.f : (i % 8 == 1 ? 0.f : 0.5f);
            voxels.push_back({c, v});
            m.addValue(c, c, v);
        }
        const int3 tileLo{8, 8, 8}, tileHi{11, 11, 11};
        m.addValue(tileLo, tileHi, 2.f);
        m.finishOccupancy();
        auto above = [&](int3 v) {
            bool in = true;
            for (int a = 0; a < 3; ++a) in = in && v[a] >= tileLo[a] && v[a] <= tileHi[a];
            if (in) return true;
            for (const auto& [c, value] : voxels)
                if (c == v && value > 0.f) return true;
            return false;
        };
        const MajorantGridHeader& h = m.header();
        int occupied = 0, mismatched = 0;
        for (int z = h.origin[2] - 2; z < h.origin[2] + int(h.dims[2] * brick) + 2; ++z)
            for (int y = h.origin[1] - 2; y < h.origin[1] + int(h.dims[1] * brick) + 2; ++y)
                for (int x = h.origin[0] - 2; x < h.origin[0] + int(h.dims[0] * brick) + 2; ++x) {
                    bool expected = false;
                    for (int k = 0; k < 8; ++k) expected = expected || above({x + (k & 1), y + ((k >> 1) & 1), z + (k >> 2)});
                    occupied += expected;
                    mismatched += m.occupied({x, y, z}) != expected;
                }
        EXPECT_EQ(mismatched, 0);
        EXPECT_GT(occupied, 64 + 8 * 20);  // the tile's 5^3 dual cells and most of the voxels' 8
        EXPECT_EQ(m.occupancy().size(), size_t(m.occupancyWordsPerRow()) * h.dims[1] * brick * h.dims[2] * brick);
    }
    // Not kept: asked not to, or a non-zero background (every dual cell would count).
    EXPECT_FALSE(MajorantGrid({0, 0, 0}, {7, 7, 7}, 4, 0.f, false).hasOccupancy());
    EXPECT_FALSE(MajorantGrid({0, 0, 0}, {7, 7, 7}, 4, 0.25f).hasOccupancy());
}
