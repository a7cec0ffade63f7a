# Command-line tests of the tools (run by ctest through tests/apps/run_cli.cmake). Every expected
# figure names its source: the poses and singular values of DH tables come from
# tests/apps/dh_reference.py (products of 4×4 DH transforms and the SVD of the geometric
# Jacobian in 50-digit arithmetic, no ftk code), those of URDF chains from
# tests/apps/urdf_reference.py, the measures from docs/theory.md §4 or a closed form stated
# beside the test.
set(_run "${CMAKE_CURRENT_LIST_DIR}/run_cli.cmake")
set(_baselines "${PROJECT_SOURCE_DIR}/data/baselines")
set(_cli_work "${CMAKE_CURRENT_BINARY_DIR}/cli-work")

# ftk_cli_test(NAME [EXE path] [RC n] [ARGS a...] [STDOUT re] [STDERR re] [HEADER h]
#              [VALUES check...] [WORKDIR dir] [COPY src=dst] [REMOVE f] [FIXTURE f]
#              [SETUP f] [SAVE file] [FILE f [FILE_MATCHES re]] [SAME_AS args...]
#              [DIFFERENT_FROM args...] [IGNORE columns...] [UNCHANGED files...] [ABSENT globs...]
#              [SAME_VALUES col=FILE:col2...] [SAME_AS_ROW k] [TIMEOUT seconds])
# UNCHANGED, ABSENT, SAME_VALUES: see run_cli.cmake. SAME_AS_ROW k: SAME_AS compares with the
# header and data row k of the other run (COMPARE_ROW in run_cli.cmake).
# FIXTURE: the fixture the test needs; SETUP: the fixture it sets up (e.g. a file it SAVEs
# stdout to, relative to WORKDIR).
function(ftk_cli_test name)
  cmake_parse_arguments(PARSE_ARGV 1 T ""
    "EXE;RC;STDOUT;STDERR;HEADER;WORKDIR;COPY;REMOVE;FIXTURE;SETUP;SAVE;FILE;FILE_MATCHES;TIMEOUT;SAME_AS_ROW"
    "ARGS;VALUES;SAME_AS;DIFFERENT_FROM;IGNORE;UNCHANGED;ABSENT;SAME_VALUES")
  if(NOT T_EXE)
    set(T_EXE "$<TARGET_FILE:ftk_analyze>")
  endif()
  if(NOT DEFINED T_RC)
    set(T_RC 0)
  endif()
  if(NOT T_WORKDIR)
    set(T_WORKDIR "${_cli_work}/${name}")
  endif()
  list(JOIN T_ARGS "|" _args)
  list(JOIN T_VALUES "|" _values)
  set(_defs "-DEXE=${T_EXE}" "-DARGS=${_args}" "-DEXPECT_RC=${T_RC}" "-DWORKDIR=${T_WORKDIR}")
  foreach(opt STDOUT STDERR HEADER)
    if(DEFINED T_${opt})
      list(APPEND _defs "-DEXPECT_${opt}=${T_${opt}}")
    endif()
  endforeach()
  foreach(opt COPY REMOVE)
    if(DEFINED T_${opt})
      list(APPEND _defs "-D${opt}=${T_${opt}}")
    endif()
  endforeach()
  foreach(opt FILE FILE_MATCHES)
    if(DEFINED T_${opt})
      list(APPEND _defs "-DEXPECT_${opt}=${T_${opt}}")
    endif()
  endforeach()
  list(JOIN T_IGNORE "|" _ignore)
  if(T_SAME_AS)
    list(JOIN T_SAME_AS "|" _same)
    list(APPEND _defs "-DCOMPARE_ARGS=${_same}" "-DIGNORE_COLUMNS=${_ignore}")
    if(T_SAME_AS_ROW)
      list(APPEND _defs "-DCOMPARE_ROW=${T_SAME_AS_ROW}")
    endif()
  endif()
  if(T_DIFFERENT_FROM)
    list(JOIN T_DIFFERENT_FROM "|" _other)
    list(APPEND _defs "-DDIFFERENT_ARGS=${_other}" "-DIGNORE_COLUMNS=${_ignore}")
  endif()
  if(T_VALUES)
    list(APPEND _defs "-DEXPECT_VALUES=${_values}")
  endif()
  if(T_SAVE)
    list(APPEND _defs "-DSAVE_STDOUT=${T_SAVE}")
  endif()
  foreach(opt UNCHANGED ABSENT SAME_VALUES)
    if(T_${opt})
      list(JOIN T_${opt} "|" _joined)
      list(APPEND _defs "-D${opt}=${_joined}")
    endif()
  endforeach()
  add_test(NAME cli.${name} COMMAND "${CMAKE_COMMAND}" ${_defs} -P "${_run}")
  if(T_FIXTURE)
    set_tests_properties(cli.${name} PROPERTIES FIXTURES_REQUIRED "${T_FIXTURE}")
  endif()
  if(T_SETUP)
    set_tests_properties(cli.${name} PROPERTIES FIXTURES_SETUP ${T_SETUP})
  endif()
  if(T_TIMEOUT)
    set_tests_properties(cli.${name} PROPERTIES TIMEOUT ${T_TIMEOUT})
  endif()
endfunction()

set(_pose_header "dof,task,x_m,y_m,z_m,qw,qx,qy,qz,sigma_1,sigma_2,sigma_3,sigma_4,sigma_5,sigma_6")
# The PA-10 at its table θ: pose and σ from tests/apps/dh_reference.py (±1e-12; the rank-2
# point of docs/theory.md §4).
set(_pa10_table_values
  dof=7 task=pose
  "x_m~-1e-12:1e-12" "y_m~0.414066557615572:0.414066557617572" "z_m~-0.405013968228164:-0.405013968226164"
  "qw~0:1e-9" "qx~-1e-9:1e-9"
  "sigma_1~2.032140810884255:2.032140810886255" "sigma_4~0.185550050090323:0.185550050092323"
  # the rank-2 singular point: the two smallest are zero
  "sigma_5<1e-9" "sigma_6<1e-9")

# ---- ftk_analyze --------------------------------------------------------------------------------
ftk_cli_test(analyze.help ARGS --help
  STDOUT "--dh FILE.*--q DEG,DEG.*--task TASK.*--format FORMAT.*Columns [^\n]*\n  dof  +-  +number of joints n\n.*\n  x_m, y_m, z_m  +m  +tool position[^\n]*\n.*\n  range_i_rad  +rad  +joint i's range[^\n]*\n.*\n  theta_i_deg  +deg  +the configuration measured\n.*Columns of --trace FILE[^\n]*\n.*\n  s_rad  +rad  .*Exit codes:.*2  usage error.*3  input error")
ftk_cli_test(analyze.version ARGS --version STDOUT "^ftk_analyze ${PROJECT_VERSION}\n$")

# --failures 2 (docs/theory.md §6.2): the pair columns come last, only when asked. The planar
# 4-link arm of planar4_pairs.csv (r = 2) has pair_1_2 = 1 exactly (closed form in the file).
set(_planar4 "${CMAKE_CURRENT_LIST_DIR}/data/planar4_pairs.csv")
set(_pair_columns "pair_1_2,pair_1_3,pair_1_4,pair_2_3,pair_2_4,pair_3_4,pair_mean,pair_worst,pair_worst_pair,pair_step_deg,pair_status")
ftk_cli_test(analyze.failures2_planar ARGS --dh "${_planar4}" --failures 2 --pair-step 10
  STDOUT ",rel_manipulability_theta_4_deg,${_pair_columns}\n"
  STDERR "two failures \\(6 pairs, 36x36 grid, 10 deg\\): mean 0\\.[0-9]+, worst pair [1-4]-[1-4] "
  VALUES theta_3_deg=60 theta_4_deg=120 pair_1_2=1 pair_status=complete pair_step_deg=10 "pair_mean>0" "pair_mean<1"
    "pair_worst>0" "pair_worst<1" "pair_3_4>0")
ftk_cli_test(analyze.failures2_threads ARGS --dh "${_planar4}" --failures 2 --pair-step 15 --threads 3
  SAME_AS --dh "${_planar4}" --failures 2 --pair-step 15)
# Without --failures 2 the row has no pair column.
ftk_cli_test(analyze.failures1_no_pair_columns ARGS --dh "${_planar4}" --failures 1
  STDOUT ",rel_manipulability_theta_4_deg\n[^\n]*\n$" VALUES theta_3_deg=60 theta_4_deg=120)
# Redundancy 1 (the 4-joint baseline, position task): 0 by definition, said on stderr.
ftk_cli_test(analyze.failures2_not_redundant ARGS --dh "${_baselines}/4dof.csv" --failures 2
  STDOUT ",rel_manipulability_theta_4_deg,${_pair_columns}\n"
  STDERR "redundancy 1 < 2: two locked joints leave fewer joints than the task needs, so every pair_i_j is 0 by definition"
  VALUES pair_1_2=0 pair_3_4=0 pair_mean=0 pair_worst=0 pair_worst_pair= pair_status=not_redundant)
# --trace-pairs: every cell of every pair, 6 x 36 x 36 rows; joints 1-2 locked at (-180, -180)
# reach (the pair's fraction is 1).
ftk_cli_test(analyze.trace_pairs ARGS --dh "${_planar4}" --failures 2 --pair-step 10
  --trace-pairs pairs.csv --quiet
  FILE pairs.csv
  FILE_MATCHES "^i,j,phi_i_deg,phi_j_deg,reachable,theta_1_deg,theta_2_deg,theta_3_deg,theta_4_deg\n1,2,-180,-180,1,-180,-180,[-0-9.e]+,[-0-9.e]+\n1,2,-180,-170,1,.*\n3,4,170,170,[01],[^\n]*\n$")
ftk_cli_test(analyze.trace_pairs_needs_failures RC 2 ARGS --dh "${_planar4}" --trace-pairs pairs.csv
  STDOUT "^$" STDERR "^ftk_analyze: --trace-pairs needs --failures 2\n" ABSENT pairs.csv)
ftk_cli_test(analyze.failures_bad RC 2 ARGS --dh "${_planar4}" --failures 3
  STDOUT "^$" STDERR "^ftk_analyze: --failures: ")
ftk_cli_test(analyze.pair_step_bad RC 2 ARGS --dh "${_planar4}" --failures 2 --pair-step 0.1
  STDOUT "^$" STDERR "^ftk_analyze: --pair-step: ")

ftk_cli_test(analyze.pa10 ARGS --dh "${_baselines}/pa10.csv"
  HEADER "${_pose_header}" VALUES ${_pa10_table_values})
# Every number has round-trip precision: 17 significant digits where needed.
ftk_cli_test(analyze.pa10_precision ARGS --dh "${_baselines}/pa10.csv"
  STDOUT "\n7,pose,[^,]+,0\\.41406655761657[0-9]*,")
# Run from the source tree as the README does, with a relative path.
ftk_cli_test(analyze.pa10_relative ARGS --dh data/baselines/pa10.csv WORKDIR "${PROJECT_SOURCE_DIR}"
  HEADER "${_pose_header}" VALUES dof=7 "sigma_6<1e-9")

# Another configuration: pose and σ from tests/apps/dh_reference.py at that q (±1e-12).
ftk_cli_test(analyze.q_override ARGS --dh "${_baselines}/pa10.csv" --q "10,-30,20,60,-45,15,5"
  HEADER "${_pose_header}"
  VALUES "x_m~0.252081149088418:0.252081149090418" "y_m~0.261284030195093:0.261284030197093"
    "z_m~1.146412850426383:1.146412850428383" "qw~0.921686637019268:0.921686637021268"
    "qx~-0.189724000222200:-0.189724000220200" "qy~0.299738174494911:0.299738174496911"
    "qz~-0.157020933727029:-0.157020933725029" "sigma_1~2.246294133142631:2.246294133144631"
    "sigma_6~0.132315062895649:0.132315062897649")
# A first angle that is negative, with a blank after --q, and blanks inside the list. The arm
# stands straight up turned by -10 deg about the base: tool at (0, 0, 1.4), orientation
# Rz(-10 deg), i.e. qw = cos 5 deg, qz = -sin 5 deg (the sign fails if the minus is lost, the
# position if --q is ignored).
ftk_cli_test(analyze.q_negative ARGS --dh "${_baselines}/pa10.csv" --q "-10, 0,0,0,0,0,0"
  VALUES dof=7 "x_m~-1e-12:1e-12" "y_m~-1e-12:1e-12" "z_m~1.399999999999:1.400000000001"
    "qw~0.996194698090745:0.996194698092745" "qx~-1e-12:1e-12" "qy~-1e-12:1e-12"
    "qz~-0.087155742748658:-0.087155742746658" "sigma_6<1e-9")
ftk_cli_test(analyze.q_equals ARGS --dh "${_baselines}/pa10.csv" --q=0,0,90,154.16,90,0,0
  VALUES ${_pa10_table_values})

# The 4-joint baseline's task from its '# task:' line: pose and σ from tests/apps/dh_reference.py.
ftk_cli_test(analyze.4dof_task_from_file ARGS --dh "${_baselines}/4dof.csv"
  HEADER "dof,task,x_m,y_m,z_m,qw,qx,qy,qz,sigma_1,sigma_2,sigma_3"
  VALUES dof=4 task=position "x_m~0.410634505966430:0.410634505968430" "y_m~-0.500000000001:-0.499999999999"
    "z_m~0.300236747650724:0.300236747652724" "sigma_1~1.465218035868801:1.465218035870801"
    "sigma_2~0.964577421808825:0.964577421810825" "sigma_3~0.580724887516515:0.580724887518515")
# --task overrides the file; a 6-row Jacobian of 4 joints has 4 singular values.
ftk_cli_test(analyze.task_override ARGS --dh "${_baselines}/4dof.csv" --task pose
  HEADER "dof,task,x_m,y_m,z_m,qw,qx,qy,qz,sigma_1,sigma_2,sigma_3,sigma_4" VALUES task=pose)
ftk_cli_test(analyze.task_planar ARGS --dh "${_baselines}/8dof.csv" --task planar
  HEADER "dof,task,x_m,y_m,z_m,qw,qx,qy,qz,sigma_1,sigma_2" VALUES dof=8 task=planar)
# The README's worked example, figured by hand there.
ftk_cli_test(analyze.readme_example ARGS --dh "${CMAKE_CURRENT_SOURCE_DIR}/data/planar_2link.csv"
  --task planar HEADER "dof,task,x_m,y_m,z_m,qw,qx,qy,qz,sigma_1,sigma_2"
  VALUES dof=2 "x_m~0.499999999999:0.500000000001" "y_m~0.999999999999:1.000000000001"
    "z_m~-1e-12:1e-12" "qw~0.999999999999:1" "qz~-1e-12:1e-12"
    "sigma_1~1.144122805634369:1.144122805636369" "sigma_2~0.437016024447821:0.437016024449821")
# More joints than the fixed-size range (1…10): the dynamic fallback.
ftk_cli_test(analyze.dynamic_dof ARGS --dh "${CMAKE_CURRENT_SOURCE_DIR}/data/twelve_joints.csv"
  HEADER "${_pose_header}" VALUES dof=12 task=pose)

# ---- usage errors: exit code 2 ------------------------------------------------------------------
ftk_cli_test(analyze.no_dh RC 2 STDOUT "^$"
  STDERR "^ftk_analyze: give the robot with --dh FILE or --urdf FILE\n")
ftk_cli_test(analyze.unknown_option RC 2 ARGS --dh "${_baselines}/pa10.csv" --frobnicate
  STDERR "^ftk_analyze: .*--frobnicate")
ftk_cli_test(analyze.bad_task RC 2 ARGS --dh "${_baselines}/pa10.csv" --task posture
  STDERR "^ftk_analyze: --task: posture not in")
