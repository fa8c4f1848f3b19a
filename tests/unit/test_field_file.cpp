// Field files: the in-place writer (packing in the work field's own storage) writes what the
// buffered writer writes, in both precisions, at any number of ranks; a write does not wait on
// a semaphore that a killed run left taken.
#include <gtest/gtest.h>

#include <mpi.h>

#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

#include <unistd.h>

#include "fft/field.hpp"
#include "io/field_file.hpp"
#include "io/hdf5_handle.hpp"
#include "test_fields.hpp"

using namespace wingbeat;

namespace {

// Not a multiple of any power of two in its digits: every point's value is its own.
double pattern(double x, double y, double z) { return 1.0 / 3.0 + x + 10.0 * y + 100.0 * std::sin(z); }

}  // namespace

TEST(FieldFile, WritingInPlaceGivesTheBufferedWritersValuesInBothPrecisions) {
  // nx = 10: 2 padding values after each row of 10, which the packing removes.
  grid::Grid g({{10, 6, 4}, {10.0, 6.0, 4.0}}, MPI_COMM_WORLD);
  const std::string tag = std::to_string(g.ranks());
  for (const io::Precision precision : {io::Precision::single, io::Precision::double_}) {
    const bool single = precision == io::Precision::single;
    fft::Field f(g);
    test_fields::fill(g, f, pattern);
    const io::FieldAttributes a{0.5, 1e-3, 1e-2, "[Time]\nTmax=1;\n"};
    const std::string buffered = "field_buffered_np" + tag + ".h5", in_place = "field_in_place_np" + tag + ".h5";
    io::write_field(g, f, buffered, "ux", a, precision);
    fft::Field work(g);
    work.copy_from(f);
    io::write_field_in_place(g, work, in_place, "ux", a, precision);
    fft::Field back_buffered(g), back_in_place(g);
    io::read_field(g, buffered, "ux", back_buffered);
    io::read_field(g, in_place, "ux", back_in_place);
    long differ = 0, wrong = 0;
    for (int z = 0; z < g.z_count(); ++z)
      for (int y = 0; y < g.n(grid::Y); ++y)
        for (int x = 0; x < g.n(grid::X); ++x) {
          const std::size_t p = g.physical_index(z, y, x);
          const double v = f.real()[p];
          const double expected = single ? static_cast<double>(static_cast<float>(v)) : v;
          differ += back_in_place.real()[p] != back_buffered.real()[p];
          wrong += back_in_place.real()[p] != expected;
        }
    long counts[2] = {differ, wrong};
    MPI_Allreduce(MPI_IN_PLACE, counts, 2, MPI_LONG, MPI_SUM, g.comm());
    EXPECT_EQ(counts[0], 0) << (single ? "single" : "double");
    EXPECT_EQ(counts[1], 0) << (single ? "single" : "double");
    MPI_Barrier(g.comm());
    if (g.rank() == 0) std::remove(buffered.c_str()), std::remove(in_place.c_str());
  }
}

