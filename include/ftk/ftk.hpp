// The core of ftk: header-only, on Eigen alone. Optional parts (ftk/urdf/…, ftk/design/nlopt…)
// are included separately.
#pragma once

#include "ftk/dh_table.hpp"
#include "ftk/dispatch.hpp"
#include "ftk/error.hpp"
#include "ftk/io/atomic_file.hpp"
#include "ftk/io/dh_csv.hpp"
#include "ftk/io/number_format.hpp"
#include "ftk/jacobian_derivatives.hpp"
#include "ftk/jacobian_svd.hpp"
#include "ftk/kinematics.hpp"
#include "ftk/model.hpp"
#include "ftk/data.hpp"
#include "ftk/task.hpp"
#include "ftk/version.hpp"
#include "ftk/angle_set.hpp"