ftk_cli_test(analyze.q_count RC 2 ARGS --dh "${_baselines}/pa10.csv" --q 0,0,90
  STDERR "^ftk_analyze: --q has 3 angles, but [^ ]*pa10.csv has 7 joints\n")
# An empty angle is an error, not dropped (which would shift the angles after it to the wrong
# joints and, with one too many given, pass the count check).
ftk_cli_test(analyze.q_empty_angle RC 2 ARGS --dh "${_baselines}/pa10.csv" --q "0,0,,0,0,0,0,0"
  STDERR "^ftk_analyze: --q: angle 3 '' is not a finite number of degrees")
ftk_cli_test(analyze.q_not_a_number RC 2 ARGS --dh "${_baselines}/pa10.csv" --q "0,0,9x,0,0,0,0"
  STDERR "^ftk_analyze: --q: angle 3 '9x' is not a finite number of degrees")
ftk_cli_test(analyze.q_nan RC 2 ARGS --dh "${_baselines}/pa10.csv" --q "0,0,0,nan,0,0,0"
  STDERR "^ftk_analyze: --q: angle 4 'nan' is not a finite number")

# ---- input errors: exit code 3, compiler-style file:line:column ---------------------------------
ftk_cli_test(analyze.bad_file RC 3 ARGS --dh "${CMAKE_CURRENT_SOURCE_DIR}/data/bad_row.csv"
  STDERR "^ftk_analyze: [^\n]*/bad_row\\.csv:5:6: error: column 'a_m': 'x' is not a number\n$")
ftk_cli_test(analyze.missing_file RC 3 ARGS --dh no/such/arm.csv
  STDERR "^ftk_analyze: no/such/arm\\.csv: error: no such file \\(nor ")
ftk_cli_test(analyze.directory RC 3 ARGS --dh "${_baselines}"
  STDERR "^ftk_analyze: [^\n]*baselines: error: is a directory")

# --convention overrides the file's '# convention:' line: the unmarked copy of the modified table
# read --convention modified is the modified table (same pose), and the modified table read
# --convention standard is the unmarked copy read as it stands.
set(_unmarked "${CMAKE_CURRENT_SOURCE_DIR}/apps/data/4dof_modified_unmarked.csv")
ftk_cli_test(analyze.convention_modified ARGS --dh "${_unmarked}" --convention modified
  --kinematics-only
  SAME_AS --dh "${CMAKE_CURRENT_SOURCE_DIR}/apps/data/4dof_modified.csv" --kinematics-only
  DIFFERENT_FROM --dh "${_unmarked}" --kinematics-only)
ftk_cli_test(analyze.convention_standard
  ARGS --dh "${CMAKE_CURRENT_SOURCE_DIR}/apps/data/4dof_modified.csv" --convention standard
  --kinematics-only SAME_AS --dh "${_unmarked}" --kinematics-only)
ftk_cli_test(analyze.convention_unknown RC 2 ARGS --dh "${_unmarked}" --convention craig
  STDOUT "^$" STDERR "^ftk_analyze: --convention: craig not in \\{standard,modified\\}")
# --to-dh writes the convention it read.
ftk_cli_test(analyze.convention_to_dh ARGS --dh "${_unmarked}" --convention modified --to-dh
  STDOUT "\n# convention: modified\n")

# ---- finding the shipped baselines from anywhere ------------------------------------------------
# From the build tree: the source data dir.
ftk_cli_test(analyze.baseline_lookup_source ARGS --dh baselines/4dof.csv
  VALUES dof=4 task=position)
ftk_cli_test(analyze.baseline_lookup_bare_name ARGS --dh 8dof.csv VALUES dof=8)
# As the source tree names it (data/baselines/...), from a directory without data/.
ftk_cli_test(analyze.baseline_lookup_data_prefix ARGS --dh data/baselines/4dof.csv
  VALUES dof=4 task=position SAME_AS --dh "${_baselines}/4dof.csv")
ftk_cli_test(design.baseline_lookup_data_prefix EXE "$<TARGET_FILE:ftk_design>"
  ARGS --dh data/baselines/4dof.csv --max-evaluations 1 --quiet VALUES design=1 evaluations=1)
if(FTK_INSTALL)
  # From an installed tree: <prefix>/bin/../share/ftk. The probe exists only in the install, so
  # finding it proves the installed lookup (not the source-tree fallback) worked.
  set(_installed_exe "${FTK_TEST_PREFIX}/${CMAKE_INSTALL_BINDIR}/ftk_analyze")
  set(_probe "${FTK_TEST_PREFIX}/${CMAKE_INSTALL_DATADIR}/ftk/baselines/installed_probe.csv")
  ftk_cli_test(analyze.baseline_lookup_installed EXE "${_installed_exe}" FIXTURE ftk_installed
    ARGS --dh baselines/installed_probe.csv COPY "${_baselines}/pa10.csv=${_probe}" REMOVE "${_probe}"
    VALUES ${_pa10_table_values})
  ftk_cli_test(analyze.installed_pa10 EXE "${_installed_exe}" FIXTURE ftk_installed
    ARGS --dh baselines/pa10.csv VALUES ${_pa10_table_values})
  ftk_cli_test(analyze.baseline_lookup_installed_data_prefix EXE "${_installed_exe}"
    FIXTURE ftk_installed ARGS --dh data/baselines/installed_probe2.csv
    COPY "${_baselines}/pa10.csv=${FTK_TEST_PREFIX}/${CMAKE_INSTALL_DATADIR}/ftk/baselines/installed_probe2.csv"
    REMOVE "${FTK_TEST_PREFIX}/${CMAKE_INSTALL_DATADIR}/ftk/baselines/installed_probe2.csv"
    VALUES ${_pa10_table_values})
endif()

# ---- the full form: the size of the manifolds (docs/theory.md §4, re-measured figures) --------------
# Every per-joint range within ±0.05 rad of the table; 2π = 6.283185307179586.
set(_2pi "6.2331:6.28318530718")
ftk_cli_test(analyze.full_pa10 ARGS --dh "${_baselines}/pa10.csv"
  HEADER "${_pose_header}"
  VALUES "size_rad~35.85:35.95" "optimal_size_rad~43.9822:43.9823" "fraction~0.815:0.818" "manifolds>0"
    "range_1_rad~${_2pi}" "range_2_rad~${_2pi}" "range_3_rad~${_2pi}" "range_4_rad~0:0.05" "range_5_rad~${_2pi}"
    "range_6_rad~4.43:4.53" "range_7_rad~${_2pi}" "theta_4_deg=154.16" "theta_3_deg=90")
ftk_cli_test(analyze.full_4dof ARGS --dh "${_baselines}/4dof.csv"
  VALUES "size_rad~14.62:14.72" "optimal_size_rad~25.1327:25.1328" "manifolds>1" "range_1_rad~${_2pi}"
    "range_2_rad~2.29:2.39" "range_3_rad~2.17:2.27" "range_4_rad~3.77:3.87" theta_4_deg=145)
# The manifold through the table θ alone (no other IK solutions looked for).
ftk_cli_test(analyze.table_manifold_4dof ARGS --dh "${_baselines}/4dof.csv" --ik-starts 0
  VALUES "size_rad~11.91:12.01" manifolds=1 "range_1_rad~${_2pi}" "range_2_rad~1.32:1.42" "range_3_rad~2.17:2.27"
    "range_4_rad~2.04:2.14")
# Redundancy 2: the locked-joint measure is the size; eq. 7 beside it.
ftk_cli_test(analyze.locked_8dof ARGS --dh "${_baselines}/8dof.csv"
  VALUES "size_rad~41.80:41.90" "optimal_size_rad~50.2654:50.2655" "range_1_rad~${_2pi}" "range_2_rad~3.88:3.98"
    "range_3_rad~${_2pi}" "range_4_rad~4.11:4.21" "range_5_rad~4.11:4.21" "range_6_rad~${_2pi}" "range_7_rad~4.42:4.52"
    "range_8_rad~${_2pi}" "size_eq7_rad>0")
# --verify-locked: the locked-joint measure agrees with the tracer (redundancy 1).
ftk_cli_test(analyze.verify_locked_pa10 ARGS --dh "${_baselines}/pa10.csv" --verify-locked
  VALUES "size_rad~35.85:35.95" "size_locked_rad~35.85:35.95")
ftk_cli_test(analyze.verify_locked_4dof ARGS --dh "${_baselines}/4dof.csv" --verify-locked
  VALUES "size_rad~14.62:14.72" "size_locked_rad~14.62:14.72")
# --find-max: the largest manifold anywhere, well above the source's claimed maximum 20.45.
ftk_cli_test(analyze.find_max_4dof ARGS --dh "${_baselines}/4dof.csv" --find-max
  VALUES "size_rad>24.7" "fraction>0.98")
# The same seed gives the same row, and not the row of the default seed 1: a --seed that were
# ignored would give that one. Another seed draws other random starts, so --find-max ends at
# another location.
ftk_cli_test(analyze.seed_deterministic ARGS --dh "${_baselines}/4dof.csv" --find-max --find-max-starts 40 --seed 3
  SAME_AS --dh "${_baselines}/4dof.csv" --find-max --find-max-starts 40 --seed 3
  DIFFERENT_FROM --dh "${_baselines}/4dof.csv" --find-max --find-max-starts 40)
ftk_cli_test(analyze.seed_matters ARGS --dh "${_baselines}/4dof.csv" --find-max --find-max-starts 40 --seed 3
  DIFFERENT_FROM --dh "${_baselines}/4dof.csv" --find-max --find-max-starts 40 --seed 4)
# --trace: every sample, in the documented columns, with finite numbers.
ftk_cli_test(analyze.trace_4dof ARGS --dh "${_baselines}/4dof.csv" --trace trace.csv
  VALUES "size_rad~14.62:14.72" FILE trace.csv
  FILE_MATCHES "^manifold,branch,s_rad,theta_1_deg,theta_2_deg,theta_3_deg,theta_4_deg,cond,source,joint,rel_manipulability\n1,1,[-0-9.e]+,[-0-9.e]+,[-0-9.e]+,[-0-9.e]+,[-0-9.e]+,[0-9.e+]+,traced,,[0-9.e-]+\n")
# Redundancy 2 (docs/theory.md §3.6, eq. 3.5): frac_cond_below is the share of the regular
# configurations the locked-joint sweep and eq. 7 visited whose condition number is below
# --cond-threshold, a number in [0, 1] (it was a 0 that meant "not computed"). κ = σ_1/σ_m ≥ 1,
# so below a threshold of 1 there is none (0), and below 1e300 every regular one (1).
ftk_cli_test(analyze.frac_cond_below_8dof ARGS --dh "${_baselines}/8dof.csv"
  VALUES "frac_cond_below~0:1")
ftk_cli_test(analyze.frac_cond_below_bounds ARGS --dh "${_baselines}/8dof.csv" --cond-threshold 1
  VALUES "frac_cond_below=0")
# --trace at redundancy 2 writes the configurations the two measures visited: the sweep's grid
# solutions (source locked, joint the one held; a joint on an exact circle has none) and eq. 7's
# starts and steps (source eq7, joint empty for a start), manifold, branch and s empty; a
# threshold above every condition number counts them all.
ftk_cli_test(analyze.trace_8dof ARGS --dh "${_baselines}/8dof.csv" --trace trace.csv
  --cond-threshold 1e300 VALUES "frac_cond_below=1" FILE trace.csv
  FILE_MATCHES "^manifold,branch,s_rad,theta_1_deg,theta_2_deg,theta_3_deg,theta_4_deg,theta_5_deg,theta_6_deg,theta_7_deg,theta_8_deg,cond,source,joint,rel_manipulability\n,,(,[-0-9.e]+)+,[0-9.e+]*,locked,[0-9]+,[0-9.e-]*\n.*\n,,(,[-0-9.e]+)+,[0-9.e+]*,eq7,,[0-9.e-]*\n.*,eq7,[0-9]+,[0-9.e-]*\n$")
# Local fault tolerance (docs/theory.md §6.2): tests/apps/local_reference.py recomputes min_i ρ_i
# at every --trace row by the determinant formula (closed-form planar Jacobian, Cauchy–Binet
# determinants), the row's figures at their configuration, and for three joints (r = 1) the
# maximum over the whole self-motion manifolds from their closed-form parametrization (the
# traced samples' maximum may lie below it by the sampling, at most 0.02 here). Four joints: r = 2,
# the rows of the locked-joint sweep and eq. 7.
if(FTK_PYTHON3)
  set(_local_reference "${CMAKE_CURRENT_LIST_DIR}/local_reference.py")
  ftk_cli_test(analyze.local_planar3 EXE "${FTK_PYTHON3}"
    ARGS "${_local_reference}" $<TARGET_FILE:ftk_analyze>
      --dh "${CMAKE_CURRENT_SOURCE_DIR}/apps/data/planar_3link.csv"
    STDOUT "^local: [0-9]+ trace rows agree; [^\n]*; the manifolds' maximum [0-9.]+\n$")
  ftk_cli_test(analyze.local_planar4 EXE "${FTK_PYTHON3}"
    ARGS "${_local_reference}" $<TARGET_FILE:ftk_analyze>
      --dh "${CMAKE_CURRENT_SOURCE_DIR}/apps/data/planar_4link.csv" --locked-step 5
    STDOUT "^local: [0-9]+ trace rows agree; rel_manipulability [0-9.]+, post_failure_sigma_min [0-9.]+\n$")
endif()
# The columns on the 4-joint baseline (r = 1): the bound √(1/4) = 0.5 exactly, the best worst
# case at most that, a configuration in degrees; the summary says it.
ftk_cli_test(analyze.local_4dof ARGS --dh "${_baselines}/4dof.csv"
  VALUES "rel_manipulability~0.01:0.5" rel_manipulability_bound=0.5 "post_failure_sigma_min>0"
    "rel_manipulability_theta_1_deg~-180:180" "rel_manipulability_theta_4_deg~-180:180"
  STDERR "\n  local: best worst-case relative manipulability [0-9.]+ of the bound sqrt\\(r/n\\) = 0\\.5 \\([0-9.]+ %\\), joint [1-4] the worst there\n    reached at \\[deg\\]: [^\n]*\n    worst-case post-failure sigma_min there: [0-9.]+\n")
# Not redundant (6 rows, 4 joints): kinematic columns, a size of 0, said once on stderr.
ftk_cli_test(analyze.not_redundant ARGS --dh "${_baselines}/4dof.csv" --task pose
  VALUES size_rad=0 range_1_rad=0 "rel_manipulability=" "rel_manipulability_bound="
    "post_failure_sigma_min=" "rel_manipulability_theta_1_deg=" STDERR "not redundant")
# A figure that cannot be computed is an empty cell, never inf or nan: the iiwa stretched out
# (q = 0) is singular at every traced point, so no condition number is finite there.
if(FTK_HAVE_URDF)
  ftk_cli_test(analyze.no_inf_min_cond ARGS --urdf "${PROJECT_SOURCE_DIR}/data/robots/kuka_iiwa7.urdf"
    --limits VALUES "min_cond=" "size_rad>0")
endif()
# --trace naming the robot file (by another spelling) is a usage error; the file stays.
ftk_cli_test(analyze.trace_is_input RC 2 ARGS --dh arm.csv --trace ./arm.csv
  COPY "${_baselines}/4dof.csv=${_cli_work}/analyze.trace_is_input/arm.csv" UNCHANGED arm.csv
  STDOUT "^$" STDERR "^ftk_analyze: --trace: \\./arm\\.csv is the robot file")
