// The layouts of a 2-core node side by side in one process, round by round: the same
// Taylor–Green step as 2 ranks × 1 thread (transposed order) and as 1 rank × 2 threads
// (natural and transposed order), and, at 1 rank × 2 threads in natural order (the fastest
// plain layout here), FFTW-MPI's plain 9 transforms and the pruned 9 the step runs (the step's
// cost without any of its pointwise passes: a bound for step / plain). Separate runs of each
// layout, even alternating ones, differ by up to 25 % on this VM as its speed drifts within
// minutes; here every round times each layout right after the others, so each round's ratios
// compare the same minute.
//
// As the launcher would place them, each rank's thread is pinned to a core of its own while the
// two ranks step (Open MPI binds 2 ranks to cores by default), and rank 0's two threads are free
// to move while it steps alone (a singleton run is not bound); meanwhile rank 1 sleeps in a
// polled barrier (a spinning MPI_Barrier would take the second core). Launch unbound, two
// threads per rank:
//   mpirun -np 2 --bind-to none -x OMP_NUM_THREADS=2 bench_layouts [N] [rounds] [steps] [--json FILE]
// (defaults 128 12 4). Prints each round and the medians; --json writes them.
#include <mpi.h>
#include <omp.h>
#include <sched.h>

#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <ctime>
#include <memory>
#include <string>
#include <utility>
#include <vector>

#include "fft/runtime.hpp"
#include "fft/transform.hpp"
#include "operators/dealias.hpp"
#include "post/ensemble.hpp"
#include "solver/initial_conditions.hpp"
#include "solver/navier_stokes.hpp"

using namespace wingbeat;

namespace {

constexpr double kTau = 6.283185307179586;

/// A Taylor–Green solver on g, warmed up (first touch, the Euler step, one AB2 step).
struct Case {
  explicit Case(const grid::Grid& grid)
      : g(grid), t(g, fft::Planner::measure, "", ops::dealias_box(g), true), ns(g, t, {1.0 / 1600.0, true}) {
    auto u = fft::make_vector_field(g);
    solver::taylor_green_3d(g, u);
    ns.set_velocity(std::move(u));
    for (int w = 0; w < 3; ++w) ns.step(time::DtRule::fixed(1e-3));
  }
  double steps(int k) {  // seconds per step
    const double t0 = MPI_Wtime();
    for (int s = 0; s < k; ++s) ns.step(time::DtRule::fixed(1e-3));
    return (MPI_Wtime() - t0) / k;
  }
  const grid::Grid& g;
  fft::Transform t;
  solver::NavierStokes ns;
};

/// Waits for every rank without spinning (MPI_Barrier polls a core at full speed).
void sleeping_barrier(MPI_Comm comm) {
  MPI_Request req;
  MPI_Ibarrier(comm, &req);
  int done = 0;
  const timespec pause{0, 20000000};  // 20 ms: with 0.2 ms the wake-ups cost rank 0 up to 20 %
  while (!done) {
    MPI_Test(&req, &done, MPI_STATUS_IGNORE);
    if (!done) nanosleep(&pause, nullptr);
  }
}

/// Pins the calling thread to the `which`-th CPU of `allowed`, or (which < 0) lets it use all.
void pin(const cpu_set_t& allowed, int which) {
  cpu_set_t mask = allowed;
  if (which >= 0) {
    CPU_ZERO(&mask);
    for (int cpu = 0, seen = 0; cpu < CPU_SETSIZE; ++cpu)
      if (CPU_ISSET(cpu, &allowed) && seen++ == which) CPU_SET(cpu, &mask);
  }
  sched_setaffinity(0, sizeof mask, &mask);
}

double median(const std::vector<double>& v) { return post::box_statistics(v).median; }

}  // namespace

