#include "fft/node_exchange.hpp"

#include <algorithm>
#include <climits>
#include <cstdlib>
#include <numeric>
#include <stdexcept>
#include <string>
#include <utility>

namespace wingbeat::fft {

namespace {

std::vector<std::size_t> offsets(const std::vector<std::size_t>& counts) {
  std::vector<std::size_t> d(counts.size(), 0);
  for (std::size_t r = 1; r < counts.size(); ++r) d[r] = d[r - 1] + counts[r - 1];
  return d;
}

std::size_t total(const std::vector<std::size_t>& counts) {
  return std::accumulate(counts.begin(), counts.end(), std::size_t{0});
}

bool all_on_one_node(MPI_Comm comm, MPI_Comm& node) {
  MPI_Comm_split_type(comm, MPI_COMM_TYPE_SHARED, 0, MPI_INFO_NULL, &node);
  int size = 0, node_size = 0, everywhere = 0;
  MPI_Comm_size(comm, &size);
  MPI_Comm_size(node, &node_size);
  const int mine = node_size == size ? 1 : 0;
  MPI_Allreduce(&mine, &everywhere, 1, MPI_INT, MPI_MIN, comm);
  if (everywhere) return true;
  MPI_Comm_free(&node);
  return false;
}

}  // namespace

NodeExchange::Mode NodeExchange::mode_from_environment() {
  const char* v = std::getenv("WINGBEAT_TRANSPOSE");
  if (!v || std::string(v).empty() || std::string(v) == "auto") return Mode::automatic;
  if (std::string(v) == "alltoallv") return Mode::alltoallv;
  throw std::invalid_argument("environment variable WINGBEAT_TRANSPOSE='" + std::string(v) +
                              "' is unknown (allowed: auto, alltoallv)");
}

NodeExchange::NodeExchange(MPI_Comm comm, const std::vector<Layout>& layouts, Mode mode) : comm_(comm) {
  MPI_Comm_rank(comm_, &rank_);
  MPI_Comm_size(comm_, &ranks_);
  const int P = ranks_, L = static_cast<int>(layouts.size());
  // Every rank's send counts, to check them against the receivers' and to place the blocks.
  std::vector<std::vector<std::size_t>> sends_of(L);  // [layout][sender * P + receiver]
  int sizes_ok = 1;
  for (const Layout& lay : layouts)
    sizes_ok &= static_cast<int>(lay.send.size()) == P && static_cast<int>(lay.recv.size()) == P &&
                lay.send[rank_] == lay.recv[rank_];
  MPI_Allreduce(MPI_IN_PLACE, &sizes_ok, 1, MPI_INT, MPI_MIN, comm_);  // every rank throws, or none
  if (!sizes_ok)
    throw std::invalid_argument("NodeExchange: a layout needs one send and one receive count per rank, "
                                "the same for the rank itself");
  for (int l = 0; l < L; ++l) {
    const Layout& lay = layouts[l];
    std::vector<unsigned long long> mine(lay.send.begin(), lay.send.end()), all(static_cast<std::size_t>(P) * P);
    MPI_Allgather(mine.data(), P, MPI_UNSIGNED_LONG_LONG, all.data(), P, MPI_UNSIGNED_LONG_LONG, comm_);
    sends_of[l].assign(all.begin(), all.end());
    int bad = 0;
    for (int s = 0; s < P; ++s) bad |= sends_of[l][static_cast<std::size_t>(s) * P + rank_] != lay.recv[s];
    MPI_Allreduce(MPI_IN_PLACE, &bad, 1, MPI_INT, MPI_MAX, comm_);
    if (bad) throw std::invalid_argument("NodeExchange: what a rank sends is not what its receiver expects");
    recv_displs_.push_back(offsets(lay.recv));
    std::vector<std::size_t> others = lay.send;  // the send buffer holds no block for myself
    others[rank_] = 0;
    send_displs_.push_back(offsets(others));
  }
  if (P > 1 && mode == Mode::automatic && all_on_one_node(comm_, node_)) {
    // Rank r's buffer holds what it receives in the largest layout; a sender's block sits at
    // the sum of what the ranks before it send to r.
    std::vector<std::size_t> size_of(P, 0);  // [rank]: complex numbers in its window
    peer_displs_.assign(L, std::vector<std::size_t>(P, 0));
    for (int l = 0; l < L; ++l)
      for (int r = 0; r < P; ++r) {
        std::size_t sum = 0;
        for (int s = 0; s < P; ++s) {
          if (s == rank_) peer_displs_[l][r] = sum;
          sum += sends_of[l][static_cast<std::size_t>(s) * P + r];
        }
        size_of[r] = std::max(size_of[r], sum);
      }
    MPI_Info info;
    MPI_Info_create(&info);
    MPI_Info_set(info, "alloc_shared_noncontig", "true");  // each rank's pages near its own core
    Complex* mine = nullptr;
    MPI_Win_allocate_shared(static_cast<MPI_Aint>(std::max<std::size_t>(size_of[rank_], 1) * sizeof(Complex)),
                            sizeof(Complex), info, node_, &mine, &win_);
    MPI_Info_free(&info);
    window_of_.resize(P);
    for (int r = 0; r < P; ++r) {
      MPI_Aint bytes = 0;
      int unit = 0;
      void* base = nullptr;
      MPI_Win_shared_query(win_, r, &bytes, &unit, &base);
      window_of_[r] = static_cast<Complex*>(base);
    }
    MPI_Win_lock_all(MPI_MODE_NOCHECK, win_);
    return;
  }
  std::size_t send_max = 0, recv_max = 0;
  for (const Layout& lay : layouts) {
    send_max = std::max(send_max, total(lay.send) - lay.send[rank_]);
    recv_max = std::max(recv_max, total(lay.recv));
  }
  if (std::max(send_max, recv_max) > static_cast<std::size_t>(INT_MAX))
    throw std::invalid_argument("NodeExchange: a buffer exceeds MPI_Alltoallv's int counts");
  send_.resize(send_max);
  recv_.resize(recv_max);
  // MPI's int counts and displacements, once per layout. My own block is in recv_ already
  // (outgoing() puts it there): MPI moves only the others.
  for (int l = 0; l < L; ++l) {
    AlltoallvCounts c;
    for (int r = 0; r < P; ++r) {
      const bool own = r == rank_;
      c.send.push_back(own ? 0 : static_cast<int>(layouts[l].send[r]));
      c.recv.push_back(own ? 0 : static_cast<int>(layouts[l].recv[r]));
      c.send_displs.push_back(static_cast<int>(send_displs_[l][r]));
      c.recv_displs.push_back(static_cast<int>(recv_displs_[l][r]));
    }
    counts_.push_back(std::move(c));
  }
}

NodeExchange::~NodeExchange() {
  if (win_ != MPI_WIN_NULL) {
    MPI_Win_unlock_all(win_);
    MPI_Win_free(&win_);
  }
  if (node_ != MPI_COMM_NULL) MPI_Comm_free(&node_);
}

Complex* NodeExchange::outgoing(int layout, int rank) {
  if (shared()) {
    return window_of_[rank] + peer_displs_[layout][rank];
  }
  if (rank == rank_) return recv_.data() + recv_displs_[layout][rank];
  return send_.data() + send_displs_[layout][rank];
}

const Complex* NodeExchange::incoming(int layout, int rank) const {
  if (shared()) return window_of_[rank_] + recv_displs_[layout][rank];
  return recv_.data() + recv_displs_[layout][rank];
}

void NodeExchange::release() {
  // Every rank has read its blocks: from here on the windows may be written again.
  if (shared()) MPI_Barrier(node_);
}

void NodeExchange::exchange(int layout) {
  if (ranks_ == 1) return;
  if (shared()) {
    // The writes into the others' windows are done; after the barrier theirs into mine are.
    MPI_Win_sync(win_);
    MPI_Barrier(node_);
    MPI_Win_sync(win_);
    return;
  }
  const AlltoallvCounts& c = counts_[layout];
  MPI_Alltoallv(send_.data(), c.send.data(), c.send_displs.data(), MPI_C_DOUBLE_COMPLEX, recv_.data(),
                c.recv.data(), c.recv_displs.data(), MPI_C_DOUBLE_COMPLEX, comm_);
}

}  // namespace wingbeat::fft