# An output that cannot be written is exit code 4 (README), with the file in the message and no
# row on stdout: the trace into a "directory" that is a file.
ftk_cli_test(analyze.trace_unwritable RC 4 ARGS --dh "${_baselines}/4dof.csv"
  --trace "${_baselines}/4dof.csv/trace.csv"
  STDOUT "^$" STDERR "^ftk_analyze: --trace: [^\n]*4dof\\.csv/trace\\.csv: error: cannot write there: [^\n]*4dof\\.csv is not a directory\n$")
# Modified DH (Craig): the 4-joint baseline rewritten row by row (alpha_{i-1}, a_{i-1}, d_i,
# theta_i; the last link a_4 as the tool frame) is the same arm: the pose and σ of the standard
# table (tests/apps/dh_reference.py, ±1e-12) and its manifolds (docs/theory.md §4: 14.67 and
# the ranges, ±0.05).
ftk_cli_test(analyze.modified_dh ARGS --dh "${CMAKE_CURRENT_SOURCE_DIR}/apps/data/4dof_modified.csv"
  VALUES dof=4 task=position "x_m~0.410634505966430:0.410634505968430"
    "y_m~-0.500000000001:-0.499999999999" "z_m~0.300236747650724:0.300236747652724"
    "sigma_1~1.465218035868801:1.465218035870801" "sigma_3~0.580724887516515:0.580724887518515"
    "size_rad~14.62:14.72" "manifolds>1" "range_1_rad~${_2pi}" "range_2_rad~2.29:2.39" "range_3_rad~2.17:2.27"
    "range_4_rad~3.77:3.87")
# The orientation task: the tool's orientation, its Jacobian and so every figure of the measure
# do not depend on the link lengths a and d, so an arm with other ones measures the same.
ftk_cli_test(analyze.orientation_ignores_lengths
  ARGS --dh "${_baselines}/4dof.csv" --task orientation VALUES task=orientation "size_rad>0"
  SAME_AS --dh "${CMAKE_CURRENT_SOURCE_DIR}/apps/data/4dof_other_lengths.csv" --task orientation
  IGNORE x_m y_m z_m)
# The orientation task through the measure, with a known answer: the joints 1 and 2 of
# tests/apps/data/orientation_parallel.csv have parallel axes, so the orientation depends on
# θ1 + θ2 only and every manifold is θ1 = t, θ2 = c − t with θ3, θ4 fixed (closed form, see the
# file): ranges 2π, 2π, 0, 0, size 4π = 12.566370614359172. Pose and σ (φ, 1, 1/φ, φ the golden
# ratio) from tests/apps/dh_reference.py, ±1e-12. (The position task of the same table measures
# 2.72: the task decides.) The same table in modified DH (Craig's rows and a tool frame) is the
# same arm: the same figures.
set(_orientation_values dof=4 task=orientation
  "x_m~1.007647405082355:1.007647405084355" "y_m~0.06215025830143965:0.06215025830343965"
  "z_m~0.3707106781176548:0.3707106781196548" "qw~0.09904576054028762:0.09904576054228762"
  "qx~-0.8923991008335228:-0.8923991008315228" "qy~-0.2391176183953345:-0.2391176183933345"
  "qz~-0.3696438106153861:-0.3696438106133861" "sigma_1~1.618033988748895:1.618033988750895"
  "sigma_2~0.999999999999:1.000000000001" "sigma_3~0.6180339887488948:0.6180339887508948"
  "size_rad~12.56637061435:12.56637061436" "optimal_size_rad~25.1327412287:25.1327412288"
  "range_1_rad~6.283185307:6.28318530718" "range_2_rad~6.283185307:6.28318530718" "range_3_rad~0:1e-9"
  "range_4_rad~0:1e-9" "manifolds>0")
ftk_cli_test(analyze.orientation_parallel
  ARGS --dh "${CMAKE_CURRENT_SOURCE_DIR}/apps/data/orientation_parallel.csv"
  VALUES ${_orientation_values})
ftk_cli_test(analyze.orientation_parallel_modified
  ARGS --dh "${CMAKE_CURRENT_SOURCE_DIR}/apps/data/orientation_parallel_modified.csv"
  VALUES ${_orientation_values})
# --kinematics-only: the first form, exactly.
ftk_cli_test(analyze.kinematics_only ARGS --dh "${_baselines}/pa10.csv" --kinematics-only
  STDOUT "^${_pose_header}\n[^\n]*\n$")

# --limits: the planar arm of tests/data/limits_planar.csv, whose limited piece is known in closed
# form (ranges 40°, 0, 40°; optimum 90° + 360° + 100°); without --limits the same table measures
# the whole circle of joint 1 and the optimum is 3·2π.
set(_limits_planar "${PROJECT_SOURCE_DIR}/tests/data/limits_planar.csv")
ftk_cli_test(analyze.limits_planar ARGS --dh "${_limits_planar}" --limits --verify-locked
  VALUES limits=on "optimal_size_rad~9.5993108:9.5993109" "size_rad~1.39616:1.39636"
         "range_1_rad~0.69805:0.69815" "range_2_rad~0:1e-6" "range_3_rad~0.69805:0.69815"
         "size_locked_rad~1.3952:1.3972" "x_m~0.999999999999:1.000000000001")
ftk_cli_test(analyze.limits_off_planar ARGS --dh "${_limits_planar}"
  VALUES limits=off "optimal_size_rad~18.849555:18.849556" "range_1_rad~${_2pi}")
ftk_cli_test(analyze.limits_none_in_file ARGS --dh "${_baselines}/4dof.csv" --limits
  VALUES limits=on "optimal_size_rad~25.1327:25.1328" "size_rad~14.62:14.72" STDERR "gives no joint limits")

# ---- ftk_design ---------------------------------------------------------------------------------
set(_design "$<TARGET_FILE:ftk_design>")
ftk_cli_test(design.help EXE "${_design}" ARGS --help
  STDOUT "--dh FILE.*--restarts.*--backend.*--format FORMAT.*Columns [^\n]*\n  design  +-  +1\.\.restarts\n.*\n  time_s  +s  +wall time[^\n]*\n.*\n  alpha_i_deg  +deg  +DH twist of joint i\n  a_i_m  +m  +DH length of joint i\n  d_i_m  +m  +DH offset of joint i\n.*Exit codes:")
# Each tool's exit-code footer lists the usage errors it can raise: ftk_design has no --q.
ftk_cli_test(design.help_usage_errors EXE "${_design}" ARGS --help
  STDOUT "\n  2  usage error \\(bad option, no --dh or --urdf, bad --task, --free/--fix")
ftk_cli_test(analyze.help_usage_errors ARGS --help
  STDOUT "\n  2  usage error \\(bad option, no --dh or --urdf, bad --q \\(count, number\\)")
# --restart K runs restart K of the batch on its own: the row of design 3 of a 4-restart run,
# digit for digit (seconds aside), its design column 3.
ftk_cli_test(design.restart_alone EXE "${_design}"
  ARGS --dh "${_baselines}/4dof.csv" --seed 7 --restarts 4 --restart 3 --max-evaluations 8 --quiet
  VALUES design=3
  SAME_AS --dh "${_baselines}/4dof.csv" --seed 7 --restarts 4 --max-evaluations 8 --quiet
  SAME_AS_ROW 3 IGNORE time_s)
ftk_cli_test(design.restart_without_restarts EXE "${_design}"
  ARGS --dh "${_baselines}/4dof.csv" --seed 7 --restart 3 --max-evaluations 8 --quiet
  VALUES design=3
  SAME_AS --dh "${_baselines}/4dof.csv" --seed 7 --restarts 3 --max-evaluations 8 --quiet
  SAME_AS_ROW 3 IGNORE time_s)
ftk_cli_test(design.restart_beyond_restarts EXE "${_design}" RC 2
  ARGS --dh "${_baselines}/4dof.csv" --restarts 2 --restart 3
  STDOUT "^$" STDERR "^ftk_design: --restart 3 is beyond --restarts 2\n")
# The main job: the 4-joint baseline designed to the optimum 4·2π, confirmed by the locked-joint
# measure.
ftk_cli_test(design.4dof EXE "${_design}" ARGS --dh "${_baselines}/4dof.csv" --quiet
  STDOUT "^design,seed,backend,status,size_rad,optimal_size_rad,fraction,"
  VALUES design=1 status=optimal "fraction~0.999:1.0000001" "size_locked_rad~25.08:25.1328"
    "range_1_rad~6.27:6.28318530718" "range_4_rad~6.27:6.28318530718" limits=off)
# --limits: the 4-joint baseline with limits on joints 1 and 4 (tests/data/4dof_limits.csv) is
# designed towards the sum of the limit widths, 300° + 2·360° + 280°, and no range exceeds its
# joint's width; the written design keeps the limits, and ftk_analyze --limits re-measures it at
# the optimum.
set(_4dof_limits "${PROJECT_SOURCE_DIR}/tests/data/4dof_limits.csv")
ftk_cli_test(design.limits EXE "${_design}" SETUP design_limits
  ARGS --dh "${_4dof_limits}" --limits --quiet --out-dir out
  VALUES status=optimal limits=on "optimal_size_rad~22.6892802:22.6892803" "fraction~0.999:1.0000001"
    "range_1_rad<5.2359878" "range_4_rad<4.8869220" "size_locked_rad~22.64:22.6892803"
  FILE out/design_1.csv FILE_MATCHES "min_deg,max_deg\n[^\n]*,-150,150\n")
ftk_cli_test(analyze.design_limits FIXTURE design_limits
  ARGS --dh "${_cli_work}/design.limits/out/design_1.csv" --limits
  VALUES limits=on "optimal_size_rad~22.6892802:22.6892803" "size_rad~22.666:22.6892803")
ftk_cli_test(design.limits_none_in_file EXE "${_design}" ARGS --dh "${_baselines}/4dof.csv" --limits
  --quiet --max-evaluations 2 VALUES limits=on "optimal_size_rad~25.1327:25.1328" STDERR "gives no joint limits")
# From the 7- and 8-joint baselines (issue 4: --seed 1 --restarts 2 --threads 2; measured: PA-10
# 4 s, 8-joint 52 s on 2 cores), both restarts reach the optimum, and the written designs
# re-measure there with ftk_analyze. No --time-limit, which would make the result depend on the
# machine's speed; ctest's TIMEOUT guards against a regression hanging CI.
ftk_cli_test(design.pa10 EXE "${_design}" SETUP design_pa10 TIMEOUT 1200
  ARGS --dh "${_baselines}/pa10.csv" --seed 1 --restarts 2 --threads 2 --quiet
    --out designs.csv --out-dir out
  FILE designs.csv FILE_MATCHES "\n1,1,coordinate,optimal,[^\n]*\n2,[0-9]+,coordinate,optimal,")
ftk_cli_test(analyze.design_pa10 FIXTURE design_pa10 ARGS --dh "${_cli_work}/design.pa10/out/design_2.csv"
  VALUES "size_rad~43.938:43.9823" "optimal_size_rad~43.9822:43.9823")
# The default backend by redundancy (README, "Benchmarks"): Nelder-Mead for r >= 2 where the
# build has NLopt, the coordinate ascent otherwise; --backend overrides it.
if(FTK_HAVE_NLOPT)
  set(_default_r2 "nlopt:neldermead")
else()
  set(_default_r2 "coordinate")
endif()
ftk_cli_test(design.default_backend_r2 EXE "${_design}" ARGS --dh "${_baselines}/8dof.csv" --quiet
  --max-evaluations 1 VALUES backend=${_default_r2} evaluations=1)
ftk_cli_test(design.backend_overrides_default EXE "${_design}" ARGS --dh "${_baselines}/8dof.csv"
  --quiet --max-evaluations 1 --backend coordinate VALUES backend=coordinate evaluations=1)
ftk_cli_test(design.8dof EXE "${_design}" SETUP design_8dof TIMEOUT 3000
  ARGS --dh "${_baselines}/8dof.csv" --seed 1 --restarts 2 --threads 2 --quiet
    --out designs.csv --out-dir out
  FILE designs.csv FILE_MATCHES "\n1,1,${_default_r2},optimal,[^\n]*\n2,[0-9]+,${_default_r2},optimal,")
ftk_cli_test(analyze.design_8dof FIXTURE design_8dof ARGS --dh "${_cli_work}/design.8dof/out/design_1.csv"
  VALUES "size_rad~50.215:50.2655" "optimal_size_rad~50.2654:50.2655" "size_locked_rad>0" "size_eq7_rad>0")
# Same CSV whatever --threads is (timing columns aside).
ftk_cli_test(design.threads EXE "${_design}"
  ARGS --dh "${_baselines}/4dof.csv" --restarts 3 --threads 1 --seed 5 --quiet
  SAME_AS --dh "${_baselines}/4dof.csv" --restarts 3 --threads 2 --seed 5 --quiet
  IGNORE time_s)
# --out writes the CSV atomically; --max-evaluations is honoured.
ftk_cli_test(design.out EXE "${_design}" ARGS --dh "${_baselines}/4dof.csv" --quiet --out designs.csv
  FILE designs.csv
  FILE_MATCHES "^# ftk_design [0-9][^\n]*\n(# [a-z_]+:[^\n]*\n)+design,seed,backend,status,size_rad,")
ftk_cli_test(design.budget EXE "${_design}" ARGS --dh "${_baselines}/4dof.csv" --quiet
  --max-evaluations 3 VALUES status=budget "evaluations~1:3")
ftk_cli_test(design.bad_backend EXE "${_design}" RC 2 ARGS --dh "${_baselines}/4dof.csv"
  --backend simplex STDERR "^ftk_design: [^\n]*simplex")
ftk_cli_test(design.bad_fix EXE "${_design}" RC 2 ARGS --dh "${_baselines}/4dof.csv"
  --fix alpha_9 STDERR "^ftk_design: [^\n]*alpha_9")
ftk_cli_test(design.missing_file EXE "${_design}" RC 3 ARGS --dh no/such/arm.csv
  STDERR "^ftk_design: no/such/arm\\.csv: error: ")
ftk_cli_test(design.bad_file EXE "${_design}" RC 3 ARGS --dh "${CMAKE_CURRENT_SOURCE_DIR}/data/bad_row.csv"
  STDERR "^ftk_design: [^\n]*/bad_row\\.csv:5:6: error: ")
if(FTK_HAVE_NLOPT)
  ftk_cli_test(design.nlopt_4dof EXE "${_design}" ARGS --dh "${_baselines}/4dof.csv" --quiet
    --backend nlopt:neldermead VALUES backend=nlopt:neldermead status=optimal "fraction>0.999")
  # Another NLopt method: sbplx takes the baseline (14.67 of 25.13 rad at its table
  # configuration, docs/theory.md §4) to the optimum as well.
  ftk_cli_test(design.nlopt_sbplx_4dof EXE "${_design}" ARGS --dh "${_baselines}/4dof.csv" --quiet
    --backend nlopt:sbplx VALUES backend=nlopt:sbplx status=optimal "fraction>0.999")
endif()

# r = 2 with another objective: the design's size is the figure ftk_analyze reports for the
# written design, digit for digit: size_locked_rad with --measure locked, size_rad with --measure
# union.
foreach(_m locked union)
  ftk_cli_test(design.measure_${_m} EXE "${_design}" SETUP design_measure_${_m}
    ARGS --dh "${_baselines}/8dof.csv" --measure ${_m} --max-evaluations 3 --quiet
      --out designs.csv --out-dir out
    FILE designs.csv FILE_MATCHES "\ndesign,[^\n]*\n1,1,${_default_r2},budget,")
endforeach()
ftk_cli_test(analyze.design_measure_locked FIXTURE design_measure_locked
  WORKDIR "${_cli_work}/design.measure_locked" ARGS --dh out/design_1.csv
  SAME_VALUES "size_locked_rad=designs.csv:size_rad")
