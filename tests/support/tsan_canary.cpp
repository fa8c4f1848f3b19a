// A deliberate data race in an OpenMP loop, built only in the `tsan` preset. ci/sanitize.sh
// requires ThreadSanitizer to report it: otherwise the clean runs of the threaded paths could
// mean that the sanitizer did not see OpenMP's threads at all.
#include <cstdio>

int main() {
  double sum = 0;
#pragma omp parallel for
  for (int i = 0; i < 100000; ++i) sum += i;  // unsynchronised read-modify-write of one double
  std::printf("%g\n", sum);
}
