#pragma once
/// \file fault_injection.hpp
/// A test-only fault as a right-hand-side term: at the right-hand side of step `step` (counted
/// from the start of this process), rank `rank` puts a NaN into one point of N. The app adds
/// it when WINGBEAT_TEST_NAN_AT_STEP=STEP[:RANK] is set, so that a test can show that a
/// blow-up one rank meets stops every rank, with the step and time named, exit code 3 and the
/// last good state checkpointed. Never part of a real run.

#include <limits>
#include <string>

#include "grid/grid.hpp"
#include "solver/term.hpp"

namespace wingbeat::solver {

class NanInjection : public Term {
 public:
  NanInjection(const grid::Grid& g, long step, int rank) : g_(g), step_(step), rank_(rank) {}
  std::string name() const override {
    return "test fault: a NaN in the right-hand side of step " + std::to_string(step_ + 1) + " on rank " +
           std::to_string(rank_) + " (WINGBEAT_TEST_NAN_AT_STEP)";
  }
  void add_physical(PhysicalRhs& rhs) override {
    if (rhs.diagnostic) return;  // output-only evaluations are not steps
    if (evaluations_++ == step_ && g_.rank() == rank_ && g_.z_count() > 0) rhs.n[0].real()[0] = std::numeric_limits<double>::quiet_NaN();
  }

 private:
  const grid::Grid& g_;
  long step_;
  int rank_;
  long evaluations_ = 0;
};

}  // namespace wingbeat::solver
