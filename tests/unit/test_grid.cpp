#include <gtest/gtest.h>

#include <stdexcept>

#include "grid/grid.hpp"

using namespace wingbeat::grid;

TEST(Grid, SpacingsAndSizes) {
  Grid g({{12, 8, 16}, {6.0, 4.0, 4.0}}, MPI_COMM_WORLD);
  EXPECT_DOUBLE_EQ(g.spacing(X), 0.5);
  EXPECT_DOUBLE_EQ(g.spacing(Y), 0.5);
  EXPECT_DOUBLE_EQ(g.spacing(Z), 0.25);
  EXPECT_DOUBLE_EQ(g.min_spacing(), 0.25);
  EXPECT_EQ(g.points(), 12u * 8u * 16u);
  EXPECT_EQ(g.padded_nx(), 14);
  EXPECT_EQ(g.nkx(), 7);
}

TEST(Grid, SlabsCoverTheBoxExactlyOnce) {
  for (auto order : {SpectralOrder::transposed, SpectralOrder::natural}) {
    Grid g({{8, 8, 8}, {1.0, 1.0, 1.0}}, MPI_COMM_WORLD, order);
    int counts[2] = {g.z_count(), g.s0_count()};
    MPI_Allreduce(MPI_IN_PLACE, counts, 2, MPI_INT, MPI_SUM, MPI_COMM_WORLD);
    EXPECT_EQ(counts[0], 8);
    EXPECT_EQ(counts[1], 8);
    EXPECT_GE(g.alloc_complex(), g.spectral_size());
    EXPECT_GE(2 * g.alloc_complex(), static_cast<std::size_t>(g.z_count()) * 8 * g.padded_nx());
  }
}

TEST(Grid, WavenumbersFollowFftOrderWithNyquistZeroedForDerivatives) {
  Grid g({{8, 8, 8}, {6.283185307179586, 3.141592653589793, 6.283185307179586}}, MPI_COMM_WORLD,
         SpectralOrder::transposed);
  // kx (spectral dim 2) runs 0..nx/2; Nyquist derivative wavenumber is 0, k² keeps it.
  EXPECT_EQ(g.m(2).front(), 0);
  EXPECT_EQ(g.m(2).back(), 4);
  EXPECT_DOUBLE_EQ(g.k(2)[1], 1.0);
  EXPECT_DOUBLE_EQ(g.k(2)[4], 0.0);
  EXPECT_DOUBLE_EQ(g.k2(2)[4], 16.0);
  // y has length π: 2π/L = 2.
  for (std::size_t j = 0; j < g.m(0).size(); ++j) {
    const int m = g.m(0)[j];
    EXPECT_EQ(m, Grid::mode_number(g.s0_begin() + static_cast<int>(j), 8));
    EXPECT_DOUBLE_EQ(g.k2(0)[j], 4.0 * m * m);
  }
}

TEST(Grid, RejectsBoxesThatCannotWork) {
  EXPECT_THROW(Grid({{7, 8, 8}, {1, 1, 1}}, MPI_COMM_WORLD), std::invalid_argument);
  EXPECT_THROW(Grid({{8, 8, 2}, {1, 1, 1}}, MPI_COMM_WORLD), std::invalid_argument);
  EXPECT_THROW(Grid({{8, 8, 8}, {1, -1, 1}}, MPI_COMM_WORLD), std::invalid_argument);
}

TEST(Grid, AutomaticOrderIsNaturalOnOneRankAndTransposedOnSeveral) {
  int ranks = 1;
  MPI_Comm_size(MPI_COMM_WORLD, &ranks);
  Grid g({{8, 8, 8}, {1.0, 1.0, 1.0}}, MPI_COMM_WORLD);
  EXPECT_EQ(g.order(), ranks > 1 ? SpectralOrder::transposed : SpectralOrder::natural);
}
