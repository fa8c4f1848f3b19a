#pragma once
// Builds the right-hand-side terms a parameter file asks for and adds them to the solver.
#include <memory>
#include <vector>

#include "fft/transform.hpp"
#include "insect/insect.hpp"
#include "insect/insect_term.hpp"
#include "io/run_config.hpp"
#include "penalization/mask_store.hpp"
#include "penalization/penalty_term.hpp"
#include "scalar/passive_scalar.hpp"
#include "solver/navier_stokes.hpp"

namespace wingbeat::app {

/// What the run loop and the outputs need to see of the physics (the terms live in the solver).
struct Physics {
  std::unique_ptr<penal::MaskStore> mask;         ///< null without penalization
  penal::Penalization* penalization = nullptr;
  std::vector<std::unique_ptr<insect::Insect>> insects;  ///< empty without iMask=Insect
  std::vector<insect::InsectTerm*> insect_terms;          ///< one per insect, owned by the solver
  scalar::PassiveScalars* scalars = nullptr;              ///< FLUSI's passive scalars, owned by the solver
};

Physics add_physics(const io::RunConfig& c, const grid::Grid& g, const fft::Transform& fft,
                    solver::NavierStokes& ns);

}  // namespace wingbeat::app