ftk_cli_test(analyze.design_measure_union FIXTURE design_measure_union
  WORKDIR "${_cli_work}/design.measure_union" ARGS --dh out/design_1.csv
  SAME_VALUES "size_rad=designs.csv:size_rad" "size_locked_rad=designs.csv:size_locked_rad"
    "size_eq7_rad=designs.csv:size_eq7_rad")
# A task the arm is not redundant for (4 joints, 6-D pose) has nothing to design: said on
# stderr, status not-redundant with empty figures and DH cells, exit code 6.
ftk_cli_test(design.not_redundant EXE "${_design}" RC 6 ARGS --dh "${_baselines}/4dof.csv"
  --task pose --quiet VALUES status=not-redundant "size_rad=" "fraction=" "range_1_rad=" "a_1_m=" "alpha_1_deg="
  "theta_1_deg=" STDERR "ftk_design: the task is not redundant \\(n = 4 <= m = 6\\)")
# The written design's a, d [m] and alpha [deg] lie on the default --snap grid of 1e-9: each DH
# cell of design_1.csv has at most 9 decimals (108.9, not 108.89999999999999), and the file
# re-measures to exactly the design's size (the tracer with the designer's 16 IK starts).
set(_snapped "-?[0-9]+(\\.[0-9]?[0-9]?[0-9]?[0-9]?[0-9]?[0-9]?[0-9]?[0-9]?[0-9]?)?(e-[0-9]+)?")
ftk_cli_test(design.snap EXE "${_design}" SETUP design_snap
  ARGS --dh "${_baselines}/4dof.csv" --seed 1 --quiet --out designs.csv --out-dir out
  FILE out/design_1.csv
  FILE_MATCHES "alpha_deg,a_m,d_m,theta_deg\n(${_snapped},${_snapped},${_snapped},[-0-9.e]+\n)+$")
ftk_cli_test(analyze.design_snap FIXTURE design_snap WORKDIR "${_cli_work}/design.snap"
  ARGS --dh out/design_1.csv --ik-starts 16 SAME_VALUES "size_rad=designs.csv:size_rad")
# A figure that was not computed is empty: redundancy 1 has no eq. 7 figure.
ftk_cli_test(design.empty_cells EXE "${_design}" ARGS --dh "${_baselines}/4dof.csv" --quiet
  --max-evaluations 3 VALUES status=budget "size_eq7_rad=" "size_locked_rad=")

# --time-limit: a limit shorter than any size evaluation (one drives the arm to a singularity and
# traces its manifolds, far more than a nanosecond) ends the run right after the baseline is
# measured, whatever the machine's speed: status budget after 1 evaluation. Without it the same
# command goes on to the optimum (design.4dof).
ftk_cli_test(design.time_limit EXE "${_design}" ARGS --dh "${_baselines}/4dof.csv" --time-limit 1e-9
  --quiet VALUES status=budget evaluations=1 "size_rad>0")

# ---- --format csv|json|table: the same cells, keyed or aligned ------------------------------------
# tests/apps/check_format.py runs the tool twice, with --format csv and with the format under
# test, and compares the two writers' outputs as Python's csv and json modules read them: the
# same columns in the same order, every JSON number equal to the CSV cell's double, an empty cell
# null, the table's cells aligned. --keys are the documented columns (README, --help).
find_program(FTK_PYTHON3 python3)
set(_check_format "${CMAKE_CURRENT_LIST_DIR}/check_format.py")
set(_4dof_keys "dof,task,x_m,y_m,z_m,qw,qx,qy,qz,sigma_1,sigma_2,sigma_3,size_rad,optimal_size_rad,limits,fraction,manifolds,singular_points,min_cond,frac_cond_below,range_1_rad,range_2_rad,range_3_rad,range_4_rad,theta_1_deg,theta_2_deg,theta_3_deg,theta_4_deg")
set(_design_keys "design,seed,backend,status,size_rad,optimal_size_rad,fraction,evaluations,time_s,min_cond,size_locked_rad,size_eq7_rad,range_1_rad,range_4_rad,theta_1_deg,theta_4_deg,alpha_1_deg,a_1_m,d_1_m,alpha_4_deg,a_4_m,d_4_m,limits")
if(FTK_PYTHON3)
  ftk_cli_test(analyze.format_json EXE "${FTK_PYTHON3}"
    ARGS "${_check_format}" --keys "${_4dof_keys}" json $<TARGET_FILE:ftk_analyze>
      --dh "${_baselines}/4dof.csv"
    STDOUT "^json: 1 row\\(s\\) of 35 columns agree with the CSV\n$")
  ftk_cli_test(analyze.format_table EXE "${FTK_PYTHON3}"
    ARGS "${_check_format}" table $<TARGET_FILE:ftk_analyze> --dh "${_baselines}/4dof.csv"
    STDOUT "^table: 1 row\\(s\\) of 35 columns agree with the CSV\n$")
  ftk_cli_test(analyze.format_json_pairs EXE "${FTK_PYTHON3}"
    ARGS "${_check_format}" json $<TARGET_FILE:ftk_analyze> --dh "${_planar4}" --failures 2
      --pair-step 15 --quiet
    STDOUT "^json: 1 row\\(s\\) of 47 columns agree with the CSV\n$")
  ftk_cli_test(analyze.format_table_pairs EXE "${FTK_PYTHON3}"
    ARGS "${_check_format}" table $<TARGET_FILE:ftk_analyze> --dh "${_planar4}" --failures 2
      --pair-step 15 --quiet
    STDOUT "^table: 1 row\\(s\\) of 47 columns agree with the CSV\n$")
  # Redundancy 1 with a budget of 3 evaluations: no eq. 7 figure and no locked-joint check, so
  # size_eq7_rad and size_locked_rad are null (design.empty_cells: empty in the CSV).
  ftk_cli_test(design.format_json EXE "${FTK_PYTHON3}"
    ARGS "${_check_format}" --array --keys "${_design_keys}" --null size_eq7_rad,size_locked_rad
      --ignore time_s json $<TARGET_FILE:ftk_design> --dh "${_baselines}/4dof.csv"
      --max-evaluations 3 --restarts 2 --quiet
    STDOUT "^json: 2 row\\(s\\) of 33 columns agree with the CSV\n$")
  ftk_cli_test(design.format_table EXE "${FTK_PYTHON3}"
    ARGS "${_check_format}" --ignore time_s table $<TARGET_FILE:ftk_design>
      --dh "${_baselines}/4dof.csv" --max-evaluations 3 --restarts 2 --quiet
    STDOUT "^table: 2 row\\(s\\) of 33 columns agree with the CSV\n$")
  # The column tables of --help are README.md's, line for line.
  ftk_cli_test(analyze.help_columns_in_readme EXE "${FTK_PYTHON3}"
    ARGS "${_check_format}" readme "${PROJECT_SOURCE_DIR}/README.md" $<TARGET_FILE:ftk_analyze>)
  ftk_cli_test(design.help_columns_in_readme EXE "${FTK_PYTHON3}"
    ARGS "${_check_format}" readme "${PROJECT_SOURCE_DIR}/README.md" "${_design}")
  if(FTK_HAVE_URDF)
    # An empty figure is null: min_cond of the iiwa stretched out (analyze.no_inf_min_cond).
    ftk_cli_test(analyze.format_json_null EXE "${FTK_PYTHON3}"
      ARGS "${_check_format}" --null min_cond json $<TARGET_FILE:ftk_analyze>
        --urdf "${PROJECT_SOURCE_DIR}/data/robots/kuka_iiwa7.urdf" --limits
      STDOUT "^json: 1 row")
  endif()
endif()
# The exact text, independently of the checker: one JSON object with the strings quoted and the
# numbers bare; a single row transposed, names padded to the longest (sigma_6, 7 characters)
# plus two blanks; --trace stays CSV whatever --format says.
ftk_cli_test(analyze.format_json_text ARGS --dh "${_baselines}/pa10.csv" --kinematics-only
  --format json
  STDOUT "^\\{\"dof\": 7, \"task\": \"pose\", \"x_m\": -?[0-9][^,]*, \"y_m\": 0\\.41406655761657[0-9]*, \"z_m\": [^,]+, \"qw\": [^,]+, \"qx\": [^,]+, \"qy\": [^,]+, \"qz\": [^,]+, \"sigma_1\": 2\\.03214081088[0-9]*, \"sigma_2\": [^,]+, \"sigma_3\": [^,]+, \"sigma_4\": [^,]+, \"sigma_5\": [^,]+, \"sigma_6\": [^,}]+\\}\n$")
ftk_cli_test(analyze.format_table_text ARGS --dh "${_baselines}/pa10.csv" --kinematics-only
  --format table
  STDOUT "^dof      7\ntask     pose\nx_m      [^ \n]+\ny_m      0\\.41406655761657[0-9]*\nz_m      [^ \n]+\nqw       [^ \n]+\nqx       [^ \n]+\nqy       [^ \n]+\nqz       [^ \n]+\nsigma_1  2\\.03214081088[0-9]*\nsigma_2  [^ \n]+\nsigma_3  [^ \n]+\nsigma_4  [^ \n]+\nsigma_5  [^ \n]+\nsigma_6  [^ \n]+\n$")
ftk_cli_test(analyze.format_trace_stays_csv ARGS --dh "${_baselines}/4dof.csv" --format json
  --trace trace.csv STDOUT "^\\{\"dof\": 4, \"task\": \"position\", " FILE trace.csv
  FILE_MATCHES "^manifold,branch,s_rad,theta_1_deg,")
# ftk_design: an array of objects, also into --out; one design as a table is transposed (the
# longest name, optimal_size_rad, is 16 characters); an empty figure shows as "-".
ftk_cli_test(design.format_json_out EXE "${_design}" ARGS --dh "${_baselines}/4dof.csv" --quiet
  --max-evaluations 3 --format json --out designs.json STDOUT "^$" FILE designs.json
  FILE_MATCHES "^\\[\n \\{\"design\": 1, \"seed\": 1, \"backend\": \"coordinate\", \"status\": \"budget\", \"size_rad\": [0-9][^,]*, [^\n]*\"size_locked_rad\": null, \"size_eq7_rad\": null, [^\n]*\"limits\": \"off\"\\}\n\\]\n$")
ftk_cli_test(design.format_table_text EXE "${_design}" ARGS --dh "${_baselines}/4dof.csv" --quiet
  --max-evaluations 3 --format table
  STDOUT "^design            1\nseed              1\nbackend           coordinate\nstatus            budget\nsize_rad          [0-9][^ \n]*\noptimal_size_rad  25\\.13274122871834[0-9]*\n.*\nsize_locked_rad   -\nsize_eq7_rad      -\n.*\nlimits            off\n$")
# A --format that is not one of the three is a usage error.
ftk_cli_test(analyze.bad_format RC 2 ARGS --dh "${_baselines}/4dof.csv" --format xml STDOUT "^$"
  STDERR "^ftk_analyze: --format: xml not in")
ftk_cli_test(design.bad_format EXE "${_design}" RC 2 ARGS --dh "${_baselines}/4dof.csv"
  --format yaml STDOUT "^$" STDERR "^ftk_design: --format: yaml not in")

# ---- output safety: exit code 4, outputs that are the input, --out-dir all or nothing ------------
ftk_cli_test(design.out_unwritable EXE "${_design}" RC 4
  ARGS --dh "${_baselines}/4dof.csv" --max-evaluations 1 --quiet
    --out "${_baselines}/4dof.csv/designs.csv"
  STDOUT "^$" STDERR "^ftk_design: --out: [^\n]*4dof\\.csv/designs\\.csv: error: cannot write there: [^\n]*4dof\\.csv is not a directory\n$")
ftk_cli_test(design.out_is_input EXE "${_design}" RC 2 ARGS --dh arm.csv --out ./arm.csv
  COPY "${_baselines}/4dof.csv=${_cli_work}/design.out_is_input/arm.csv" UNCHANGED arm.csv
  STDOUT "^$" STDERR "^ftk_design: --out: \\./arm\\.csv is the robot file")
# --out-dir replaces its directory as a whole: one that holds the robot file is refused.
ftk_cli_test(design.out_dir_holds_input EXE "${_design}" RC 2 ARGS --dh arm.csv --out-dir .
  COPY "${_baselines}/4dof.csv=${_cli_work}/design.out_dir_holds_input/arm.csv" UNCHANGED arm.csv
  STDOUT "^$" STDERR "^ftk_design: --out-dir: \\. holds the robot file")
# A target that cannot take the directory (a file of that name): exit 4 (found before the work),
# and nothing left behind, neither files nor a staging directory.
ftk_cli_test(design.out_dir_all_or_nothing EXE "${_design}" RC 4
  ARGS --dh "${_baselines}/4dof.csv" --max-evaluations 1 --quiet --out-dir out
  COPY "${_baselines}/4dof.csv=${_cli_work}/design.out_dir_all_or_nothing/out" UNCHANGED out
  ABSENT ".out.*" "design_*" STDOUT "^$" STDERR "^ftk_design: [^\n]*out: error: exists and is not a directory")

# Outputs that cannot be written are found before the work (issue 11): the 8-joint baseline
# designs for a minute, the checks take milliseconds, so exit 4 within the TIMEOUT shows that
# nothing ran first.
ftk_cli_test(design.out_dir_parent_missing EXE "${_design}" RC 4 TIMEOUT 0.5
  ARGS --dh "${_baselines}/8dof.csv" --quiet --out-dir no/such/out
  STDOUT "^$" STDERR "^ftk_design: --out-dir: no/such/out: error: cannot write there: the directory no/such does not exist\n$")
ftk_cli_test(design.out_dir_parent_is_file EXE "${_design}" RC 4 TIMEOUT 0.5
  ARGS --dh "${_baselines}/8dof.csv" --quiet --out-dir "${_baselines}/8dof.csv/out"
  STDOUT "^$" STDERR "^ftk_design: --out-dir: [^\n]*8dof\\.csv/out: error: cannot write there: [^\n]*8dof\\.csv is not a directory\n$")
ftk_cli_test(design.out_is_directory EXE "${_design}" RC 4 TIMEOUT 0.5
  ARGS --dh "${_baselines}/8dof.csv" --quiet --out "${_baselines}"
  STDOUT "^$" STDERR "^ftk_design: --out: [^\n]*baselines: error: is a directory, not a file\n$")
ftk_cli_test(analyze.trace_parent_missing RC 4 TIMEOUT 0.5
  ARGS --dh "${_baselines}/8dof.csv" --trace no/such/trace.csv
  STDOUT "^$" STDERR "^ftk_analyze: --trace: no/such/trace\\.csv: error: cannot write there: the directory no/such does not exist\n$")

# ---- --history: every evaluation of every restart (docs/theory.md §3.7, "History") ----------------
# Two restarts of 5 evaluations each: 5 rows per design, numbered 1..5 in order. The first
# evaluation of restart 1 is the baseline from its table configuration, which reaches a
# singularity, so its value and best are figures; restart 2 may start where no singularity is
# reached (empty cells), but ends with a best (the row's size is a figure). The python tests
# check the values (best non-decreasing, the running best of the values offered).
set(_num "[0-9][-+.e0-9]*")
set(_cell "[-+.e0-9]*")  # a number or empty (CMake regexes take few groups)
ftk_cli_test(design.history EXE "${_design}"
  ARGS --dh "${_baselines}/4dof.csv" --restarts 2 --max-evaluations 5 --quiet --history h.csv
  VALUES design=1 evaluations=5 FILE h.csv
  FILE_MATCHES "^design,evaluation,size_rad,best_size_rad\n1,1,${_num},${_num}\n1,2,${_cell},${_num}\n1,3,${_cell},${_num}\n1,4,${_cell},${_num}\n1,5,${_cell},${_num}\n2,1,${_cell},${_cell}\n2,2,${_cell},${_cell}\n2,3,${_cell},${_cell}\n2,4,${_cell},${_cell}\n2,5,${_cell},${_num}\n$")
