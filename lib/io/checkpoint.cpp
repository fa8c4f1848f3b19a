#include "io/checkpoint.hpp"

#include <sys/resource.h>

#include <array>
#include <cmath>
#include <filesystem>

#include <csignal>
#include <cstdio>
#include <cstdlib>
#include <string>

#include "io/hdf5_handle.hpp"
#include "io/ini_file.hpp"

namespace wingbeat::io {

namespace {

constexpr int kFormatVersion = 1;
long g_kill_at = 0;  // 0: off
long g_writes = 0;
long g_full_after = 0;  // 0: off; N: after the N-th checkpoint every file is limited to 4 KiB

std::vector<hsize_t> spectral_dims(const grid::Grid& g) {
  const grid::Axis a0 = g.spectral_axis(0), a1 = g.spectral_axis(1);
  return {static_cast<hsize_t>(g.n(a0)), static_cast<hsize_t>(g.n(a1)), static_cast<hsize_t>(g.nkx()), 2};
}

h5::Handle slab(const grid::Grid& g) {
  const auto dims = spectral_dims(g);
  h5::Handle space(h5::check_id(H5Screate_simple(4, dims.data(), nullptr), "space"), H5Sclose);
  const hsize_t start[4] = {static_cast<hsize_t>(g.s0_begin()), 0, 0, 0};
  const hsize_t count[4] = {static_cast<hsize_t>(g.s0_count()), dims[1], dims[2], 2};
  h5::check(H5Sselect_hyperslab(space, H5S_SELECT_SET, start, nullptr, count, nullptr), "hyperslab");
  return space;
}

h5::Handle memory_space(const grid::Grid& g) {
  const auto dims = spectral_dims(g);
  const hsize_t local[4] = {static_cast<hsize_t>(g.s0_count()), dims[1], dims[2], 2};
  return {h5::check_id(H5Screate_simple(4, local, nullptr), "memory space"), H5Sclose};
}

void write_spectral(hid_t file, const std::string& name, const grid::Grid& g, const fft::Field& f) {
  const auto dims = spectral_dims(g);
  h5::Handle space(h5::check_id(H5Screate_simple(4, dims.data(), nullptr), "space"), H5Sclose);
  h5::Handle d(h5::check_id(H5Dcreate2(file, name.c_str(), H5T_NATIVE_DOUBLE, space, H5P_DEFAULT,
                                       H5P_DEFAULT, H5P_DEFAULT), "dataset " + name), H5Dclose);
  h5::Handle sel = slab(g), mem = memory_space(g), xfer = h5::collective_transfer();
  h5::check(H5Dwrite(d, H5T_NATIVE_DOUBLE, mem, sel, xfer, f.real()), "write " + name);
}

void read_spectral(hid_t file, const std::string& name, const grid::Grid& g, fft::Field& f,
                   const std::string& path) {
  hid_t id = -1;
  H5E_BEGIN_TRY { id = H5Dopen2(file, name.c_str(), H5P_DEFAULT); }
  H5E_END_TRY;
  if (id < 0) throw InputError(path + ": checkpoint has no dataset '" + name + "'");
  h5::Handle d(id, H5Dclose);
  if (h5::dataset_dims(d) != spectral_dims(g))
    throw InputError(path + ": dataset '" + name + "' does not match this grid and spectral order");
  f.fill_zero();
  h5::Handle sel = slab(g), mem = memory_space(g), xfer = h5::collective_transfer();
  h5::check(H5Dread(d, H5T_NATIVE_DOUBLE, mem, sel, xfer, f.real()), "read " + name);
  // A checkpoint with NaN or inf in it would restart a run that is already lost: refuse it.
  int bad = 0;
  const double* v = f.real();
  for (std::size_t k = 0; k < 2 * g.spectral_size() && !bad; ++k) bad = !std::isfinite(v[k]);
  MPI_Allreduce(MPI_IN_PLACE, &bad, 1, MPI_INT, MPI_MAX, g.comm());
  if (bad) throw InputError(path + ": dataset '" + name + "' holds values that are not finite (NaN or inf)");
}

/// The local slab of the global physical array (nz, ny, nx), and the memory space of a physical
/// field with its r2c padding (nz_local, ny, padded nx) selecting the nx values of each row.
std::array<h5::Handle, 2> physical_spaces(const grid::Grid& g) {
  const hsize_t dims[3] = {static_cast<hsize_t>(g.n(grid::Z)), static_cast<hsize_t>(g.n(grid::Y)),
                           static_cast<hsize_t>(g.n(grid::X))};
  h5::Handle file(h5::check_id(H5Screate_simple(3, dims, nullptr), "space"), H5Sclose);
  const hsize_t start[3] = {static_cast<hsize_t>(g.z_begin()), 0, 0};
  const hsize_t count[3] = {static_cast<hsize_t>(g.z_count()), dims[1], dims[2]};
  h5::check(H5Sselect_hyperslab(file, H5S_SELECT_SET, start, nullptr, count, nullptr), "hyperslab");
  const hsize_t local[3] = {count[0], dims[1], static_cast<hsize_t>(g.padded_nx())};
  h5::Handle memory(h5::check_id(H5Screate_simple(3, local, nullptr), "memory space"), H5Sclose);
  const hsize_t zero[3] = {0, 0, 0};
  h5::check(H5Sselect_hyperslab(memory, H5S_SELECT_SET, zero, nullptr, count, nullptr), "memory hyperslab");
  return {std::move(file), std::move(memory)};
}

void write_physical(hid_t group, const std::string& name, const grid::Grid& g, const fft::Field& f) {
  const hsize_t dims[3] = {static_cast<hsize_t>(g.n(grid::Z)), static_cast<hsize_t>(g.n(grid::Y)),
                           static_cast<hsize_t>(g.n(grid::X))};
  h5::Handle space(h5::check_id(H5Screate_simple(3, dims, nullptr), "space"), H5Sclose);
  h5::Handle d(h5::check_id(H5Dcreate2(group, name.c_str(), H5T_NATIVE_DOUBLE, space, H5P_DEFAULT, H5P_DEFAULT,
                                       H5P_DEFAULT), "dataset fields/" + name), H5Dclose);
  auto spaces = physical_spaces(g);
  h5::Handle xfer = h5::collective_transfer();
  h5::check(H5Dwrite(d, H5T_NATIVE_DOUBLE, spaces[1], spaces[0], xfer, f.real()), "write fields/" + name);
}

void read_physical(hid_t file, const std::string& name, const grid::Grid& g, fft::Field& f, const std::string& path) {
  hid_t id = -1;
  H5E_BEGIN_TRY { id = H5Dopen2(file, ("fields/" + name).c_str(), H5P_DEFAULT); }
  H5E_END_TRY;
  if (id < 0)
    throw InputError(path + ": checkpoint has no dataset 'fields/" + name + "' (written by a run without it: " +
                     "another [PassiveScalar] setting?)");
  h5::Handle d(id, H5Dclose);
  const std::vector<hsize_t> want{static_cast<hsize_t>(g.n(grid::Z)), static_cast<hsize_t>(g.n(grid::Y)),
                                  static_cast<hsize_t>(g.n(grid::X))};
  if (h5::dataset_dims(d) != want) throw InputError(path + ": dataset 'fields/" + name + "' does not match this grid");
  f.fill_zero();
  auto spaces = physical_spaces(g);
  h5::Handle xfer = h5::collective_transfer();
  h5::check(H5Dread(d, H5T_NATIVE_DOUBLE, spaces[1], spaces[0], xfer, f.real()), "read fields/" + name);
  int bad = 0;
  for (int z = 0; z < g.z_count() && !bad; ++z)
    for (int y = 0; y < g.n(grid::Y) && !bad; ++y)
      for (int x = 0; x < g.n(grid::X) && !bad; ++x) bad = !std::isfinite(f.real()[g.physical_index(z, y, x)]);
  MPI_Allreduce(MPI_IN_PLACE, &bad, 1, MPI_INT, MPI_MAX, g.comm());
  if (bad) throw InputError(path + ": dataset 'fields/" + name + "' holds values that are not finite (NaN or inf)");
}

const char* kVelocity[3] = {"uhat_x", "uhat_y", "uhat_z"};
const char* kHistory[3] = {"nhat_prev_x", "nhat_prev_y", "nhat_prev_z"};

}  // namespace

void set_checkpoint_kill_from_environment() {
  if (const char* v = std::getenv("WINGBEAT_TEST_KILL_IN_CHECKPOINT")) g_kill_at = std::atol(v);
  if (const char* v = std::getenv("WINGBEAT_TEST_FULL_DISK_AFTER_CHECKPOINT")) g_full_after = std::atol(v);
}

void write_checkpoint(const std::string& path, const solver::NavierStokes& ns, const CheckpointContent& c,
                      fft::Field& work, const std::vector<CheckpointField>& fields) {
  const grid::Grid& g = ns.grid();
  const std::string tmp = path + ".tmp";
  ++g_writes;
  {
    h5::Handle file = h5::create_file(tmp, g.comm());
    for (int i = 0; i < 3; ++i) write_spectral(file, kVelocity[i], g, ns.velocity_hat()[i]);
    if (g_kill_at > 0 && g_writes == g_kill_at) {
      H5Fflush(file, H5F_SCOPE_GLOBAL);
      std::raise(SIGKILL);  // test hook: die with a half-written temporary file
    }
    for (int i = 0; i < 3; ++i) {
      ns.rhs_history(i, work);  // the solver keeps its history on the kept rows only
      write_spectral(file, kHistory[i], g, work);
    }
    h5::Handle root(h5::check_id(H5Gopen2(file, "/", H5P_DEFAULT), "root group"), H5Gclose);
    const auto& clock = ns.clock();
    h5::write_attribute(root, "time", std::vector<double>{clock.time()});
    h5::write_attribute(root, "step", std::vector<double>{static_cast<double>(clock.step())});
    h5::write_attribute(root, "last_dt", std::vector<double>{clock.last_dt()});
    h5::write_attribute(root, "next_snapshot", std::vector<double>{c.schedule.next_snapshot});
    h5::write_attribute(root, "next_series", std::vector<double>{c.schedule.next_series});
    h5::write_attribute(root, "snapshots", std::vector<double>{static_cast<double>(c.schedule.snapshots)});
    // Each list gets a leading pad element: HDF5 refuses attributes with no elements.
    for (const auto& [name, list] : {std::pair{"snapshot_times", &c.schedule.snapshot_times},
                                     std::pair{"snapshot_numbers", &c.schedule.snapshot_numbers}}) {
      std::vector<double> padded{0.0};
      padded.insert(padded.end(), list->begin(), list->end());
      h5::write_attribute(root, name, padded);
    }
    h5::write_attribute(root, "nxyz", std::vector<int>{g.n(grid::X), g.n(grid::Y), g.n(grid::Z)});
    h5::write_attribute(root, "domain_size", std::vector<double>{g.length(grid::X), g.length(grid::Y), g.length(grid::Z)});
    h5::write_attribute(root, "viscosity", std::vector<double>{ns.parameters().nu});
    // Whether rhs_history holds AB2's N̂ⁿ⁻¹: a Runge–Kutta run keeps only its stages' scratch
    // there, so an AB2 run resumed from its checkpoint starts with Euler, as from t = 0.
    h5::write_attribute(root, "rhs_history", std::string(ns.scheme_uses_history() ? "previous_step" : "none"));
    h5::write_attribute(root, "spectral_order", std::string(g.order() == grid::SpectralOrder::transposed ? "transposed" : "natural"));
    h5::write_attribute(root, "format_version", std::vector<int>{kFormatVersion});
    h5::write_attribute(root, "params", c.params);
    h5::Handle layers(h5::check_id(H5Gcreate2(file, "layers", H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT), "layers"), H5Gclose);
    for (const auto& [name, values] : c.layers) h5::write_attribute(layers, name, values);
    if (!fields.empty()) {
      h5::Handle group(h5::check_id(H5Gcreate2(file, "fields", H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT), "fields"), H5Gclose);
      for (const auto& [name, field] : fields) write_physical(group, name, g, *field);
    }
    h5::write_attribute(root, "complete", std::vector<int>{1});  // written last
  }
  MPI_Barrier(g.comm());
  int ok = 1;
  if (g.rank() == 0 && std::rename(tmp.c_str(), path.c_str()) != 0) ok = 0;
  MPI_Bcast(&ok, 1, MPI_INT, 0, g.comm());
  if (!ok) throw std::runtime_error("cannot rename checkpoint '" + tmp + "' to '" + path + "'");
  if (g_full_after > 0 && g_writes == g_full_after) {
    const rlimit small{4096, 4096};  // test hook: from now on the disk is "full" (writes fail with EFBIG)
    setrlimit(RLIMIT_FSIZE, &small);
  }
}

namespace {
CheckpointContent read_checkpoint_checked(const std::string& path, solver::NavierStokes& ns,
                                          const std::vector<CheckpointField>& fields);
}  // namespace

CheckpointContent read_checkpoint(const std::string& path, solver::NavierStokes& ns,
                                  const std::vector<CheckpointField>& fields) {
  try {
    return read_checkpoint_checked(path, ns, fields);
  } catch (const InputError&) {
    throw;
  } catch (const std::runtime_error& e) {  // an attribute or group the reader needs is missing or damaged
    throw InputError(path + ": " + e.what() + " (not a checkpoint this Wingbeat can read)");
  }
}

namespace {
CheckpointContent read_checkpoint_checked(const std::string& path, solver::NavierStokes& ns,
                                          const std::vector<CheckpointField>& fields) {
  const grid::Grid& g = ns.grid();
  if (!h5::is_hdf5_file(path)) throw InputError(path + ": missing, unreadable or not an HDF5 checkpoint");
  h5::Handle file = h5::open_file(path, g.comm());
  h5::Handle root(h5::check_id(H5Gopen2(file, "/", H5P_DEFAULT), "root group"), H5Gclose);
  if (!h5::has_attribute(root, "complete"))
    throw InputError(path + ": incomplete checkpoint (the run died while writing it)");
  const auto n = h5::read_integer_attribute(root, "nxyz");
  if (n.size() != 3 || n[0] != g.n(grid::X) || n[1] != g.n(grid::Y) || n[2] != g.n(grid::Z))
    throw InputError(path + ": checkpoint of another grid (nxyz differs from [Resolution])");
  const auto version = h5::has_attribute(root, "format_version") ? h5::read_integer_attribute(root, "format_version")
                                                                  : std::vector<long long>{};
  if (version.size() != 1 || version[0] != kFormatVersion)
    throw InputError(path + ": checkpoint format version " + (version.empty() ? "missing" : std::to_string(version[0])) +
                     ", this Wingbeat reads version " + std::to_string(kFormatVersion) + " (allowed: " +
                     std::to_string(kFormatVersion) + ")");
  const std::string order = h5::read_string_attribute(root, "spectral_order");
  const std::string mine = g.order() == grid::SpectralOrder::transposed ? "transposed" : "natural";
  if (order != mine)
    throw InputError(path + ": checkpoint written in " + order + " spectral order, this run uses " + mine +
                     " (restart on " + (order == "natural" ? "1 rank" : "several ranks") + ")");
  for (int i = 0; i < 3; ++i) read_spectral(file, kVelocity[i], g, ns.velocity_hat()[i], path);
  {
    fft::Field work(g);  // one component at a time: the solver stores its history compactly
    for (int i = 0; i < 3; ++i) {
      read_spectral(file, kHistory[i], g, work, path);
      ns.set_rhs_history(i, work);
    }
  }
  for (const auto& [name, field] : fields) read_physical(file, name, g, *field, path);
  const double t = h5::read_double_attribute(root, "time")[0];
  const long step = static_cast<long>(h5::read_double_attribute(root, "step")[0]);
  // Checkpoints before this attribute came from AB2 runs: their history is the previous step's.
  const bool has_history = !h5::has_attribute(root, "rhs_history") || h5::read_string_attribute(root, "rhs_history") != "none";
  ns.restore(time::Ab2Clock(t, step, has_history ? h5::read_double_attribute(root, "last_dt")[0] : 0.0));
  CheckpointContent c;
  c.schedule.next_snapshot = h5::read_double_attribute(root, "next_snapshot")[0];
  c.schedule.next_series = h5::read_double_attribute(root, "next_series")[0];
  c.schedule.snapshots = static_cast<long>(h5::read_double_attribute(root, "snapshots")[0]);
  const auto times = h5::read_double_attribute(root, "snapshot_times");
  const auto numbers = h5::read_double_attribute(root, "snapshot_numbers");
  c.schedule.snapshot_times.assign(times.begin() + 1, times.end());
  c.schedule.snapshot_numbers.assign(numbers.begin() + 1, numbers.end());
  c.params = h5::read_string_attribute(root, "params");
  h5::Handle layers(h5::check_id(H5Gopen2(file, "layers", H5P_DEFAULT), "layers"), H5Gclose);
  H5O_info_t info;
  H5Oget_info(layers, &info);
  for (hsize_t i = 0; i < info.num_attrs; ++i) {
    char name[256] = {};
    H5Aget_name_by_idx(layers, ".", H5_INDEX_NAME, H5_ITER_INC, i, name, sizeof name, H5P_DEFAULT);
    c.layers[name] = h5::read_double_attribute(layers, name);
  }
  return c;
}
}  // namespace

std::string newest_checkpoint(const std::vector<std::string>& candidates, MPI_Comm comm,
                              std::vector<std::string>* skipped) {
  std::string best;
  double best_step = -1;
  const auto skip = [&](const std::string& why) {
    if (skipped) skipped->push_back(why);
  };
  for (const auto& path : candidates) {
    if (std::filesystem::exists(path + ".tmp"))
      skip(path + ".tmp: an interrupted checkpoint write (not used)");
    if (!std::filesystem::exists(path)) continue;
    if (!h5::is_hdf5_file(path)) {
      skip(path + ": not a readable HDF5 file (not used)");
      continue;
    }
    try {
      h5::Handle file = h5::open_file(path, comm);
      h5::Handle root(h5::check_id(H5Gopen2(file, "/", H5P_DEFAULT), "root"), H5Gclose);
      if (!h5::has_attribute(root, "complete")) {
        skip(path + ": not marked complete (not used)");
        continue;
      }
      const double step = h5::read_double_attribute(root, "step")[0];
      if (step > best_step) best_step = step, best = path;
    } catch (const std::runtime_error& e) {
      skip(path + ": " + e.what() + " (not used)");
      continue;
    }
  }
  return best;
}

}  // namespace wingbeat::io
