// One full AB2 step of the periodic solver against the FFT bound, side by side in one process.
// Per case: ms/step, ns/(point·step), field bytes per grid point, and two ratios:
//   fft_bound_ratio = step ÷ the step's 9 plain transforms (6 backward, 3 forward: FFTW-MPI's
//                     full 3-D transforms, no pruning) on 9 distinct arrays of the step's size,
//                     back to back, timed in the same loop;
//   pruned_9fft     = the same 9 transforms pruned to the 2/3 box (what the step runs);
//   hot_ratio       = step ÷ 9 transforms repeated on one hot array (flatters the FFT when
//                     the array fits the cache).
// Launch as `OMP_NUM_THREADS=2 bench_step` (1 rank × 2 threads) or
// `mpirun -np 2 -x OMP_NUM_THREADS=1 bench_step` (2 ranks × 1 thread); see run_benchmarks.sh.
#include <benchmark/benchmark.h>
#include <mpi.h>

#include <cstdio>
#include <cstdlib>
#include <string>

#include "fft/runtime.hpp"
#include "fft/transform.hpp"
#include "io/progress.hpp"
#include "operators/dealias.hpp"
#include "solver/initial_conditions.hpp"
#include "solver/navier_stokes.hpp"

using namespace wingbeat;

namespace {

fft::Planner planner() {
  const char* p = std::getenv("WINGBEAT_BENCH_PLANNER");
  return fft::parse_planner(p ? p : "measure");
}

double max_over_ranks(double t) {
  MPI_Allreduce(MPI_IN_PLACE, &t, 1, MPI_DOUBLE, MPI_MAX, MPI_COMM_WORLD);
  return t;
}

/// Peak resident memory of all ranks in bytes (each rank's VmHWM, summed).
double peak_rss_bytes() {
  double bytes = io::peak_rss_bytes();
  MPI_Allreduce(MPI_IN_PLACE, &bytes, 1, MPI_DOUBLE, MPI_SUM, MPI_COMM_WORLD);
  return bytes;
}

void BM_Step(benchmark::State& state) {
  const int nx = static_cast<int>(state.range(0)), ny = static_cast<int>(state.range(1)),
            nz = static_cast<int>(state.range(2));
  const auto order = state.range(3) ? grid::SpectralOrder::transposed : grid::SpectralOrder::natural;
  const double tau = 6.283185307179586;
  grid::Grid g({{nx, ny, nz}, {tau * nx / nz, tau * ny / nz, tau}}, MPI_COMM_WORLD, order);
  const bool prune = state.range(4) != 0;
  fft::Transform t(g, planner(), "", ops::dealias_box(g), prune);
  // The plain reference: FFTW-MPI's full 3-D plans with the same planner (the solver's own
  // full plans are estimated when it has a truncation, since it steps without them).
  const fft::Transform plain(g, planner());
  const std::size_t bytes_before = fft::field_bytes_allocated();
  solver::NavierStokes ns(g, t, {1.0 / 1600.0, true});
  {
    auto u = fft::make_vector_field(g);
    solver::taylor_green_3d(g, u);
    ns.set_velocity(std::move(u));
  }
  double solver_bytes = static_cast<double>(fft::field_bytes_allocated() - bytes_before + ns.history_bytes());
  MPI_Allreduce(MPI_IN_PLACE, &solver_bytes, 1, MPI_DOUBLE, MPI_SUM, MPI_COMM_WORLD);

  // Nine distinct arrays of the step's shape for the FFT bound, and one hot array.
  auto a = fft::make_vector_field(g), b = fft::make_vector_field(g), c = fft::make_vector_field(g);
  fft::Field hot(g);
  const auto rule = time::DtRule::fixed(1e-3);
  for (int w = 0; w < 2; ++w) ns.step(rule);  // warm-up: first-touch, Euler step

  double step_s = 0, fft_s = 0, hot_s = 0, pruned_s = 0;
  for (auto _ : state) {
    MPI_Barrier(MPI_COMM_WORLD);
    double t0 = MPI_Wtime();
    ns.step(rule);
    const double step = max_over_ranks(MPI_Wtime() - t0);

    MPI_Barrier(MPI_COMM_WORLD);
    t0 = MPI_Wtime();
    plain.backward(a);
    plain.backward(b);
    for (auto& f : c) plain.forward_unnormalized(f);
    fft_s += max_over_ranks(MPI_Wtime() - t0);

    MPI_Barrier(MPI_COMM_WORLD);
    t0 = MPI_Wtime();
    t.backward_truncated(a);
    t.backward_truncated(b);
    t.forward_truncated(c, false);
    pruned_s += max_over_ranks(MPI_Wtime() - t0);

    MPI_Barrier(MPI_COMM_WORLD);
    t0 = MPI_Wtime();
    for (int k = 0; k < 6; ++k) plain.backward(hot);
    for (int k = 0; k < 3; ++k) plain.forward_unnormalized(hot);
    hot_s += max_over_ranks(MPI_Wtime() - t0);

    step_s += step;
    state.SetIterationTime(step);
  }
  const double n = static_cast<double>(state.iterations());
  const double points = static_cast<double>(g.points());
  state.counters["ms_step"] = 1e3 * step_s / n;
  state.counters["ms_9fft"] = 1e3 * fft_s / n;
  state.counters["fft_bound_ratio"] = step_s / fft_s;
  state.counters["ms_9fft_pruned"] = 1e3 * pruned_s / n;
  state.counters["pruned"] = t.pruned() != nullptr && t.pruned()->prunes() ? 1 : 0;
  state.counters["plan_s"] = t.planning_seconds();
  state.counters["plain_plan_s"] = plain.planning_seconds();
  state.counters["hot_ratio"] = step_s / hot_s;
  state.counters["ns_pt_step"] = 1e9 * step_s / n / points;
  state.counters["solver_B_pt"] = solver_bytes / points;
  state.counters["rss_B_pt"] = peak_rss_bytes() / points;
}

// {nx, ny, nz, transposed, pruned}; iteration counts fixed so every rank runs the same loop.
// Natural order on several ranks has no pruned path (it falls back: counter pruned = 0).
BENCHMARK(BM_Step)->Args({64, 64, 64, 1, 1})->Args({64, 64, 64, 0, 1})->Iterations(40)
    ->UseManualTime()->Unit(benchmark::kMillisecond);
BENCHMARK(BM_Step)->Args({128, 128, 128, 1, 1})->Args({128, 128, 128, 0, 1})->Args({128, 128, 128, 1, 0})
    ->Iterations(10)->UseManualTime()->Unit(benchmark::kMillisecond);
BENCHMARK(BM_Step)->Args({192, 128, 128, 1, 1})->Iterations(8)->UseManualTime()->Unit(benchmark::kMillisecond);
BENCHMARK(BM_Step)->Args({256, 256, 256, 1, 1})->Args({256, 256, 256, 0, 1})->Iterations(4)
    ->UseManualTime()->Unit(benchmark::kMillisecond);

/// Rank 0 reports; the others run silently.
class NullReporter : public benchmark::BenchmarkReporter {
 public:
  bool ReportContext(const Context&) override { return true; }
  void ReportRuns(const std::vector<Run>&) override {}
};

}  // namespace

int main(int argc, char** argv) {
  fft::Runtime runtime(&argc, &argv);
  benchmark::Initialize(&argc, argv);
  int rank = 0;
  MPI_Comm_rank(MPI_COMM_WORLD, &rank);
  if (rank == 0) {
    benchmark::RunSpecifiedBenchmarks();
  } else {
    NullReporter quiet;
    benchmark::RunSpecifiedBenchmarks(&quiet);
  }
  benchmark::Shutdown();
  return 0;
}