# Recording the history changes no design: the rows are those of the same run without it.
ftk_cli_test(design.history_same_designs EXE "${_design}"
  ARGS --dh "${_baselines}/4dof.csv" --restarts 2 --max-evaluations 30 --quiet --history h.csv
  SAME_AS --dh "${_baselines}/4dof.csv" --restarts 2 --max-evaluations 30 --quiet
  IGNORE time_s)
ftk_cli_test(design.history_is_out EXE "${_design}" RC 2
  ARGS --dh "${_baselines}/4dof.csv" --out d.csv --history ./d.csv
  STDOUT "^$" STDERR "^ftk_design: --history: \\./d\\.csv is also --out d\\.csv; name two files\n")
ftk_cli_test(design.history_is_input EXE "${_design}" RC 2 ARGS --dh arm.csv --history ./arm.csv
  COPY "${_baselines}/4dof.csv=${_cli_work}/design.history_is_input/arm.csv" UNCHANGED arm.csv
  STDOUT "^$" STDERR "^ftk_design: --history: \\./arm\\.csv is the robot file")
# Checked before the work, as --out is: exit 4 within the TIMEOUT.
ftk_cli_test(design.history_parent_missing EXE "${_design}" RC 4 TIMEOUT 0.5
  ARGS --dh "${_baselines}/8dof.csv" --quiet --history no/such/h.csv
  STDOUT "^$" STDERR "^ftk_design: --history: no/such/h\\.csv: error: cannot write there: the directory no/such does not exist\n$")

# ---- interrupts: SIGINT or SIGTERM stops a run (exit 5, the designs so far written whole, the
# ones under way with status interrupted and their size so far), a second SIGINT exits at once
# (130, nothing written). The 8-joint baseline with 4 restarts of the coordinate ascent runs for
# minutes (its default, Nelder-Mead, takes a second); the bounds are generous (the machine may be
# loaded) but far below that.
set(_signal "${CMAKE_CURRENT_LIST_DIR}/run_signal.sh")
# Each run must end within 1 s of the (last) signal: every measure checks the stop flag at each
# step (ftk/stop_flag.hpp), so not even an evaluation under way delays the exit.
set(_interrupted_row "^[0-9]+,[0-9]+,coordinate,interrupted,[0-9]")
foreach(_case "int;5;INT;${_interrupted_row}" "term;5;TERM;${_interrupted_row}"
              "int_twice;130;INT,TERM;-")
  list(GET _case 0 _name)
  list(GET _case 1 _rc)
  list(GET _case 2 _signals)
  list(GET _case 3 _pattern)
  add_test(NAME cli.design.signal_${_name}
    COMMAND sh "${_signal}" ${_rc} ${_signals} 2 1 "${_cli_work}/design.signal_${_name}"
      designs.csv "${_pattern}" $<TARGET_FILE:ftk_design> --dh "${_baselines}/8dof.csv"
      --backend coordinate --restarts 4 --threads 2 --quiet --out designs.csv)
  set_tests_properties(cli.design.signal_${_name} PROPERTIES TIMEOUT 120)
endforeach()
# --measure union for r = 2: the objective is the size itself, so a run interrupted before its
# final measure keeps the locked-joint figure (size_locked_rad, the 11th column, not empty); with
# the default eq. 7 objective (a --measure that were ignored) it would be empty (README). The
# signal comes 8 s after the start, when the baseline's own measure (about 2 s) is done; the
# coordinate ascent, since Nelder-Mead (the default here with NLopt) may be done by then.
add_test(NAME cli.design.signal_measure_union
  COMMAND sh "${_signal}" 5 INT 8 1 "${_cli_work}/design.signal_measure_union" designs.csv
    "^1,1,coordinate,interrupted,([^,]*,){6}[0-9]" $<TARGET_FILE:ftk_design>
    --dh "${_baselines}/8dof.csv" --measure union --backend coordinate --quiet --out designs.csv)
set_tests_properties(cli.design.signal_measure_union PROPERTIES TIMEOUT 120)
# --find-max stops between its starts and prints the largest location found so far: a row of
# the 8-joint arm with a size.
add_test(NAME cli.analyze.signal_find_max
  COMMAND sh "${_signal}" 5 INT 2 1 "${_cli_work}/analyze.signal_find_max" stdout.txt
    "^8,pose,([^,]*,){13}([1-9]|0\\.)" $<TARGET_FILE:ftk_analyze> --dh "${_baselines}/8dof.csv"
    --find-max --find-max-starts 1000000)
set_tests_properties(cli.analyze.signal_find_max PROPERTIES TIMEOUT 120)
# A measure cut short has no figures: the PA-10's measure with a million IK starts looking for
# further manifolds takes minutes, the signal comes after 2 s; its row keeps the pose and σ (13
# cells after dof and task) and leaves size, fraction, conditioning and the seven ranges empty,
# never a 0 it did not compute.
add_test(NAME cli.analyze.signal_during_measure
  COMMAND sh "${_signal}" 5 INT 2 1 "${_cli_work}/analyze.signal_during_measure" stdout.txt
    "^7,pose,([^,]*,){13},[^,]*,off,,[0-9]+,[0-9]+,,,,,,,,,,[-0-9]" $<TARGET_FILE:ftk_analyze>
    --dh "${_baselines}/pa10.csv" --ik-starts 1000000)
set_tests_properties(cli.analyze.signal_during_measure PROPERTIES TIMEOUT 120)

# ---- URDF input: --urdf, --base, --tip, --to-dh (ftk::urdf) ------------------------------------
# Expected poses and singular values: tests/apps/urdf_reference.py, which composes the URDF's own
# <origin>s and <axis>es in 50-digit arithmetic (no DH conversion, no ftk code); ±1e-12.
if(FTK_HAVE_URDF)
  set(_iiwa "${PROJECT_SOURCE_DIR}/data/robots/kuka_iiwa7.urdf")
  set(_urdf_data "${CMAKE_CURRENT_SOURCE_DIR}/data/urdf")
  # The KUKA iiwa from 'world' to the default tip 'tcp': fixed joints at both ends, a gripper
  # mounted turned by -22.5 deg with its tool centre point, prismatic fingers beside the tcp.
  set(_iiwa_q "20,-35,50,-70,30,45,-15")
  set(_iiwa_values dof=7 task=pose
    "x_m~-0.1795748926475778:-0.1795748926455778" "y_m~0.4599651188913389:0.4599651188933389"
    "z_m~0.8938973285348041:0.8938973285368041" "qw~0.6208058224799003:0.6208058224819003"
    "qx~-0.6605887724665486:-0.6605887724645486" "qy~0.3418032974632161:0.3418032974652161"
    "qz~0.2477763312109648:0.2477763312129648" "sigma_1~1.823748744792695:1.823748744794695"
    "sigma_2~1.656937832294462:1.656937832296462" "sigma_3~1.405137123775059:1.405137123777059"
    "sigma_4~0.3925909871927892:0.3925909871947892" "sigma_5~0.2891398211251103:0.2891398211271103"
    "sigma_6~0.1435809255050438:0.1435809255070438")
  ftk_cli_test(analyze.urdf_iiwa ARGS --urdf "${_iiwa}" --q ${_iiwa_q} --kinematics-only
    HEADER "${_pose_header}" VALUES ${_iiwa_values})
  # --to-dh: KUKA's published DH parameters (the URDF's header comment), the gripper's 0.1034 m
  # and -22.5 deg folded into the last row, the limits in degrees. Saved for the tests below.
  set(_iiwa_csv "${_cli_work}/analyze.urdf_to_dh/iiwa.csv")
  ftk_cli_test(analyze.urdf_to_dh ARGS --urdf "${_iiwa}" --to-dh SAVE iiwa.csv SETUP iiwa_csv
    STDOUT "^# ftk_analyze [^\n]* the chain from link 'world' to link 'tcp' of [^\n]*kuka_iiwa7\\.urdf \\(robot 'kuka_iiwa7'\\)\nalpha_deg,a_m,d_m,theta_deg,offset_deg,min_deg,max_deg\n-90,0,0\\.34,0,0,-170,170\n90,0,0,0,0,-120,120\n90,0,0\\.4,0,0,-170,170\n-90,0,0,0,0,-120,120\n-90,0,0\\.4,0,0,-170,170\n90,0,0,0,0,-120,120\n0,0,0\\.2294,0,-22\\.5,-175,175\n$")
  # The printed table, read back by --dh: the same pose and singular values...
  ftk_cli_test(analyze.urdf_to_dh_reads_back FIXTURE iiwa_csv
    ARGS --dh "${_iiwa_csv}" --q ${_iiwa_q} --kinematics-only
    HEADER "${_pose_header}" VALUES ${_iiwa_values})
  # ...the same full measure, digit for digit...
  ftk_cli_test(analyze.urdf_measure_same_as_dh FIXTURE iiwa_csv
    ARGS --urdf "${_iiwa}" --q ${_iiwa_q} VALUES "size_rad>0" "manifolds>0"
    SAME_AS --dh "${_iiwa_csv}" --q ${_iiwa_q})
  # --limits takes the URDF's limits: the optimum is their widths, 2·(3·170 + 3·120 + 175)° =
  # 2090°, and each range stays within its joint's width (joint 4, the elbow of this S-R-S arm,
  # is fixed on a self-motion manifold).
  ftk_cli_test(analyze.urdf_limits ARGS --urdf "${_iiwa}" --q ${_iiwa_q} --limits
    VALUES limits=on "optimal_size_rad~36.4773813:36.4773814" "range_1_rad<5.9342" "range_2_rad<4.1888"
           "range_4_rad~0:1e-6" "range_7_rad<6.1087" "size_rad>0")
  # ...and ftk_design takes it as it takes the URDF.
  # (ftk_design applies a URDF's limits by default, a table's with --limits.)
  ftk_cli_test(design.urdf_to_dh_baseline EXE "${_design}" FIXTURE iiwa_csv
    ARGS --dh "${_iiwa_csv}" --limits --max-evaluations 3 --quiet
    SAME_AS --urdf "${_iiwa}" --max-evaluations 3 --quiet IGNORE time_s)
  ftk_cli_test(design.urdf_no_limits_as_dh EXE "${_design}" FIXTURE iiwa_csv
    ARGS --dh "${_iiwa_csv}" --max-evaluations 3 --quiet VALUES limits=off
    SAME_AS --urdf "${_iiwa}" --no-limits --max-evaluations 3 --quiet IGNORE time_s)

  # URDF defaults (issue 11). The chain taken is said on stderr; ftk_analyze measures without
  # limits unless --limits, ftk_design applies the URDF's unless --no-limits.
  set(_panda "${_urdf_data}/panda_like.urdf")
  set(_chain_panda "chain 'panda_link0' -> 'panda_hand' of robot 'panda_like' \\([^\n]*panda_like\\.urdf\\), 7 joints\n")
  ftk_cli_test(analyze.urdf_chain_echoed ARGS --urdf "${_iiwa}" --q ${_iiwa_q}
    VALUES limits=off "optimal_size_rad~43.9822:43.9823"
    STDERR "^ftk_analyze: chain 'world' -> 'tcp' of robot 'kuka_iiwa7' \\([^\n]*kuka_iiwa7\\.urdf\\), 7 joints\n")
  # The Panda-like arm designed inside its limits by default: limits on in the row and in the
  # written table, and the configuration measured inside every joint's limits (the file's
  # <limit> values in degrees; joint 4: -3.0718..-0.0698 rad).
  ftk_cli_test(design.urdf_limits_by_default EXE "${_design}"
    ARGS --urdf "${_panda}" --max-evaluations 4 --out-dir out
    STDERR "^ftk_design: ${_chain_panda}ftk_design: limits on \\(from the URDF"
    VALUES limits=on "theta_1_deg~-166.0030619:166.0030619" "theta_2_deg~-101.0010001:101.0010001"
      "theta_3_deg~-166.0030619:166.0030619" "theta_4_deg~-176.0011755:-3.9992454"
      "theta_5_deg~-166.0030619:166.0030619" "theta_6_deg~-1.0026761:215.0024126"
      "theta_7_deg~-166.0030619:166.0030619"
    FILE out/design_1.csv FILE_MATCHES "min_deg,max_deg\n[^\n]*\n[^\n]*\n[^\n]*\n[^\n]*,-176\\.00[0-9]*,-3\\.99[0-9]*\n")
  ftk_cli_test(design.urdf_no_limits EXE "${_design}"
    ARGS --urdf "${_panda}" --no-limits --max-evaluations 1
    STDERR "^ftk_design: ${_chain_panda}ftk_design: limits off \\(--no-limits\\)\n" VALUES limits=off)
  ftk_cli_test(design.urdf_limits_and_no_limits EXE "${_design}" RC 2
    ARGS --urdf "${_panda}" --limits --no-limits
    STDOUT "^$" STDERR "^ftk_design: --(no-)?limits excludes --(no-)?limits")
  ftk_cli_test(analyze.convention_with_urdf RC 2 ARGS --urdf "${_panda}" --convention modified
    STDOUT "^$" STDERR "^ftk_analyze: --(urdf|convention) excludes --(urdf|convention)")
  # A gripper's jaw is never the default tip: the Z1-like arm's one end lies behind the revolute
  # jointGripper. Named, the arm's end before the gripper is a 6-joint chain, stretched out along
  # x at q = 0: x = -0.35 + 0.218 + 0.07 + 0.0492 + 0.051, z = 0.0585 + 0.045 + 0.057.
  set(_z1 "${_urdf_data}/z1_like.urdf")
  ftk_cli_test(analyze.urdf_error_gripper_tip RC 3 ARGS --urdf "${_z1}" STDOUT "^$" STDERR
    "^ftk_analyze: [^\n]*/z1_like\\.urdf: error: the default tip 'gripperMover' is a gripper's: joint 'jointGripper' is named like a finger, jaw, gripper or claw, [^\n]*candidate ends: 'gripperStator' \\(6 joints, where the arm ends before the gripper\\), 'gripperMover' \\(7 joints, through the gripper joint 'jointGripper'\\); name the tip link with --tip\n$")
  ftk_cli_test(design.urdf_error_gripper_tip EXE "${_design}" RC 3 ARGS --urdf "${_z1}"
    STDOUT "^$" STDERR "^ftk_design: [^\n]*/z1_like\\.urdf: error: the default tip 'gripperMover' is a gripper's")
  ftk_cli_test(analyze.urdf_gripper_tip_named ARGS --urdf "${_z1}" --tip gripperStator
    --kinematics-only --quiet VALUES dof=6 "x_m~0.0381999999:0.0382000001" "y_m~-1e-12:1e-12"
    "z_m~0.1604999999:0.1605000001"
    STDERR "^ftk_analyze: chain 'link00' -> 'gripperStator' of robot 'z1_like' [^\n]*, 6 joints\n$")
  # A chain with a rotated mount (# base:), skew, parallel and intersecting axes and a turned
  # tool frame (# tool:): both paths within 1e-12 of the URDF's own kinematics.
  set(_awkward_q "10,20,30,40,50,60,70")
  set(_awkward_values dof=7
    "x_m~0.7770595356019093:0.7770595356039093" "y_m~-0.04060458888222637:-0.04060458888022637"
    "z_m~1.252281411150703:1.252281411152703" "qw~0.714682644095843:0.714682644097843"
    "qx~-0.007336178100685031:-0.007336178098685031" "qy~0.289062412402054:0.289062412404054"
    "qz~-0.6368813236817637:-0.6368813236797637" "sigma_1~2.20755334568061:2.20755334568261"
    "sigma_2~1.517964802521703:1.517964802523703" "sigma_3~1.165850634796913:1.165850634798913"
    "sigma_4~0.3352953025676733:0.3352953025696733" "sigma_5~0.09422663122017896:0.09422663122217896"
    "sigma_6~0.001143369365377051:0.001143369367377051")
  ftk_cli_test(analyze.urdf_awkward ARGS --urdf "${_urdf_data}/awkward.urdf" --q ${_awkward_q}
    --kinematics-only VALUES ${_awkward_values})
  ftk_cli_test(analyze.urdf_awkward_to_dh ARGS --urdf "${_urdf_data}/awkward.urdf" --to-dh
    SAVE awkward.csv SETUP awkward_csv STDOUT "\n# base: [^\n]+\n# tool: [^\n]+\nalpha_deg,")
  ftk_cli_test(analyze.urdf_awkward_reads_back FIXTURE awkward_csv
    ARGS --dh "${_cli_work}/analyze.urdf_awkward_to_dh/awkward.csv" --q ${_awkward_q}
    --kinematics-only VALUES ${_awkward_values})
  # --to-dh writes --q into theta_deg and --task into '# task:'; with --dh it echoes the table.
  ftk_cli_test(analyze.urdf_to_dh_q_task ARGS --urdf "${_iiwa}" --base iiwa_link_0
    --tip iiwa_link_ee --to-dh --q 1,2,3,4,5,6,7 --task position
    STDOUT "\n# task: position\nalpha_deg,a_m,d_m,theta_deg,min_deg,max_deg\n-90,0,0\\.34,1,-170,170\n.*\n0,0,0\\.126,7,-175,175\n$")
  ftk_cli_test(analyze.dh_to_dh ARGS --dh "${_baselines}/pa10.csv" --to-dh
    STDOUT "\n# task: pose\nalpha_deg,a_m,d_m,theta_deg\n-90,0,0,0\n90,0,0,0\n-90,0,0\\.45,90\n90,0,0,154\\.16\n-90,0,0\\.5,90\n90,0,0,0\n0,0,0\\.45,0\n$")
  # An explicit tip resolves a branch; shipped robots are found by name from anywhere.
  ftk_cli_test(analyze.urdf_branch_tip ARGS --urdf "${_urdf_data}/branch.urdf" --tip right_hand
    --kinematics-only VALUES dof=2 "x_m~0.299999999999:0.300000000001" "y_m~-0.200000000001:-0.199999999999")
  ftk_cli_test(analyze.robot_lookup_source ARGS --urdf robots/kuka_iiwa7.urdf --q ${_iiwa_q}
    --kinematics-only VALUES ${_iiwa_values})
  ftk_cli_test(analyze.robot_lookup_bare_name ARGS --urdf kuka_iiwa7.urdf --kinematics-only
    VALUES dof=7 "z_m~1.369399999999:1.369400000001")

  # Every malformed or unsupported file: exit code 3, the file (and line:column where there is
  # one) in the message, nothing on stdout.
  function(ftk_urdf_error name file pattern)
    ftk_cli_test(analyze.urdf_error_${name} RC 3 ARGS --urdf "${file}" ${ARGN} STDOUT "^$"
      STDERR "^ftk_analyze: ${pattern}")
  endfunction()
  ftk_urdf_error(missing no/such/arm.urdf "no/such/arm\\.urdf: error: no such file \\(nor ")
  ftk_urdf_error(directory "${_urdf_data}" "[^\n]*/urdf: error: is a directory, not a URDF file\n$")
  ftk_urdf_error(not_xml "${_urdf_data}/not_xml.urdf"
    "[^\n]*/not_xml\\.urdf:1:1: error: not an XML document \\(expected '<', found '#'\\)\n$")
  ftk_urdf_error(malformed "${_urdf_data}/malformed.urdf" "[^\n]*/malformed\\.urdf:4:3: error: malformed XML")
  ftk_urdf_error(no_robot "${_urdf_data}/no_robot.urdf"
    "[^\n]*/no_robot\\.urdf:2:1: error: the document element is <sdf>, expected <robot>\n$")
  ftk_urdf_error(branch "${_urdf_data}/branch.urdf"
    "[^\n]*/branch\\.urdf: error: the tip link is ambiguous: [^\n]*'left_hand' \\(2 joints\\), 'right_hand' \\(2 joints\\); name the tip link with --tip\n$")
  ftk_urdf_error(cycle "${_urdf_data}/cycle.urdf"
    "[^\n]*/cycle\\.urdf:13:3: error: link 'l1' is the child of joint 'j1' and of joint 'back'")
  ftk_urdf_error(prismatic "${_urdf_data}/prismatic.urdf"
    "[^\n]*/prismatic\\.urdf:11:3: error: joint 'slide' is prismatic and the chain below link 'base' continues through it")
  ftk_urdf_error(prismatic_in_chain "${_urdf_data}/prismatic.urdf" "[^\n]*/prismatic\\.urdf:11:3: error: joint 'slide' is prismatic; "
    --tip l2 --to-dh)
  ftk_urdf_error(zero_axis "${_urdf_data}/zero_axis.urdf"
    "[^\n]*/zero_axis\\.urdf:12:5: error: joint 'j2' has a zero or non-finite <axis>")
  ftk_urdf_error(unknown_base "${_iiwa}"
    "[^\n]*/kuka_iiwa7\\.urdf: error: no link named 'hand' for the base \\(links: [^\n]*'iiwa_link_0'"
    --base hand --to-dh)
  ftk_urdf_error(unknown_tip "${_iiwa}"
    "[^\n]*/kuka_iiwa7\\.urdf: error: no link named 'hand' for the tip \\(links: [^\n]*'tcp'" --tip hand)
  ftk_urdf_error(tip_above_base "${_iiwa}"
    "[^\n]*/kuka_iiwa7\\.urdf: error: the tip link 'world' is above the base link 'tcp'"
    --base tcp --tip world)
  # Usage errors: exit code 2.
  ftk_cli_test(analyze.urdf_and_dh RC 2 ARGS --urdf "${_iiwa}" --dh "${_baselines}/pa10.csv"
    STDOUT "^$" STDERR "^ftk_analyze: --dh excludes --urdf")
  ftk_cli_test(analyze.base_needs_urdf RC 2 ARGS --dh "${_baselines}/pa10.csv" --base world
    STDOUT "^$" STDERR "^ftk_analyze: --base requires --urdf")
  ftk_cli_test(analyze.to_dh_excludes_measure RC 2 ARGS --urdf "${_iiwa}" --to-dh --trace t.csv
    STDOUT "^$" STDERR "^ftk_analyze: --to-dh excludes --trace")
  ftk_cli_test(analyze.urdf_q_count RC 2 ARGS --urdf "${_iiwa}" --q 0,0,0
    STDERR "^ftk_analyze: --q has 3 angles, but [^ ]*kuka_iiwa7\\.urdf has 7 joints\n")

  # ftk_design: the same errors through --urdf; --out-dir writes a URDF that parses again.
  ftk_cli_test(design.urdf_error_branch EXE "${_design}" RC 3 ARGS --urdf "${_urdf_data}/branch.urdf"
    STDOUT "^$" STDERR "^ftk_design: [^\n]*/branch\\.urdf: error: the tip link is ambiguous")
  ftk_cli_test(design.urdf_error_missing EXE "${_design}" RC 3 ARGS --urdf no/such/arm.urdf
    STDOUT "^$" STDERR "^ftk_design: no/such/arm\\.urdf: error: no such file")
  set(_design_urdf "${_cli_work}/design.urdf_out_dir/out/design_1.urdf")
  ftk_cli_test(design.urdf_out_dir EXE "${_design}" SETUP design_urdf
    ARGS --urdf "${_iiwa}" --max-evaluations 3 --quiet --out-dir out
    VALUES design=1 status=budget FILE out/design_1.urdf FILE_MATCHES "<robot name=\"design_1\">")
  ftk_cli_test(analyze.urdf_design_parses FIXTURE design_urdf
    ARGS --urdf "${_design_urdf}" --kinematics-only HEADER "${_pose_header}" VALUES dof=7)
  find_program(FTK_CHECK_URDF check_urdf)
  if(FTK_CHECK_URDF)
    ftk_cli_test(design.urdf_check_urdf EXE "${FTK_CHECK_URDF}" FIXTURE design_urdf
      ARGS "${_design_urdf}" STDOUT "robot name is: design_1\n-+ Successfully Parsed XML")
  endif()

  if(FTK_INSTALL)
    # data/robots is installed beside the baselines: the file itself, and the relative lookup
    # from an installed tool (a probe that exists only in the install, as for the baselines).
    set(_installed_robots "${FTK_TEST_PREFIX}/${CMAKE_INSTALL_DATADIR}/ftk/robots")
    ftk_cli_test(analyze.installed_iiwa EXE "${_installed_exe}" FIXTURE ftk_installed
      ARGS --urdf "${_installed_robots}/kuka_iiwa7.urdf" --q ${_iiwa_q} --kinematics-only
      VALUES ${_iiwa_values})
    ftk_cli_test(analyze.robot_lookup_installed EXE "${_installed_exe}" FIXTURE ftk_installed
      ARGS --urdf robots/installed_probe.urdf --q ${_iiwa_q} --kinematics-only
      COPY "${_iiwa}=${_installed_robots}/installed_probe.urdf"
      REMOVE "${_installed_robots}/installed_probe.urdf" VALUES ${_iiwa_values})
  endif()
