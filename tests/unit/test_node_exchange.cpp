// The transposes' all-to-all (fft/node_exchange): every block arrives where its receiver reads
// it, through shared windows and through MPI_Alltoallv alike, also where a faster rank goes on
// to the next exchange while a slower one still reads; bad counts and a bad WINGBEAT_TRANSPOSE
// are clear errors.
#include <gtest/gtest.h>
#include <mpi.h>

#include <chrono>
#include <cstdlib>
#include <stdexcept>
#include <string>
#include <thread>

#include "fft/node_exchange.hpp"

using namespace wingbeat;
using fft::Complex;
using fft::NodeExchange;

namespace {

int rank_of(MPI_Comm c) {
  int r = 0;
  MPI_Comm_rank(c, &r);
  return r;
}

int size_of(MPI_Comm c) {
  int n = 0;
  MPI_Comm_size(c, &n);
  return n;
}

/// Block sizes that differ per sender, receiver and layout, one of them empty.
std::size_t count(int layout, int from, int to) {
  if (layout == 1 && from == 0 && to == 1) return 0;
  return static_cast<std::size_t>(3 + 5 * from + 7 * to + 11 * layout);
}

/// What sender `from` writes at index i of its block for `to` in exchange number `round`.
Complex value(int round, int from, int to, std::size_t i) {
  return {1000.0 * round + 100.0 * from + 10.0 * to, static_cast<double>(i)};
}

std::vector<NodeExchange::Layout> layouts(int me, int P) {
  std::vector<NodeExchange::Layout> out(2);
  for (int l = 0; l < 2; ++l)
    for (int r = 0; r < P; ++r) {
      out[l].send.push_back(count(l, me, r));
      out[l].recv.push_back(count(l, r, me));
    }
  return out;
}

/// Ten exchanges alternating between the two layouts. After each, rank 0 waits 20 ms before it
/// reads, while the other ranks go on to the next exchange: until rank 0 releases, its blocks
/// must still be those of this exchange.
void exchange_and_check(NodeExchange::Mode mode) {
  const MPI_Comm comm = MPI_COMM_WORLD;
  const int me = rank_of(comm), P = size_of(comm);
  NodeExchange x(comm, layouts(me, P), mode);
  for (int round = 0; round < 10; ++round) {
    const int l = round % 2;
    for (int r = 0; r < P; ++r) {
      Complex* out = x.outgoing(l, r);
      for (std::size_t i = 0; i < count(l, me, r); ++i) out[i] = value(round, me, r, i);
    }
    x.exchange(l);
    if (me == 0) std::this_thread::sleep_for(std::chrono::milliseconds(20));
    int wrong = 0;
    for (int s = 0; s < P; ++s) {
      const Complex* in = x.incoming(l, s);
      for (std::size_t i = 0; i < count(l, s, me); ++i) wrong += in[i] != value(round, s, me, i);
    }
    x.release();
    EXPECT_EQ(wrong, 0) << "rank " << me << ", exchange " << round;
  }
}

bool all_ranks_on_one_node() {
  MPI_Comm node;
  MPI_Comm_split_type(MPI_COMM_WORLD, MPI_COMM_TYPE_SHARED, 0, MPI_INFO_NULL, &node);
  int here = size_of(node) == size_of(MPI_COMM_WORLD), all = 0;
  MPI_Comm_free(&node);
  MPI_Allreduce(&here, &all, 1, MPI_INT, MPI_MIN, MPI_COMM_WORLD);
  return all != 0;
}

}  // namespace

TEST(NodeExchange, EveryBlockArrivesThroughSharedWindowsAndStaysUntilReleased) {
  exchange_and_check(NodeExchange::Mode::automatic);
  const int P = size_of(MPI_COMM_WORLD);
  NodeExchange x(MPI_COMM_WORLD, layouts(rank_of(MPI_COMM_WORLD), P), NodeExchange::Mode::automatic);
  EXPECT_EQ(x.shared(), P > 1 && all_ranks_on_one_node());
}

TEST(NodeExchange, EveryBlockArrivesThroughAlltoallv) {
  exchange_and_check(NodeExchange::Mode::alltoallv);
  NodeExchange x(MPI_COMM_WORLD, layouts(rank_of(MPI_COMM_WORLD), size_of(MPI_COMM_WORLD)),
                 NodeExchange::Mode::alltoallv);
  EXPECT_FALSE(x.shared());
}

TEST(NodeExchange, CountsThatDoNotMatchAreAnErrorOnEveryRank) {
  const int me = rank_of(MPI_COMM_WORLD), P = size_of(MPI_COMM_WORLD);
  for (auto mode : {NodeExchange::Mode::automatic, NodeExchange::Mode::alltoallv}) {
    // Rank 0 expects one number more from the last rank than that rank sends (on one rank:
    // its own receive count differs from its own send count).
    auto bad = layouts(me, P);
    if (me == 0) bad[0].recv[P - 1] += 1;
    EXPECT_THROW(NodeExchange(MPI_COMM_WORLD, bad, mode), std::invalid_argument);
    auto short_layout = layouts(me, P);
    short_layout[1].send.pop_back();
    EXPECT_THROW(NodeExchange(MPI_COMM_WORLD, short_layout, mode), std::invalid_argument);
  }
}

TEST(NodeExchange, TheEnvironmentChoosesTheModeAndABadValueIsNamed) {
  unsetenv("WINGBEAT_TRANSPOSE");
  EXPECT_EQ(NodeExchange::mode_from_environment(), NodeExchange::Mode::automatic);
  setenv("WINGBEAT_TRANSPOSE", "alltoallv", 1);
  EXPECT_EQ(NodeExchange::mode_from_environment(), NodeExchange::Mode::alltoallv);
  setenv("WINGBEAT_TRANSPOSE", "auto", 1);
  EXPECT_EQ(NodeExchange::mode_from_environment(), NodeExchange::Mode::automatic);
  setenv("WINGBEAT_TRANSPOSE", "shm", 1);
  try {
    (void)NodeExchange::mode_from_environment();
    ADD_FAILURE() << "no error for WINGBEAT_TRANSPOSE=shm";
  } catch (const std::invalid_argument& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find("WINGBEAT_TRANSPOSE='shm'"), std::string::npos) << what;
    EXPECT_NE(what.find("auto, alltoallv"), std::string::npos) << what;
  }
  unsetenv("WINGBEAT_TRANSPOSE");
}
