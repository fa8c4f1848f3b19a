# One static library per layer; each links only the layers below it, so an upward include
# fails to link and the layering stays enforced by the build.
function(wingbeat_layer name)
  cmake_parse_arguments(L "" "" "SOURCES;DEPS" ${ARGN})
  add_library(wingbeat_${name} STATIC ${L_SOURCES})
  target_include_directories(wingbeat_${name} PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
  target_link_libraries(wingbeat_${name} PUBLIC ${L_DEPS} PRIVATE wingbeat_warnings)
  add_library(wingbeat::${name} ALIAS wingbeat_${name})
endfunction()

wingbeat_layer(grid SOURCES grid/grid.cpp DEPS MPI::MPI_CXX FFTW3::fftw3_mpi)
wingbeat_layer(fft SOURCES fft/runtime.cpp fft/field.cpp fft/transform.cpp fft/pruned_transform.cpp fft/band_transform.cpp fft/node_exchange.cpp
               DEPS wingbeat::grid FFTW3::fftw3_threads OpenMP::OpenMP_CXX)
wingbeat_layer(operators SOURCES operators/differential.cpp operators/dealias.cpp
               operators/diagnostics.cpp DEPS wingbeat::fft)
wingbeat_layer(time SOURCES time/integrating_factor.cpp time/dt_rule.cpp DEPS wingbeat::operators)
wingbeat_layer(solver SOURCES solver/navier_stokes.cpp solver/initial_conditions.cpp solver/fluid_schemes.cpp
               solver/scheme_ab2.cpp solver/scheme_ab2_etd.cpp solver/scheme_rk2.cpp solver/scheme_rk4.cpp
               DEPS wingbeat::time)

# Everything, for programs that use the whole library.
add_library(wingbeat_all INTERFACE)
target_link_libraries(wingbeat_all INTERFACE wingbeat::solver)
add_library(wingbeat::all ALIAS wingbeat_all)

wingbeat_layer(penalization SOURCES penalization/mask_store.cpp penalization/penalty_term.cpp
               penalization/shapes.cpp penalization/mean_flow.cpp DEPS wingbeat::solver)
wingbeat_layer(sponge SOURCES sponge/vorticity_sponge.cpp DEPS wingbeat::penalization)
target_link_libraries(wingbeat_all INTERFACE wingbeat::sponge)
# FLUSI's passive scalars: finite differences with ghost planes, stepped as a term.
wingbeat_layer(scalar SOURCES scalar/z_halo.cpp scalar/passive_scalar.cpp DEPS wingbeat::penalization)
target_link_libraries(wingbeat_all INTERFACE wingbeat::scalar)

wingbeat_layer(rigidbody SOURCES rigidbody/rotation.cpp rigidbody/rigid_body.cpp
               DEPS wingbeat::time Eigen3::Eigen)
target_link_libraries(wingbeat_all INTERFACE wingbeat::rigidbody)

wingbeat_layer(insect SOURCES insect/kinematics.cpp insect/kinematics_loader.cpp insect/bumblebee.cpp insect/fourier_wing.cpp insect/drosophila.cpp insect/two_ellipses.cpp insect/body_shapes.cpp insect/body_motion.cpp insect/registry.cpp insect/jerry.cpp insect/flapper_dickinson.cpp insect/drosophila_hovering_fry.cpp insect/bee_units.cpp insect/insect.cpp insect/insect_term.cpp DEPS wingbeat::rigidbody wingbeat::penalization)
target_link_libraries(wingbeat_all INTERFACE wingbeat::insect)

# Homogeneous isotropic turbulence: forcing, random initial field, spectra and statistics.
wingbeat_layer(turbulence SOURCES turbulence/spectrum.cpp turbulence/forcing.cpp turbulence/rogallo.cpp turbulence/precursor_plan.cpp
               DEPS wingbeat::solver)
target_link_libraries(wingbeat_all INTERFACE wingbeat::turbulence)

# The turbulent inlet: a frozen field carried through the first grid columns, and the
# spectral resampling (zero padding) of fields.
wingbeat_layer(inflow SOURCES inflow/frozen_field.cpp inflow/inlet_term.cpp inflow/resample.cpp
               DEPS wingbeat::penalization)
target_link_libraries(wingbeat_all INTERFACE wingbeat::inflow)

wingbeat_layer(io SOURCES io/time_series.cpp io/ini_file.cpp io/schema.cpp io/parameters.cpp
               io/hdf5_handle.cpp io/field_file.cpp io/checkpoint.cpp io/xdmf.cpp io/progress.cpp
               io/run_control.cpp io/run_config.cpp io/insect_config.cpp io/scalar_config.cpp io/run_outputs.cpp io/kinematics_file.cpp io/inlet_files.cpp io/run_folder.cpp io/ini_edit.cpp io/atomic_file.cpp io/run_estimate.cpp io/nearest_name.cpp
               DEPS wingbeat::sponge wingbeat::scalar wingbeat::insect wingbeat::turbulence wingbeat::inflow HDF5::HDF5)
target_link_libraries(wingbeat_all INTERFACE wingbeat::io)

# Post-processing of the run outputs: cycle averages, derived fields (vorticity, Q, ...), FLUSI's
# key values and series comparison.
wingbeat_layer(post SOURCES post/cycle_average.cpp post/derived_fields.cpp post/flusi_checks.cpp post/frame_resample.cpp
               post/ensemble.cpp
               DEPS wingbeat::insect)
target_link_libraries(wingbeat_all INTERFACE wingbeat::post)

# Campaigns: a campaign file, its states and realizations, planned as tasks with their cost.
wingbeat_layer(campaign SOURCES campaign/campaign_config.cpp campaign/campaign_plan.cpp campaign/case_resolution.cpp
               DEPS wingbeat::io)
target_link_libraries(wingbeat_all INTERFACE wingbeat::campaign)