else()
  ftk_cli_test(analyze.urdf_not_built RC 2 ARGS --urdf robot.urdf STDOUT "^$"
    STDERR "^ftk_analyze: --urdf: this ftk_analyze was built without URDF support")
  ftk_cli_test(design.urdf_not_built EXE "${_design}" RC 2 ARGS --urdf robot.urdf STDOUT "^$"
    STDERR "^ftk_design: --urdf: this ftk_design was built without URDF support")
endif()

# ---- the summary and the progress lines on stderr (--quiet: neither) ---------------------------
# The 4-joint baseline at its table configuration: the configuration as the table gives it in
# degrees, then one line per joint with the ranges of docs/theory.md §4 (2π, 2.34, 2.22, 3.82 rad
# = 360, 134.1, 127.2, 218.9 deg, ±0.05 rad as analyze.full_4dof), the size 14.67 of 4·2π, and
# joints 2-4 named as the ones short of their full circle.
set(_joint_full "\\[####################\\]  360\\.0 of 360\\.0 deg  100\\.0 %")
ftk_cli_test(analyze.summary_4dof ARGS --dh "${_baselines}/4dof.csv"
  VALUES "size_rad~14.62:14.72"
  STDERR "^ftk_analyze: [^\n]*/4dof\\.csv\n  4 joints, task position \\(m = 3, redundancy 1\\), standard DH\n  configuration \\[deg\\]: 0, 180, 180, 145 \\(the table's theta_deg column\\)\n  task Jacobian: rank 3 of 3, [^\n]*\n  size: 14\\.(6[2-9]|7[0-2]) of 25\\.13 rad \\(58\\.[0-9] %\\)\n    joint 1  ${_joint_full}\n    joint 2  \\[#*-*\\]  13[1-6]\\.[0-9] of 360\\.0 deg   3[678]\\.[0-9] %\n    joint 3  \\[#*-*\\]  1(2[4-9]|30)\\.[0-9] of 360\\.0 deg   3[4-6]\\.[0-9] %\n    joint 4  \\[#*-*\\]  2(1[6-9]|2[01])\\.[0-9] of 360\\.0 deg   6[01]\\.[0-9] %\n  fault tolerance limited by joints 2, 3 and 4 \\(below 99 % of the range\\)\n  local: best worst-case relative manipulability [0-9.]+ of the bound sqrt\\(r/n\\) = 0\\.5 \\([0-9.]+ %\\), joint [1-4] the worst there\n    reached at \\[deg\\]: [^\n]*\n    worst-case post-failure sigma_min there: [0-9.e-]+\n$")
# --quiet: the same row, nothing on stderr.
ftk_cli_test(analyze.quiet ARGS --dh "${_baselines}/4dof.csv" --quiet VALUES "size_rad~14.62:14.72"
  STDERR "^$")
ftk_cli_test(design.quiet EXE "${_design}" ARGS --dh "${_baselines}/4dof.csv" --quiet
  --max-evaluations 3 VALUES status=budget STDERR "^$")
# --q is named as the source; the summary's degrees are the row's theta columns.
ftk_cli_test(analyze.summary_q ARGS --dh "${_baselines}/4dof.csv" --q 10,-20.5,30,0 --kinematics-only
  STDERR "\n  configuration \\[deg\\]: 10, -20\\.5, 30, 0 \\(--q\\)\n")
# The 4-joint design: optimal, every joint at its full circle (docs/theory.md §3: the optimum
# 4·2π; the tolerance 1e-3 of 25.13 rad leaves at most 0.36 deg to any one joint), one restart.
set(_joint_optimal "\\[####################\\]  3(59\\.[6-9]|60\\.0) of 360\\.0 deg +(99\\.9|100\\.0) %")
ftk_cli_test(design.summary_4dof EXE "${_design}" ARGS --dh "${_baselines}/4dof.csv"
  VALUES status=optimal
  STDERR "^ftk_design: [^\n]*/4dof\\.csv\n  4 joints, task position \\(m = 3, redundancy 1\\), standard DH\n  restarts: 1 of 1 run, [1-9][0-9]* evaluations, 1 distinct design\n    optimal: +1 design\n  best design: design 1 \\(seed 1, optimal\\)\n  its singular configuration \\[deg\\]: [^\n]*\n  task Jacobian: rank 2 of 3, [^\n]*singular[^\n]*\n  size: 25\\.1[0-3] of 25\\.13 rad \\((99\\.9|100\\.0) %\\)\n    joint 1  ${_joint_optimal}\n    joint 2  ${_joint_optimal}\n    joint 3  ${_joint_optimal}\n    joint 4  ${_joint_optimal}\n  every joint covers at least 99 % of its range: fault tolerant at this location\n$")
if(FTK_HAVE_URDF)
  # A URDF without --q: the chain taken, and the URDF zero said to be the configuration. There
  # the iiwa stands stretched out: joints 1, 3, 5 and 7 on one vertical line through the tool,
  # joints 2, 4 and 6 parallel, so the task Jacobian has rank 1 + 2 = 3 (closed form), and the
  # zero lies inside the URDF's limits.
  ftk_cli_test(analyze.summary_urdf_zero ARGS --urdf "${_iiwa}" --kinematics-only
    STDERR "^ftk_analyze: chain 'world' -> 'tcp' [^\n]*\nftk_analyze: [^\n]*/kuka_iiwa7\\.urdf, robot 'kuka_iiwa7', chain world → tcp\n  7 joints, task pose \\(m = 6, redundancy 1\\), standard DH \\(converted from the URDF\\)\n  configuration \\[deg\\]: 0, 0, 0, 0, 0, 0, 0 \\(the URDF zero: every joint at 0; --q or --find-max measure elsewhere\\)\n  task Jacobian: rank 3 of 6, [^\n]*: exactly singular\n  joint limits: inside \\(not applied; --limits applies them\\)\n$")
endif()
# Progress on a stderr that is not a terminal: a line within 3 s of the start of a long design
# (the 8-joint baseline by the coordinate ascent, 5 s per restart), of a long --find-max and of a
# long measure (both interrupted once the line is seen).
set(_progress "${CMAKE_CURRENT_LIST_DIR}/run_progress.sh")
add_test(NAME cli.design.progress
  COMMAND sh "${_progress}" 3 0 300 "${_cli_work}/design.progress"
    "^ftk_design: 0 of 1 restarts done, [0-9]+ evaluations(, best [0-9.]+ of 50\\.27 rad)?, [0-9] s elapsed, at most about [0-9]+ s left$"
    $<TARGET_FILE:ftk_design> --dh "${_baselines}/8dof.csv" --backend coordinate --time-limit 5
    --out designs.csv)