int main(int argc, char** argv) {
  fft::Runtime runtime(&argc, &argv);
  int me = 0, ranks = 1;
  MPI_Comm_rank(MPI_COMM_WORLD, &me);
  MPI_Comm_size(MPI_COMM_WORLD, &ranks);
  std::vector<std::string> args(argv + 1, argv + argc);
  std::string json;
  for (std::size_t i = 0; i < args.size(); ++i)
    if (args[i] == "--json" && i + 1 < args.size()) {
      json = args[i + 1];
      args.erase(args.begin() + static_cast<long>(i), args.begin() + static_cast<long>(i) + 2);
    }
  const int n = args.size() > 0 ? std::atoi(args[0].c_str()) : 128;
  const int rounds = args.size() > 1 ? std::atoi(args[1].c_str()) : 12;
  const int k = args.size() > 2 ? std::atoi(args[2].c_str()) : 4;
  if (ranks != 2 || omp_get_max_threads() < 2 || n < 16 || rounds < 1 || k < 1) {
    if (me == 0)
      std::fprintf(stderr, "usage: mpirun -np 2 --bind-to none -x OMP_NUM_THREADS=2 bench_layouts [N >= 16] "
                           "[rounds >= 1] [steps >= 1] [--json FILE]\n");
    return 2;
  }
  const grid::Box box{{n, n, n}, {kTau, kTau, kTau}};
  cpu_set_t allowed;
  CPU_ZERO(&allowed);
  sched_getaffinity(0, sizeof allowed, &allowed);
  int cores = CPU_COUNT(&allowed);
  MPI_Allreduce(MPI_IN_PLACE, &cores, 1, MPI_INT, MPI_MIN, MPI_COMM_WORLD);
  if (cores < 2) {  // bound by the launcher: rank 0's two threads would share one core
    if (me == 0)
      std::fprintf(stderr, "bench_layouts: each rank may use %d core(s); launch it with mpirun --bind-to none\n",
                   cores);
    return 2;
  }
  const bool pinning = cores >= ranks;  // unbound: every rank sees every core
  omp_set_num_threads(1);
  grid::Grid g2(box, MPI_COMM_WORLD, grid::SpectralOrder::transposed);
  Case two_ranks(g2);
  // The one-rank layouts live on rank 0 alone.
  std::unique_ptr<grid::Grid> g_nat, g_tr;
  std::unique_ptr<Case> natural, transposed;
  std::unique_ptr<fft::Transform> plain;
  std::vector<fft::Field> arrays;
  if (me == 0) {
    omp_set_num_threads(2);
    g_nat = std::make_unique<grid::Grid>(box, MPI_COMM_SELF, grid::SpectralOrder::natural);
    g_tr = std::make_unique<grid::Grid>(box, MPI_COMM_SELF, grid::SpectralOrder::transposed);
    natural = std::make_unique<Case>(*g_nat);
    transposed = std::make_unique<Case>(*g_tr);
    plain = std::make_unique<fft::Transform>(*g_nat, fft::Planner::measure);
    for (int a = 0; a < 9; ++a) {
      arrays.emplace_back(*g_nat);
      arrays.back().fill_zero();  // and zero they stay: no overflow, no subnormals
    }
  }
  MPI_Barrier(MPI_COMM_WORLD);

  std::vector<double> t2x1, tnat, ttr, tplain, tpruned;
  if (me == 0)
    std::printf("Taylor-Green %d^3, %d steps per layout and round, the 2 ranks %s; ms per step\n"
                "round   2x1 T   1x2 N   1x2 T  plain 9  pruned 9  1x2 N/2x1  1x2 T/2x1  best/plain  pruned/plain\n",
                n, k, pinning ? "pinned to a core each" : "as launched");
  // Round 0 warms up (the first pinning and the switch of thread counts; printed, not kept).
  for (int r = 0; r <= rounds; ++r) {
    omp_set_num_threads(1);
    if (pinning) pin(allowed, me);
    MPI_Barrier(MPI_COMM_WORLD);
    double s = two_ranks.steps(k);
    if (pinning) pin(allowed, -1);
    MPI_Allreduce(MPI_IN_PLACE, &s, 1, MPI_DOUBLE, MPI_MAX, MPI_COMM_WORLD);
    t2x1.push_back(s);
    if (me == 0) {
      omp_set_num_threads(2);
      // The two one-rank layouts in alternating order, round by round.
      if (r % 2 == 0) {
        tnat.push_back(natural->steps(k));
        ttr.push_back(transposed->steps(k));
      } else {
        ttr.push_back(transposed->steps(k));
        tnat.push_back(natural->steps(k));
      }
      const double t0 = MPI_Wtime();
      for (int rep = 0; rep < k; ++rep) {
        for (int a = 0; a < 6; ++a) plain->backward(arrays[static_cast<std::size_t>(a)]);
        for (int a = 6; a < 9; ++a) plain->forward_unnormalized(arrays[static_cast<std::size_t>(a)]);
      }
      tplain.push_back((MPI_Wtime() - t0) / k);
      const double t1 = MPI_Wtime();
      for (int rep = 0; rep < k; ++rep) {
        for (int a = 0; a < 6; ++a) natural->t.backward_truncated(arrays[static_cast<std::size_t>(a)]);
        for (int a = 6; a < 9; ++a) natural->t.forward_truncated(arrays[static_cast<std::size_t>(a)], false);
      }
      tpruned.push_back((MPI_Wtime() - t1) / k);
      const double best = std::min({t2x1.back(), tnat.back(), ttr.back()});
      std::printf("%5s %7.1f %7.1f %7.1f %8.1f %9.1f %10.3f %10.3f %11.3f %13.3f\n",
                  r == 0 ? "warm" : std::to_string(r).c_str(), 1e3 * t2x1.back(),
                  1e3 * tnat.back(), 1e3 * ttr.back(), 1e3 * tplain.back(), 1e3 * tpruned.back(),
                  tnat.back() / t2x1.back(), ttr.back() / t2x1.back(), best / tplain.back(),
                  tpruned.back() / tplain.back());
      std::fflush(stdout);
    }
    sleeping_barrier(MPI_COMM_WORLD);
  }
  if (me == 0) {
    for (auto* v : {&t2x1, &tnat, &ttr, &tplain, &tpruned}) v->erase(v->begin());
    std::vector<double> rn, rt, rb, rp;
    for (int r = 0; r < rounds; ++r) {
      const std::size_t i = static_cast<std::size_t>(r);
      rn.push_back(tnat[i] / t2x1[i]);
      rt.push_back(ttr[i] / t2x1[i]);
      rb.push_back(std::min({t2x1[i], tnat[i], ttr[i]}) / tplain[i]);
      rp.push_back(tpruned[i] / tplain[i]);
    }
    std::printf("median %6.1f %7.1f %7.1f %8.1f %9.1f %10.3f %10.3f %11.3f %13.3f\n", 1e3 * median(t2x1),
                1e3 * median(tnat), 1e3 * median(ttr), 1e3 * median(tplain), 1e3 * median(tpruned), median(rn),
                median(rt), median(rb), median(rp));
    // The ratios' spread over the rounds (quartiles as the campaign statistics take them).
    const std::pair<const char*, const std::vector<double>*> spread[] = {
        {"1x2 N / 2x1", &rn}, {"1x2 T / 2x1", &rt}, {"best / plain", &rb}, {"pruned / plain", &rp}};
    for (const auto& [name, v] : spread) {
      const post::BoxStatistics b = post::box_statistics(*v);
      std::printf("%-15s median %.3f, quartiles %.3f-%.3f, range %.3f-%.3f\n", name, b.median, b.q1, b.q3,
                  *std::min_element(v->begin(), v->end()), *std::max_element(v->begin(), v->end()));
    }
    if (!json.empty()) {
      FILE* f = std::fopen(json.c_str(), "w");
      if (!f) {
        std::fprintf(stderr, "bench_layouts: cannot write %s\n", json.c_str());
      } else {
        auto list = [&](const char* name, const std::vector<double>& v, double scale, bool last) {
          std::fprintf(f, "  \"%s\": [", name);
          for (std::size_t i = 0; i < v.size(); ++i) std::fprintf(f, "%s%.4f", i ? ", " : "", scale * v[i]);
          std::fprintf(f, "]%s\n", last ? "" : ",");
        };
        std::fprintf(f, "{\n  \"n\": %d,\n  \"steps_per_round\": %d,\n", n, k);
        list("ms_2x1_transposed", t2x1, 1e3, false);
        list("ms_1x2_natural", tnat, 1e3, false);
        list("ms_1x2_transposed", ttr, 1e3, false);
        list("ms_plain_9fft_1x2_natural", tplain, 1e3, false);
        list("ms_pruned_9fft_1x2_natural", tpruned, 1e3, false);
        list("ratio_1x2_natural_to_2x1", rn, 1.0, false);
        list("ratio_1x2_transposed_to_2x1", rt, 1.0, false);
        list("ratio_best_step_to_plain", rb, 1.0, false);
        list("ratio_pruned_to_plain", rp, 1.0, true);
        std::fprintf(f, "}\n");
        std::fclose(f);
      }
    }
  }
  return 0;
}
