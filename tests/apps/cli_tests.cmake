# Command-line tests of the tools (run by ctest through tests/apps/run_cli.cmake). The expected
# figures come from an independent computation (numpy: products of 4×4 DH transforms, SVD of the
# geometric Jacobian), not from ftk.
set(_run "${CMAKE_CURRENT_LIST_DIR}/run_cli.cmake")
set(_baselines "${PROJECT_SOURCE_DIR}/data/baselines")
set(_cli_work "${CMAKE_CURRENT_BINARY_DIR}/cli-work")

# ftk_cli_test(NAME [EXE path] [RC n] [ARGS a...] [STDOUT re] [STDERR re] [HEADER h]
#              [VALUES check...] [WORKDIR dir] [COPY src=dst] [REMOVE f] [FIXTURE f])
function(ftk_cli_test name)
  cmake_parse_arguments(PARSE_ARGV 1 T "" "EXE;RC;STDOUT;STDERR;HEADER;WORKDIR;COPY;REMOVE;FIXTURE"
    "ARGS;VALUES")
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
  if(T_VALUES)
    list(APPEND _defs "-DEXPECT_VALUES=${_values}")
  endif()
  add_test(NAME cli.${name} COMMAND "${CMAKE_COMMAND}" ${_defs} -P "${_run}")
  if(T_FIXTURE)
    set_tests_properties(cli.${name} PROPERTIES FIXTURES_REQUIRED ${T_FIXTURE})
  endif()
endfunction()

set(_pose_header "dof,task,x,y,z,qw,qx,qy,qz,sigma_1,sigma_2,sigma_3,sigma_4,sigma_5,sigma_6")
set(_pa10_table_values
  dof=7 task=pose
  "x~-1e-12:1e-12" "y~0.414066557615572:0.414066557617572" "z~-0.405013968228164:-0.405013968226164"
  "qw~0:1e-9" "qx~-1e-9:1e-9"
  "sigma_1~2.032140810884255:2.032140810886255" "sigma_4~0.185550050090323:0.185550050092323"
  # the rank-2 singular point: the two smallest are zero
  "sigma_5<1e-9" "sigma_6<1e-9")

# ---- ftk_analyze --------------------------------------------------------------------------------
ftk_cli_test(analyze.help ARGS --help
  STDOUT "--dh FILE.*--q DEG,DEG.*--task TASK.*Exit codes:.*2  usage error.*3  input error")
ftk_cli_test(analyze.version ARGS --version STDOUT "^ftk_analyze ${PROJECT_VERSION}\n$")

ftk_cli_test(analyze.pa10 ARGS --dh "${_baselines}/pa10.csv"
  HEADER "${_pose_header}" VALUES ${_pa10_table_values})
# Every number has round-trip precision: 17 significant digits where needed.
ftk_cli_test(analyze.pa10_precision ARGS --dh "${_baselines}/pa10.csv"
  STDOUT "\n7,pose,[^,]+,0\\.41406655761657[0-9]*,")
# Run from the source tree as the README does, with a relative path.
ftk_cli_test(analyze.pa10_relative ARGS --dh data/baselines/pa10.csv WORKDIR "${PROJECT_SOURCE_DIR}"
  HEADER "${_pose_header}" VALUES dof=7 "sigma_6<1e-9")

ftk_cli_test(analyze.q_override ARGS --dh "${_baselines}/pa10.csv" --q "10,-30,20,60,-45,15,5"
  HEADER "${_pose_header}"
  VALUES "x~0.252081149088418:0.252081149090418" "y~0.261284030195093:0.261284030197093"
    "z~1.146412850426383:1.146412850428383" "qw~0.921686637019268:0.921686637021268"
    "qx~-0.189724000222200:-0.189724000220200" "qy~0.299738174494911:0.299738174496911"
    "qz~-0.157020933727029:-0.157020933725029" "sigma_1~2.246294133142631:2.246294133144631"
    "sigma_6~0.132315062895649:0.132315062897649")