set_tests_properties(cli.design.progress PROPERTIES TIMEOUT 400)
add_test(NAME cli.analyze.progress_find_max
  COMMAND sh "${_progress}" 3 5 60 "${_cli_work}/analyze.progress_find_max"
    "^ftk_analyze: --find-max: [0-9]+ of 1000000 starts"
    $<TARGET_FILE:ftk_analyze> --dh "${_baselines}/8dof.csv" --find-max --find-max-starts 1000000)
set_tests_properties(cli.analyze.progress_find_max PROPERTIES TIMEOUT 120)
add_test(NAME cli.analyze.progress_measure
  COMMAND sh "${_progress}" 3 5 60 "${_cli_work}/analyze.progress_measure"
    "^ftk_analyze: measuring, [0-9] s elapsed$"
    $<TARGET_FILE:ftk_analyze> --dh "${_baselines}/pa10.csv" --ik-starts 1000000)
set_tests_properties(cli.analyze.progress_measure PROPERTIES TIMEOUT 120)

# ---- ftk_map ------------------------------------------------------------------------------------
set(_map "$<TARGET_FILE:ftk_map>")
set(_apps_data "${CMAKE_CURRENT_SOURCE_DIR}/apps/data")
set(_map_keys "index,x_m,y_m,z_m,reachable,size_rad,optimal_size_rad,fraction,fault_tolerant,range_1_rad,range_2_rad,range_3_rad,range_4_rad,manifolds,complete,min_cond,theta_1_deg,theta_2_deg,theta_3_deg,theta_4_deg,limits,rel_manipulability,rel_manipulability_bound,post_failure_sigma_min")
ftk_cli_test(map.help EXE "${_map}" ARGS --help
  STDOUT "--dh FILE.*--tolerance.*--threads.*--grid GRID.*--locations FILE.*--around K.*--sample K.*Columns [^\n]*\n  index  +-  +[^\n]*\n.*\n  fault_tolerant  +-  +1 when size_rad >= [^\n]*\n.*Columns of --summary FILE[^\n]*\n.*\n  fault_tolerant_volume_m3  +m\\^3  .*Exit codes:.*2  usage error \\(bad option, no --dh or --urdf, not exactly one of --grid.*3  input error [^\n]*\n[^\n]*--locations.*5  interrupted")
ftk_cli_test(map.version EXE "${_map}" ARGS --version STDOUT "^ftk_map ${PROJECT_VERSION}\n$")

# A map of one location is ftk_analyze there, digit for digit: the tool location at the table
# configuration, from --around 1 --radius 0 (the centre itself) and from a CSV file holding
# ftk_analyze's x_m, y_m, z_m; the first IK start, the table's configuration, reaches it at once.
set(_map_one "${_cli_work}/map.one_location")
ftk_cli_test(map.analyze_4dof WORKDIR "${_map_one}" SETUP map_one_location
  ARGS --dh "${_baselines}/4dof.csv" --quiet SAVE analyze_4dof.csv)
ftk_cli_test(map.analyze_pa10 WORKDIR "${_map_one}" SETUP map_one_location
  ARGS --dh "${_baselines}/pa10.csv" --quiet SAVE analyze_pa10.csv)
set(_same_as_analyze "")
foreach(_c x_m y_m z_m size_rad optimal_size_rad fraction manifolds min_cond range_1_rad range_2_rad
    range_3_rad range_4_rad theta_1_deg theta_2_deg theta_3_deg theta_4_deg rel_manipulability
    rel_manipulability_bound post_failure_sigma_min)
  list(APPEND _same_as_analyze "${_c}=analyze_4dof.csv:${_c}")
endforeach()
ftk_cli_test(map.one_location_around EXE "${_map}" WORKDIR "${_map_one}" FIXTURE map_one_location
  ARGS --dh "${_baselines}/4dof.csv" --around 1 --radius 0 --quiet
  HEADER "${_map_keys}" VALUES index=0 reachable=1 fault_tolerant=0 complete=1 limits=off
  SAME_VALUES ${_same_as_analyze})
ftk_cli_test(map.one_location_file EXE "${_map}" WORKDIR "${_map_one}" FIXTURE map_one_location
  ARGS --dh "${_baselines}/4dof.csv" --locations "${_apps_data}/4dof_table_location.csv" --quiet
  HEADER "${_map_keys}" SAME_VALUES ${_same_as_analyze})
# The PA-10 at its table location: the source's 35.90 rad (docs/theory.md §4), as ftk_analyze.
set(_same_as_analyze "")
foreach(_c x_m qw qx qy qz size_rad manifolds min_cond range_1_rad range_4_rad range_6_rad
    theta_4_deg rel_manipulability post_failure_sigma_min)
  list(APPEND _same_as_analyze "${_c}=analyze_pa10.csv:${_c}")
endforeach()
ftk_cli_test(map.one_location_pa10 EXE "${_map}" WORKDIR "${_map_one}" FIXTURE map_one_location
  ARGS --dh "${_baselines}/pa10.csv" --around 1 --radius 0 --angle 0 --quiet
  HEADER "index,x_m,y_m,z_m,qw,qx,qy,qz,reachable,size_rad,optimal_size_rad,fraction,fault_tolerant,range_1_rad,range_2_rad,range_3_rad,range_4_rad,range_5_rad,range_6_rad,range_7_rad,manifolds,complete,min_cond,theta_1_deg,theta_2_deg,theta_3_deg,theta_4_deg,theta_5_deg,theta_6_deg,theta_7_deg,limits,rel_manipulability,rel_manipulability_bound,post_failure_sigma_min"
  VALUES "size_rad~35.85:35.95"
  SAME_VALUES ${_same_as_analyze})

# The rows do not depend on --threads (warm starts run in fixed chunks), nor on the format.
ftk_cli_test(map.threads EXE "${_map}"
  ARGS --dh "${_baselines}/4dof.csv" --around 40 --radius 0.05 --seed 3 --threads 1 --quiet
  SAME_AS --dh "${_baselines}/4dof.csv" --around 40 --radius 0.05 --seed 3 --threads 2 --quiet)
ftk_cli_test(map.seed_matters EXE "${_map}"
  ARGS --dh "${_baselines}/4dof.csv" --around 3 --radius 0.05 --seed 3 --quiet
  DIFFERENT_FROM --dh "${_baselines}/4dof.csv" --around 3 --radius 0.05 --seed 4 --quiet)
# --sample: tool locations of random configurations, reachable by construction.
ftk_cli_test(map.sample EXE "${_map}" ARGS --dh "${_baselines}/4dof.csv" --sample 3 --quiet
  HEADER "${_map_keys}" VALUES index=0 reachable=1 "size_rad>0" "fraction~0:1")

# An unreachable location is a row with reachable = 0 and empty figures, not an error; the
# summary counts it out of the reachable ones.
ftk_cli_test(map.unreachable EXE "${_map}"
  ARGS --dh "${_baselines}/4dof.csv" --locations "${_apps_data}/far_locations.csv" --summary summary.csv
  HEADER "${_map_keys}" VALUES index=0 reachable=0 "size_rad=" "fraction=" fault_tolerant=0
    "range_1_rad=" "manifolds=" "complete=" "min_cond=" "theta_1_deg=" "optimal_size_rad~25.1327:25.1328"
  FILE summary.csv FILE_MATCHES "^locations,measured,reachable,reachability,fault_tolerant,fault_tolerant_fraction,joint_1_fraction,joint_2_fraction,joint_3_fraction,joint_4_fraction,mean_fraction,worst_index,worst_fraction,tolerance,rel_manipulability_mean,rel_manipulability_min,rel_manipulability_min_index,rel_manipulability_bound\n2,2,1,0\\.5,0,0,1,0,0,0,0\\.58[0-9]*,1,0\\.58[0-9]*,0\\.01,0\\.[0-9]+,0\\.[0-9]+,1,0\\.5\n$"
  STDERR "\n  region: [^\n]*far_locations\\.csv \\(2 locations\\)\n  measured: 2 of 2 locations\n  reachable: 1 \\(50\\.0 %\\)\n  fault tolerant \\(size >= 99 % of 25\\.13 rad\\): 0 of the reachable \\(0\\.0 %\\)\n    joint 1  \\[####################\\]  100\\.0 % of the reachable locations\n")

# A planar 3-link arm over a 3 x 3 grid of ±0.2 m (tests/apps/data/planar3.csv): joint 1 is
# fault tolerant exactly where |p| <= l2 + l3 - l1 = 0.3 m (the circle its elbow runs on stays
# within the reach l2 + l3 of the location and outside |l2 - l3|), so at all 9 points; joints 2
# and 3 nowhere (each would need |p| >= 1.5 m and <= 0.3 m at once), nor the whole arm: area 0.
# Locally: the centre (location 4) lies on joint 1's axis, where the manifold is joint 1 turning
# alone (null vector e_1), so ρ_2 = ρ_3 = 0 and the region's smallest rel_manipulability is
# there (≈ 0); the bound is √(1/3).
ftk_cli_test(map.planar_grid EXE "${_map}"
  ARGS --dh "${_apps_data}/planar3.csv" --grid=-0.2:0.2:3,-0.2:0.2:3 --quiet --out rows.csv
    --summary summary.csv
  STDOUT "^$" FILE summary.csv
  FILE_MATCHES "^locations,[^\n]*,tolerance,fault_tolerant_area_m2,rel_manipulability_mean,rel_manipulability_min,rel_manipulability_min_index,rel_manipulability_bound\n9,9,9,1,0,0,1,0,0,0\\.[0-9]+,[0-8],0\\.[0-9]+,0\\.01,0,0\\.[0-9]+,[0-9.e-]+,4,0\\.57735026918962[0-9]*\n$")
ftk_cli_test(map.planar_grid_rows EXE "${_map}"
  ARGS --dh "${_apps_data}/planar3.csv" --grid=-0.2:0.2:3,-0.2:0.2:3 --quiet --format json
  STDOUT "^\\[\n {\"index\": 0, \"x_m\": -0\\.2, \"y_m\": -0\\.2, \"z_m\": 0, \"reachable\": 1, [^\n]*\"range_1_rad\": 6\\.283185307179586, ")

if(FTK_PYTHON3)
  # An unreachable row's empty figures are null (the checker wants every empty cell null); the
  # table agrees with the CSV, and the README's column tables with --help.
  ftk_cli_test(map.format_json EXE "${FTK_PYTHON3}"
    ARGS "${_check_format}" --array --keys "${_map_keys}" json "${_map}"
      --dh "${_baselines}/4dof.csv" --locations "${_apps_data}/far_locations.csv" --quiet
    STDOUT "^json: 2 row\\(s\\) of 24 columns agree with the CSV\n$")
  ftk_cli_test(map.format_table EXE "${FTK_PYTHON3}"
    ARGS "${_check_format}" table "${_map}" --dh "${_baselines}/4dof.csv"
      --locations "${_apps_data}/far_locations.csv" --quiet
    STDOUT "^table: 2 row\\(s\\) of 24 columns agree with the CSV\n$")
  ftk_cli_test(map.help_columns_in_readme EXE "${FTK_PYTHON3}"
    ARGS "${_check_format}" readme "${PROJECT_SOURCE_DIR}/README.md" "${_map}")
endif()

# --out is written atomically: nothing where it cannot be written (checked before the work), and
# never over an input.
ftk_cli_test(map.out EXE "${_map}" ARGS --dh "${_baselines}/4dof.csv" --around 2 --radius 0.01
  --quiet --out rows.csv STDOUT "^$" FILE rows.csv FILE_MATCHES "^# ftk_map [^\n]*\n(# [^\n]*\n)+${_map_keys}\n0,[^\n]*\n1,[^\n]*\n$")
ftk_cli_test(map.out_unwritable EXE "${_map}" RC 4 TIMEOUT 0.5
  ARGS --dh "${_baselines}/4dof.csv" --sample 1000000 --out no/such/rows.csv
  STDOUT "^$" STDERR "^ftk_map: --out: no/such/rows\\.csv: error: cannot write there")
ftk_cli_test(map.summary_unwritable EXE "${_map}" RC 4 TIMEOUT 0.5
  ARGS --dh "${_baselines}/4dof.csv" --sample 1000000 --summary no/such/summary.csv
  STDOUT "^$" STDERR "^ftk_map: --summary: no/such/summary\\.csv: error: cannot write there")
ftk_cli_test(map.out_is_input EXE "${_map}" RC 2 COPY "${_apps_data}/far_locations.csv=${_cli_work}/map.out_is_input/far.csv"
  ARGS --dh "${_baselines}/4dof.csv" --locations far.csv --out ./far.csv UNCHANGED far.csv
  STDERR "^ftk_map: --out: \\./far\\.csv is the locations file far\\.csv")

# Usage errors (exit 2) and input errors (exit 3, file:line:column).
ftk_cli_test(map.summary_is_out EXE "${_map}" RC 2
  ARGS --dh "${_baselines}/4dof.csv" --sample 2 --out m.csv --summary ./m.csv
  STDOUT "^$" STDERR "^ftk_map: --summary: \\./m\\.csv is also --out m\\.csv; name two files\n")
ftk_cli_test(map.no_locations EXE "${_map}" RC 2 ARGS --dh "${_baselines}/4dof.csv"
  STDERR "^ftk_map: Exactly 1 option from \\[--grid,--locations,--around,--sample\\] is required\nRun with --help")
ftk_cli_test(map.two_sources EXE "${_map}" RC 2
  ARGS --dh "${_baselines}/4dof.csv" --sample 3 --around 3 --radius 0.1
  STDERR "^ftk_map: Exactly 1 option from [^\n]* is required and 2 were given\n")
ftk_cli_test(map.around_needs_radius EXE "${_map}" RC 2 ARGS --dh "${_baselines}/4dof.csv" --around 3
  STDERR "^ftk_map: --around requires --radius")
ftk_cli_test(map.bad_grid EXE "${_map}" RC 2 ARGS --dh "${_baselines}/4dof.csv" --grid 0:1:3,0:1
  STDOUT "^$" STDERR "^ftk_map: --grid: axis y '0:1' is not LO:HI:COUNT\n")
ftk_cli_test(map.bad_grid_count EXE "${_map}" RC 2
  ARGS --dh "${_baselines}/4dof.csv" --grid 0:1:3,0:1:3,0:1:2.5
  STDERR "^ftk_map: --grid: axis z: COUNT '2\\.5' is not a whole number from 1 to 1000000\n")
ftk_cli_test(map.grid_planar_axes EXE "${_map}" RC 2 ARGS --dh "${_baselines}/4dof.csv" --grid 0:1:3,0:1:3
  STDERR "^ftk_map: --grid: the position task needs three axes")
ftk_cli_test(map.bad_orientation EXE "${_map}" RC 2
  ARGS --dh "${_baselines}/pa10.csv" --grid 0:0:1,0:0:1,1:1:1 --orientation 10,x,0
  STDERR "^ftk_map: --orientation: angle 2 'x' is not a finite number of degrees\n")
ftk_cli_test(map.orientation_count EXE "${_map}" RC 2
  ARGS --dh "${_baselines}/pa10.csv" --grid 0:0:1,0:0:1,1:1:1 --orientation 10,0
  STDERR "^ftk_map: --orientation takes 3 angles ROLL,PITCH,YAW, got 2\n")
ftk_cli_test(map.bad_q EXE "${_map}" RC 2 ARGS --dh "${_baselines}/4dof.csv" --sample 1 --q 1,2
  STDERR "^ftk_map: --q has 2 angles, but [^\n]*4dof\\.csv has 4 joints\n")
