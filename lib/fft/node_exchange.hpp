#pragma once
/// \file node_exchange.hpp
/// The all-to-all of a transpose, through memory that the ranks of one node share.
///
/// Why: on one node, MPI_Alltoallv moves a block in two steps: the sender packs it into its
/// own buffer, and then Open MPI copies it into the receiver's buffer through the kernel (CMA).
/// Here the sender packs straight into the receiver's shared window, so the pack is the only
/// copy, and the exchange is a barrier. On the project's 2-core machine a transform's pack,
/// exchange and read of 3 MB blocks took 0.73 ms this way against 1.31 ms through
/// MPI_Alltoallv (benchmarks/bench_exchange.cpp; docs/design/performance.md, "Transposes through
/// shared memory"). Where the ranks are not all on one node it falls back to MPI_Alltoallv of
/// the same blocks, with the same results bit for bit.
///
/// Use: per exchange, write the block for every rank r at outgoing(layout, r) (the rank's own
/// block included: it never goes through MPI), call exchange(layout) on every rank, read the
/// block from each rank r at incoming(layout, r), then call release() on every rank. Layouts
/// are alternative count sets (a transform's backward and forward directions) sharing one
/// buffer. One buffer and two barriers per exchange, rather than two buffers used in turn and
/// one barrier: as fast on the coarse tunnel bee (both 6–7 % off its step against
/// MPI_Alltoallv), and 14 MB less resident memory per rank there.

#include <mpi.h>

#include <cstddef>
#include <vector>

#include "fft/field.hpp"

namespace wingbeat::fft {

class NodeExchange {
 public:
  /// automatic: shared windows where every rank of comm is on one node, else MPI_Alltoallv.
  enum class Mode { automatic, alltoallv };
  /// Complex numbers this rank sends to and receives from each rank of comm, per layout.
  struct Layout {
    std::vector<std::size_t> send, recv;
  };
  /// Collective over comm. Throws std::invalid_argument where the counts of the ranks do not
  /// match (what r sends to s must be what s receives from r).
  NodeExchange(MPI_Comm comm, const std::vector<Layout>& layouts, Mode mode = Mode::automatic);
  ~NodeExchange();
  NodeExchange(const NodeExchange&) = delete;
  NodeExchange& operator=(const NodeExchange&) = delete;

  Complex* outgoing(int layout, int rank);
  const Complex* incoming(int layout, int rank) const;
  /// Collective: after it, every rank's incoming blocks hold what the others wrote.
  void exchange(int layout);
  /// Collective: this rank has read its incoming blocks (call it before the next exchange's
  /// blocks are written; through shared windows a faster rank would otherwise write over them).
  void release();
  /// Whether the blocks travel through shared windows (else MPI_Alltoallv).
  bool shared() const { return win_ != MPI_WIN_NULL; }

  /// The mode the environment asks for: WINGBEAT_TRANSPOSE=alltoallv forces MPI_Alltoallv (to
  /// compare the two); unset or "auto" is automatic; anything else is an error naming it.
  static Mode mode_from_environment();

 private:
  struct AlltoallvCounts {
    std::vector<int> send, send_displs, recv, recv_displs;
  };

  MPI_Comm comm_;
  int rank_ = 0, ranks_ = 1;
  std::vector<std::vector<std::size_t>> recv_displs_;  // [layout][sender]: offset in my buffer
  // Shared mode: one buffer per rank, its window.
  MPI_Comm node_ = MPI_COMM_NULL;
  MPI_Win win_ = MPI_WIN_NULL;
  std::vector<Complex*> window_of_;                     // [rank]: start of its window
  std::vector<std::vector<std::size_t>> peer_displs_;   // [layout][receiver]: my offset there
  // Alltoallv mode: my own block is written into recv_, the others into send_.
  std::vector<Complex> send_, recv_;
  std::vector<std::vector<std::size_t>> send_displs_;  // [layout][receiver]
  std::vector<AlltoallvCounts> counts_;                // [layout]: what MPI_Alltoallv is given
};

}  // namespace wingbeat::fft