# A first angle that is negative, with a blank after --q, and blanks inside the list.
ftk_cli_test(analyze.q_negative ARGS --dh "${_baselines}/pa10.csv" --q "-10, 0,0,0,0,0,0"
  VALUES dof=7 "sigma_6<1e-9")
ftk_cli_test(analyze.q_equals ARGS --dh "${_baselines}/pa10.csv" --q=0,0,90,154.16,90,0,0
  VALUES ${_pa10_table_values})

ftk_cli_test(analyze.4dof_task_from_file ARGS --dh "${_baselines}/4dof.csv"
  HEADER "dof,task,x,y,z,qw,qx,qy,qz,sigma_1,sigma_2,sigma_3"
  VALUES dof=4 task=position "x~0.410634505966430:0.410634505968430" "y~-0.500000000001:-0.499999999999"
    "z~0.300236747650724:0.300236747652724" "sigma_1~1.465218035868801:1.465218035870801"
    "sigma_2~0.964577421808825:0.964577421810825" "sigma_3~0.580724887516515:0.580724887518515")
# --task overrides the file; a 6-row Jacobian of 4 joints has 4 singular values.
ftk_cli_test(analyze.task_override ARGS --dh "${_baselines}/4dof.csv" --task pose
  HEADER "dof,task,x,y,z,qw,qx,qy,qz,sigma_1,sigma_2,sigma_3,sigma_4" VALUES task=pose)
ftk_cli_test(analyze.task_planar ARGS --dh "${_baselines}/8dof.csv" --task planar
  HEADER "dof,task,x,y,z,qw,qx,qy,qz,sigma_1,sigma_2" VALUES dof=8 task=planar)
# The README's worked example, figured by hand there.
ftk_cli_test(analyze.readme_example ARGS --dh "${CMAKE_CURRENT_SOURCE_DIR}/data/planar_2link.csv"
  --task planar HEADER "dof,task,x,y,z,qw,qx,qy,qz,sigma_1,sigma_2"
  VALUES dof=2 "x~0.499999999999:0.500000000001" "y~0.999999999999:1.000000000001"
    "z~-1e-12:1e-12" "qw~0.999999999999:1" "qz~-1e-12:1e-12"
    "sigma_1~1.144122805634369:1.144122805636369" "sigma_2~0.437016024447821:0.437016024449821")
# More joints than the fixed-size range (1…10): the dynamic fallback.
ftk_cli_test(analyze.dynamic_dof ARGS --dh "${CMAKE_CURRENT_SOURCE_DIR}/data/twelve_joints.csv"
  HEADER "${_pose_header}" VALUES dof=12 task=pose)

# ---- usage errors: exit code 2 ------------------------------------------------------------------
ftk_cli_test(analyze.no_dh RC 2 STDERR "^ftk_analyze: --dh is required")
ftk_cli_test(analyze.unknown_option RC 2 ARGS --dh "${_baselines}/pa10.csv" --frobnicate
  STDERR "^ftk_analyze: .*--frobnicate")
ftk_cli_test(analyze.bad_task RC 2 ARGS --dh "${_baselines}/pa10.csv" --task posture
  STDERR "^ftk_analyze: --task: posture not in")
ftk_cli_test(analyze.q_count RC 2 ARGS --dh "${_baselines}/pa10.csv" --q 0,0,90
  STDERR "^ftk_analyze: --q has 3 angles, but [^ ]*pa10.csv has 7 joints\n")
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

# ---- finding the shipped baselines from anywhere ------------------------------------------------
# From the build tree: the source data dir.
ftk_cli_test(analyze.baseline_lookup_source ARGS --dh baselines/4dof.csv
  VALUES dof=4 task=position)
ftk_cli_test(analyze.baseline_lookup_bare_name ARGS --dh 8dof.csv VALUES dof=8)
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
endif()
