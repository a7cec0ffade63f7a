// The long run of the structured-arm campaign (tests/measure/structured_robots.hpp): both
// measures at exactly singular configurations of seeded structured arms, 4-joint positioning
// and 7-joint pose. Prints every case that disagrees by more than 0.05 rad in some joint, and
// the counts. Usage: structured_campaign [cases_4joint=500] [cases_7joint=100] [seed=1]
#include <chrono>
#include <cstdio>
#include <cstdlib>

#include "ftk/detail/shapes.hpp"  // the precompiled shapes (FTK_PRECOMPILED)
#include "measure/structured_robots.hpp"

namespace {

template <ftk::Task T, int N>
int campaign(const char* name, std::uint64_t count, std::uint64_t seed) {
  int agree = 0, incomplete = 0;
  const auto start = std::chrono::steady_clock::now();
  for (std::uint64_t k = 0; k < count; ++k) {
    const ftk_test::StructuredCase s = ftk_test::structured_case<T, N>(seed, k);
    const ftk_test::CaseComparison c = ftk_test::compare_measures<T, N>(s.table);
    const bool complete = c.traced_complete && c.locked_complete;
    incomplete += !complete;
    agree += c.worst <= 0.05;
    if (c.worst > 0.05 || !complete) {
      std::printf("%s %s %s\n", c.worst > 0.05 ? "DISAGREE" : "incomplete", name,
                  ftk_test::describe(s, c).c_str());
      std::fflush(stdout);
    }
  }
  const double secs =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  std::printf("%s: %d of %llu agree within 0.05 rad per joint (%.2f %%), %d incomplete, %.1f s\n",
              name, agree, static_cast<unsigned long long>(count),
              count ? 100.0 * agree / static_cast<double>(count) : 100.0, incomplete, secs);
  return agree;
}

}  // namespace

int main(int argc, char** argv) {
  const std::uint64_t n4 = argc > 1 ? std::strtoull(argv[1], nullptr, 10) : 500;
  const std::uint64_t n7 = argc > 2 ? std::strtoull(argv[2], nullptr, 10) : 100;
  const std::uint64_t seed = argc > 3 ? std::strtoull(argv[3], nullptr, 10) : 1;
  const int a4 = campaign<ftk::Task::position, 4>("position4", n4, seed);
  const int a7 = campaign<ftk::Task::pose, 7>("pose7", n7, seed);
  const double total = static_cast<double>(n4 + n7);
  std::printf("all: %d of %.0f agree (%.2f %%)\n", a4 + a7, total,
              total > 0 ? 100.0 * (a4 + a7) / total : 100.0);
  return 0;
}
