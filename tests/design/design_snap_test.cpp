// DesignSpace::snapped (design/design_space.hpp, docs/theory.md §5): the free a, d on a decimal
// grid of metres and α on one of degrees, within the bounds, fixed entries untouched, and the
// table it gives writes short values that read back bit for bit.
#include <gtest/gtest.h>

#include <Eigen/Core>
#include <cstdlib>
#include <string>

#include "ftk/design/design_space.hpp"
#include "ftk/io/dh_csv.hpp"
#include "ftk/io/number_format.hpp"

namespace ftk_test {

using ftk::design::DesignSpace;
using ftk::io::format_angle_deg;
using ftk::io::format_double;

TEST(DesignSpaceSnap, FreeEntriesGoOnTheGridWithinTheBoundsFixedOnesStay) {
  DesignSpace space(2, 1.0000000006);
  space.fix("d_2");
  Eigen::VectorXd p(6);
  p << 1.0000000006, 0.1234567891234,      // a_1 at its bound, a_2
      -1.0000000006, 0.30000000000000004,  // d_1 at its bound, d_2 fixed
      ftk::deg_to_rad(108.89999999999999), ftk::deg_to_rad(-89.99999999971945);
  const Eigen::VectorXd s = space.snapped(p, 1e-9);
  // 1.000000001 lies beyond the bound 1.0000000006: the grid point inside it is taken.
  EXPECT_EQ(format_double(s[0]), "1");
  EXPECT_EQ(format_double(s[1]), "0.123456789");
  EXPECT_EQ(format_double(s[2]), "-1");
  EXPECT_EQ(s[3], 0.30000000000000004);
  EXPECT_EQ(format_angle_deg(s[4]), "108.9");
  EXPECT_EQ(format_angle_deg(s[5]), "-90");
  EXPECT_EQ(space.snapped(p, 0), p);

  // The table apply() gives keeps the snapped values (its clamp and twist snapping change
  // nothing on the grid), and its DH CSV reads back to the same doubles.
  ftk::DhTable t;
  t.rows.resize(2);
  const ftk::DhTable design = space.apply(t, s);
  EXPECT_EQ(space.to_vector(design), s);
  const ftk::DhTable back = ftk::io::parse_dh_csv(ftk::io::format_dh_csv(design), "design.csv");
  EXPECT_EQ(space.to_vector(back), s);
}

}  // namespace ftk_test