TEST(FieldFile, AStrideKeepsEverySthPointFromIndexZeroAsFlusi) {
  // FLUSI's [Saving] striding: the points 0, s, 2s, … of each direction, so ceil(n/s) of them,
  // and the attribute nxyz = n/s rounded down (its integer division). nz = 4 on 2 ranks: with
  // s = 4, rank 1's planes 2, 3 hold no kept point, and it still takes part in the write.
  grid::Grid g({{10, 6, 4}, {10.0, 6.0, 4.0}}, MPI_COMM_WORLD);
  for (const int s : {2, 3, 4}) {
    fft::Field f(g);
    // Spacing 1: each point's value is its indices, exactly (no rounding to differ in).
    auto indices = [](double x, double y, double z) { return x + 100.0 * y + 10000.0 * z; };
    test_fields::fill(g, f, indices);
    const std::string path = "field_stride" + std::to_string(s) + "_np" + std::to_string(g.ranks()) + ".h5";
    io::write_field_in_place(g, f, path, "mask", {0.5, 1e-3, 1e-2, ""}, io::Precision::double_, s);
    MPI_Barrier(g.comm());
    if (g.rank() == 0) {
      io::h5::Handle file(H5Fopen(path.c_str(), H5F_ACC_RDONLY, H5P_DEFAULT), H5Fclose);
      io::h5::Handle dataset(H5Dopen2(file, "mask", H5P_DEFAULT), H5Dclose);
      const auto dims = io::h5::dataset_dims(dataset);
      const std::vector<hsize_t> kept{static_cast<hsize_t>((4 + s - 1) / s), static_cast<hsize_t>((6 + s - 1) / s),
                                      static_cast<hsize_t>((10 + s - 1) / s)};
      EXPECT_EQ(dims, kept) << "s = " << s;
      EXPECT_EQ(io::h5::read_integer_attribute(dataset, "nxyz"), (std::vector<long long>{10 / s, 6 / s, 4 / s}));
      EXPECT_EQ(io::h5::read_double_attribute(dataset, "domain_size"), (std::vector<double>{10.0, 6.0, 4.0}));
      std::vector<double> v(kept[0] * kept[1] * kept[2]);
      io::h5::check(H5Dread(dataset, H5T_NATIVE_DOUBLE, H5S_ALL, H5S_ALL, H5P_DEFAULT, v.data()), "read");
      long wrong = 0;
      for (hsize_t z = 0; z < kept[0]; ++z)
        for (hsize_t y = 0; y < kept[1]; ++y)
          for (hsize_t x = 0; x < kept[2]; ++x)
            wrong += v[(z * kept[1] + y) * kept[2] + x] != indices(double(s * x), double(s * y), double(s * z));
      EXPECT_EQ(wrong, 0) << "s = " << s;
      // The XDMF's grid: the kept points at s times the spacing.
      const grid::Box b = io::strided_box(g.box(), s);
      EXPECT_EQ(b.n[0], static_cast<int>(kept[2]));
      EXPECT_DOUBLE_EQ(b.length[0] / b.n[0], s * 1.0);
      std::remove(path.c_str());
    }
    MPI_Barrier(g.comm());
  }
}

TEST(FieldFile, AWriteIgnoresTheSemaphoreAKilledRunLeftTakenForItsName) {
  // Open MPI's sharedfp/sm component names a semaphore after the file it opens; a process killed
  // inside an open leaves it at 0, and every later open of that name waited forever (a CI hang).
  // A 32-byte file of zeros in /dev/shm is such a semaphore (glibc: value 0, no waiters).
  // fft::Runtime leaves that component out, so this write must end; else the alarm ends the test.
  grid::Grid g({{8, 6, 4}, {8.0, 6.0, 4.0}}, MPI_COMM_WORLD);
  long id = static_cast<long>(getpid());
  MPI_Bcast(&id, 1, MPI_LONG, 0, g.comm());
  const std::string name = "stale_semaphore_" + std::to_string(id) + "_np" + std::to_string(g.ranks()) + ".h5";
  const std::string semaphore = "/dev/shm/sem.OMPIO_" + name;
  int made = 1;
  if (g.rank() == 0) {
    std::FILE* s = std::fopen(semaphore.c_str(), "wb");
    const char zeros[32] = {};
    made = s && std::fwrite(zeros, 1, sizeof zeros, s) == sizeof zeros;
    if (s) std::fclose(s);
  }
  MPI_Bcast(&made, 1, MPI_INT, 0, g.comm());
  if (!made) GTEST_SKIP() << "cannot write " << semaphore;
  fft::Field f(g);
  test_fields::fill(g, f, pattern);
  alarm(120);
  io::write_field(g, f, name, "ux", io::FieldAttributes{0.0, 1e-3, 1e-2, ""}, io::Precision::double_);
  alarm(0);
  fft::Field back(g);
  io::read_field(g, name, "ux", back);
  long wrong = 0;
  for (int z = 0; z < g.z_count(); ++z)
    for (int y = 0; y < g.n(grid::Y); ++y)
      for (int x = 0; x < g.n(grid::X); ++x) {
        const std::size_t p = g.physical_index(z, y, x);
        wrong += back.real()[p] != f.real()[p];
      }
  MPI_Allreduce(MPI_IN_PLACE, &wrong, 1, MPI_LONG, MPI_SUM, g.comm());
  EXPECT_EQ(wrong, 0);
  MPI_Barrier(g.comm());
  if (g.rank() == 0) std::remove(name.c_str()), std::remove(semaphore.c_str());
}