ftk_cli_test(map.bad_locations EXE "${_map}" RC 3
  ARGS --dh "${_baselines}/4dof.csv" --locations "${_apps_data}/bad_locations.csv"
  STDOUT "^$" STDERR "^ftk_map: [^\n]*/bad_locations\\.csv:3:12: error: z 'abc' is not a number\n$")
ftk_cli_test(map.missing_locations EXE "${_map}" RC 3
  ARGS --dh "${_baselines}/4dof.csv" --locations no/such/region.csv
  STDERR "^ftk_map: no/such/region\\.csv: error: no such file\n$")
ftk_cli_test(map.bad_robot EXE "${_map}" RC 3 ARGS --dh "${CMAKE_CURRENT_SOURCE_DIR}/data/bad_row.csv" --sample 1
  STDERR "^ftk_map: [^\n]*/bad_row\\.csv:5:6: error: ")

# SIGINT stops a long map (8000 PA-10 locations, half a minute on two threads) within a second:
# exit 5, the rows of the locations measured so far written whole; a second signal exits at once.
foreach(_case "int;5;INT;^[0-9]+,[^,]+,[^,]+,[^,]+,[^,]+,[^,]+,[^,]+,[^,]+,1," "int_twice;130;INT,TERM;-")
  list(GET _case 0 _name)
  list(GET _case 1 _rc)
  list(GET _case 2 _signals)
  list(GET _case 3 _pattern)
  add_test(NAME cli.map.signal_${_name}
    COMMAND sh "${_signal}" ${_rc} ${_signals} 2 1 "${_cli_work}/map.signal_${_name}"
      rows.csv "${_pattern}" $<TARGET_FILE:ftk_map> --dh "${_baselines}/pa10.csv"
      --grid=-0.1:0.1:20,0.31:0.51:20,-0.5:-0.3:20 --threads 2 --quiet --out rows.csv)
  set_tests_properties(cli.map.signal_${_name} PROPERTIES TIMEOUT 120)
endforeach()
add_test(NAME cli.map.progress
  COMMAND sh "${_progress}" 3 5 60 "${_cli_work}/map.progress"
    "^ftk_map: [0-9]+ of 8000 locations(, best [0-9.]+ of 43\\.98 rad)?, [0-9] s elapsed"
    $<TARGET_FILE:ftk_map> --dh "${_baselines}/pa10.csv" --grid=-0.1:0.1:20,0.31:0.51:20,-0.5:-0.3:20
    --out rows.csv)
set_tests_properties(cli.map.progress PROPERTIES TIMEOUT 120)

# ---- ftk_design: designs for a region (docs/theory.md §6.1, "Designs for a region") ------------
# The 4-joint baseline's point design with its region's figures: the 32 seeded locations within
# 0.05 m of its singular location. ftk_map re-measures the written design to the same figures,
# digit for digit. A region-ft design from that point design then makes more of the ball fault
# tolerant (21 of 32 before, all 32 after, when this was written), ftk_map again re-measures it
# to the row's figures, and on 200 locations of the ball neither design saw (another seed) its
# fault-tolerant share is larger too (0.50 before, 0.96 after).
set(_region_work "${_cli_work}/design.region")
set(_ball --around 32 --radius 0.05)
ftk_cli_test(design.region_point EXE "${_design}" WORKDIR "${_region_work}" SETUP design_region_point
  ARGS --dh "${_baselines}/4dof.csv" --quiet ${_ball} --out point.csv --out-dir point
  FILE point.csv FILE_MATCHES
    ",limits,objective,objective_value,region_locations,region_reachable,region_fault_tolerant_fraction,region_mean_fraction\n1,1,coordinate,optimal,[^\n]*,off,point,[^,]+,32,32,[^,]+,[^,]+\n$")
ftk_cli_test(map.region_point EXE "${_map}" WORKDIR "${_region_work}"
  FIXTURE design_region_point SETUP map_region_point
  ARGS --dh point/design_1.csv ${_ball} --quiet --summary point_summary.csv --out point_rows.csv
  SAME_VALUES "point_summary.csv:fault_tolerant_fraction=point.csv:region_fault_tolerant_fraction"
    "point_summary.csv:mean_fraction=point.csv:region_mean_fraction")
ftk_cli_test(design.region_ft EXE "${_design}" WORKDIR "${_region_work}"
  FIXTURE map_region_point SETUP design_region_ft TIMEOUT 600
  ARGS --dh point/design_1.csv --quiet --objective region-ft ${_ball} --out region.csv
    --out-dir region
  SAME_VALUES "region.csv:region_fault_tolerant_fraction>point_summary.csv:fault_tolerant_fraction")
ftk_cli_test(map.region_ft EXE "${_map}" WORKDIR "${_region_work}" FIXTURE design_region_ft
  ARGS --dh region/design_1.csv ${_ball} --quiet --summary region_summary.csv --out region_rows.csv
  SAME_VALUES "region_summary.csv:fault_tolerant_fraction=region.csv:region_fault_tolerant_fraction"
    "region_summary.csv:mean_fraction=region.csv:region_mean_fraction"
    "region_summary.csv:fault_tolerant=region.csv:region_locations")
set(_unseen --around 200 --radius 0.05 --seed 7 --quiet)
ftk_cli_test(map.region_unseen_point EXE "${_map}" WORKDIR "${_region_work}"
  FIXTURE design_region_point SETUP map_region_unseen_point
  ARGS --dh point/design_1.csv ${_unseen} --summary unseen_point.csv --out unseen_point_rows.csv
  FILE unseen_point.csv)
ftk_cli_test(map.region_unseen_ft EXE "${_map}" WORKDIR "${_region_work}"
  FIXTURE "design_region_ft;map_region_unseen_point"
  ARGS --dh region/design_1.csv ${_unseen} --summary unseen_ft.csv --out unseen_ft_rows.csv
  SAME_VALUES "unseen_ft.csv:fault_tolerant_fraction>unseen_point.csv:fault_tolerant_fraction")
if(FTK_HAVE_NLOPT)
  # The NLopt backend maximizes a region objective too: Nelder–Mead on the mean fraction.
  ftk_cli_test(design.region_nlopt EXE "${_design}" WORKDIR "${_region_work}"
    FIXTURE map_region_point TIMEOUT 600
    ARGS --dh point/design_1.csv --quiet --backend nlopt:neldermead --objective region ${_ball}
      --max-evaluations 80
    VALUES objective=region
    SAME_VALUES "region_mean_fraction>point_summary.csv:mean_fraction")
endif()
# ---- ftk_design --failures 2: designs for two failures (docs/theory.md §6.3) -------------------
# The 4-joint baseline with the planar task (r = 2) designed for its two-failure size: the row
# has the objective and the pair columns at the end, the history names its value
# objective_value, and ftk_analyze --failures 2 re-measures the written design to the row's pair
# figures, digit for digit (the designer measures the final design from its DH CSV as written,
# as ftk_analyze does). tests/design/two_failure_design_test.cpp checks a planar arm's design
# against the closed form.
set(_pairs_work "${_cli_work}/design.failures2")
set(_pairs_design --dh "${_baselines}/4dof.csv" --task planar --failures 2 --search-pair-step 30
  --pair-step 15 --quiet)
ftk_cli_test(design.failures2_planar EXE "${_design}" WORKDIR "${_pairs_work}"
  SETUP design_failures2 TIMEOUT 600
  ARGS ${_pairs_design} --max-evaluations 30 --out rows.csv --out-dir out
  FILE rows.csv
  FILE_MATCHES ",limits,objective,objective_value,${_pair_columns}\n1,1,[^,]+,(optimal|budget|no-improvement),[^\n]*,off,two-failures,[0-9.e-]+,[0-9.e-]+,[0-9.e-]+,[0-9.e-]+,[0-9.e-]+,[0-9.e-]+,[0-9.e-]+,[0-9.e-]+,[0-9.e-]+,[1-4]-[1-4],15,complete\n$")
ftk_cli_test(analyze.failures2_design FIXTURE design_failures2 WORKDIR "${_pairs_work}"
  ARGS --dh out/design_1.csv --failures 2 --pair-step 15 --quiet
  SAME_VALUES "pair_mean=rows.csv:pair_mean" "pair_worst=rows.csv:pair_worst"
    "pair_worst_pair=rows.csv:pair_worst_pair" "pair_1_2=rows.csv:pair_1_2"
    "pair_3_4=rows.csv:pair_3_4" "size_rad=rows.csv:size_rad")
ftk_cli_test(design.failures2_history EXE "${_design}"
  ARGS ${_pairs_design} --max-evaluations 2 --history history.csv
  FILE history.csv
  FILE_MATCHES "^design,evaluation,objective_value,best_objective_value\n1,1,[0-9.e-]+,[0-9.e-]+\n1,2,")
# The same designs whatever --threads is (restarts in parallel; timing aside).
ftk_cli_test(design.failures2_threads EXE "${_design}" TIMEOUT 600
  ARGS ${_pairs_design} --max-evaluations 4 --restarts 2 --threads 1
  SAME_AS ${_pairs_design} --max-evaluations 4 --restarts 2 --threads 2 IGNORE time_s)
# Redundancy 1 (the PA-10's pose task): two failures leave 5 joints for 6 coordinates, every
# design's two-failure size is 0, so there is nothing to design: said, exit code 6, no figures.
ftk_cli_test(design.failures2_not_redundant EXE "${_design}" RC 6
  ARGS --dh "${_baselines}/pa10.csv" --failures 2 --quiet
  STDERR "ftk_design: --failures 2: redundancy 1 < 2 \\(n = 7, m = 6\\): two locked joints leave fewer joints than the task needs"
  VALUES status=not-redundant objective=two-failures "pair_mean=" "pair_1_2=" "size_rad=" "a_1_m=")
ftk_cli_test(design.failures2_region EXE "${_design}" RC 2
  ARGS --dh "${_planar4}" --failures 2 --objective region ${_ball}
  STDOUT "^$" STDERR "^ftk_design: --failures 2 maximizes the two-failure size: not with --objective region\n")
ftk_cli_test(design.failures_bad EXE "${_design}" RC 2 ARGS --dh "${_planar4}" --failures 3
  STDOUT "^$" STDERR "^ftk_design: --failures: ")

# The region's options: a region objective needs a region, and takes one.
ftk_cli_test(design.region_missing EXE "${_design}" RC 2
  ARGS --dh "${_baselines}/4dof.csv" --objective region
  STDOUT "^$" STDERR "^ftk_design: --objective region needs a region: --around K --radius R, --grid or --locations\n")
ftk_cli_test(design.region_two EXE "${_design}" RC 2
  ARGS --dh "${_baselines}/4dof.csv" --objective region ${_ball} --grid 0:1:2,0:1:2,0:1:2
  STDOUT "^$" STDERR "^ftk_design: Requires at most 1 options be given from \\[--around,--grid,--locations\\]")
ftk_cli_test(design.region_needs_radius EXE "${_design}" RC 2
  ARGS --dh "${_baselines}/4dof.csv" --around 3 STDOUT "^$" STDERR "^ftk_design: --around requires --radius")
ftk_cli_test(design.region_bad_grid EXE "${_design}" RC 2
  ARGS --dh "${_baselines}/4dof.csv" --objective region --grid 0:1:3,0:1
  STDOUT "^$" STDERR "^ftk_design: --grid: ")
ftk_cli_test(design.region_bad_objective EXE "${_design}" RC 2
  ARGS --dh "${_baselines}/4dof.csv" --objective volume STDOUT "^$" STDERR "^ftk_design: --objective: volume not in")
# A fixed region: a grid of the task space, the same locations for every design; the row
# carries its figures (a point design: measured once, of the final design).
ftk_cli_test(design.region_grid EXE "${_design}"
  ARGS --dh "${_baselines}/4dof.csv" --quiet --max-evaluations 5 --grid 1:1.2:3,0:0.2:3,0.5:0.5:1
  VALUES objective=point region_locations=9)
# ---- sharded, resumable campaigns: --shard K/N, --resume, ftk_merge (issue 15) ------------------
# Bad shard arithmetic is a usage error (exit 2) that says what K/N must be.
foreach(_case "0/4;K must be from 1 to N" "5/4;K must be from 1 to N" "4;no '/'"
    "a/3;'a' is not a whole number" "1/0;N must be from 1 to 1000000" "1/-2;'-2' is not a whole")
  list(GET _case 0 _shard)
  list(GET _case 1 _why)
  string(MAKE_C_IDENTIFIER "${_shard}" _id)
  foreach(_tool design map)
    set(_where "--restarts;4")
    if(_tool STREQUAL map)
      set(_where "--sample;4")
    endif()
    ftk_cli_test(${_tool}.bad_shard_${_id} EXE "$<TARGET_FILE:ftk_${_tool}>" RC 2
      ARGS --dh "${_baselines}/4dof.csv" ${_where} --shard=${_shard} --quiet
      STDOUT "^$" STDERR "^ftk_${_tool}: --shard '${_shard}': ${_why}[^\n]*give K/N with 1 <= K <= N")
  endforeach()
endforeach()
ftk_cli_test(design.resume_needs_out EXE "${_design}" RC 2
  ARGS --dh "${_baselines}/4dof.csv" --resume --quiet STDERR "^ftk_design: --resume needs --out FILE\n")
ftk_cli_test(map.resume_json EXE "${_map}" RC 2
  ARGS --dh "${_baselines}/4dof.csv" --sample 2 --resume --out rows.json --format json --quiet
  STDERR "^ftk_map: --resume appends CSV rows: not with --format json or table\n")
ftk_cli_test(design.shard_with_restart EXE "${_design}" RC 2
  ARGS --dh "${_baselines}/4dof.csv" --restarts 4 --restart 2 --shard 1/2 --quiet
  STDERR "^ftk_design: --restart is one restart: not with --shard or --resume\n")
ftk_cli_test(merge.help EXE "$<TARGET_FILE:ftk_merge>" ARGS --help
  STDOUT "Exit code 7[^\n]*missing or duplicated.*OUT.*SHARD.*--summary")
ftk_cli_test(merge.not_ftk EXE "$<TARGET_FILE:ftk_merge>" RC 3
  ARGS m.csv "${_baselines}/4dof.csv"
  STDERR "^ftk_merge: [^\n]*4dof\\.csv:5:1: error: the first cell '-90' is not an index\n$")
if(FTK_PYTHON3)
  foreach(_case shards_design shards_map kill_design kill_map merge_errors)
    add_test(NAME cli.campaign.${_case}
      COMMAND "${FTK_PYTHON3}" "${CMAKE_CURRENT_LIST_DIR}/campaign_test.py" ${_case}
        "$<TARGET_FILE_DIR:ftk_design>" "${_baselines}" "${_cli_work}/campaign.${_case}")
    set_tests_properties(cli.campaign.${_case} PROPERTIES TIMEOUT 120
      FAIL_REGULAR_EXPRESSION "FAILED")
  endforeach()
endif()
# A real single-node Slurm (Debian's slurm-wlm and munge) runs examples/slurm: 4-shard job arrays
# of a design campaign and a map, and their dependent merges; the merged files must equal one
# process's. Skipped (exit 77) only where Slurm is not installed or the test is not root.
add_test(NAME cli.slurm.campaign
  COMMAND bash "${PROJECT_SOURCE_DIR}/tests/slurm/run_slurm.sh" "$<TARGET_FILE_DIR:ftk_design>"
    "${PROJECT_SOURCE_DIR}")
set_tests_properties(cli.slurm.campaign PROPERTIES TIMEOUT 120 SKIP_RETURN_CODE 77 RUN_SERIAL ON)
