find_package(Boost 1.74 REQUIRED COMPONENTS unit_test_framework)

# One Boost.Test executable per concept, each registered with ctest.
function(propload_test name)
  add_executable(${name} unit/${name}.cpp)
  target_link_libraries(${name} PRIVATE propload_table propload_io Boost::unit_test_framework propload_warnings)
  target_compile_definitions(${name} PRIVATE BOOST_TEST_DYN_LINK BOOST_TEST_MODULE=${name}
                             PROPLOAD_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
  add_test(NAME ${name} COMMAND ${name})
endfunction()

propload_test(test_cubic_spline)
propload_test(test_polar)
propload_test(test_interval)
propload_test(test_section_equations)
propload_test(test_tip_loss)
propload_test(test_azimuth)
propload_test(test_section_solver)
propload_test(test_steady_symmetry)
propload_test(test_steady_limits)
propload_test(test_solver_coverage)
propload_test(test_case_file)
propload_test(test_polar_extension)
propload_test(test_validation_axial)
propload_test(test_unsteady)
propload_test(test_quadrature)
propload_test(test_integrand_allocator)
propload_test(test_runtime_lookup)
propload_test(test_sin_cos)
propload_test(test_runtime_tables)
propload_test(test_runtime_hostile)
propload_test(test_converged_is_finite)
propload_test(test_cross_flow_table)

# The CLI: exit codes and messages (tests/cli/expect.sh CODE REGEX -- command...).
set(expect ${CMAKE_CURRENT_SOURCE_DIR}/cli/expect.sh)
set(bad ${CMAKE_CURRENT_SOURCE_DIR}/data/bad)
set(navy ${PROJECT_SOURCE_DIR}/cases/navy5868-9/case.xml)
macro(propload_cli name code regex)
  add_test(NAME cli_${name} COMMAND bash ${expect} ${code} "${regex}" -- $<TARGET_FILE:propload> ${ARGN})
endmacro()
propload_cli(eval_json 0 "\"CFx\": [-0-9.e]+, \"CFy\": .*\"converged\": true" eval --case ${navy} --J 0.6 --beta75-deg 25 --json)
propload_cli(eval_text 0 "converged yes" eval --case ${navy} --J 0.6 --beta75-deg 25 --alpha-deg 10)
propload_cli(eval_resolve_root_pairs 0 "converged yes" eval --case ${PROJECT_SOURCE_DIR}/cases/apc10x7sf/case.xml --J 0.0045 --pitch-deg 12.568 --resolve-root-pairs)
# The bench's smooth-polar case (bench/smooth_polar) stays a readable case.
propload_cli(eval_smooth_polar_case 0 "converged yes" eval --case ${PROJECT_SOURCE_DIR}/bench/smooth_polar/case.xml --J 1.6 --beta75-deg 30 --alpha-deg 10)
propload_cli(sweep_csv 0 "^J,pitch_deg,beta75_deg,alpha_deg,beta_deg,CFx,CFy,CFz,CMx,CMy,CMz,CT,CP,eta,converged" sweep --case ${navy} --J 0:1:0.5 --beta75-deg 25)
propload_cli(best_pitch 0 "\"eta\": 0\\.[5-9]" best-pitch --case ${navy} --J 1.0 --json)
propload_cli(malformed_xml 2 "malformed.xml:10: malformed XML: mismatched tag: <TwistTable> of line 7 is closed by another name" eval --case ${bad}/malformed.xml --J 0.5 --pitch-deg 20)
propload_cli(missing_attribute 2 "missing_attribute.xml:2: <PropGeometry>: missing attribute 'tipRadius'" eval --case ${bad}/missing_attribute.xml --J 0.5 --pitch-deg 20)
propload_cli(missing_polar 2 "missing_polar.xml:13: CoefTable: .*nonexistent.polar: cannot open polar file" eval --case ${bad}/missing_polar.xml --J 0.5 --pitch-deg 20)
propload_cli(short_polar 2 "short.polar: polar covers .-12, 20. deg; the solver needs at least .-90, 90. deg" eval --case ${bad}/short_polar.xml --J 0.5 --pitch-deg 20)
propload_cli(non_monotonic 2 "non_monotonic.xml:6: ChordTable: first column must increase strictly" eval --case ${bad}/non_monotonic.xml --J 0.5 --pitch-deg 20)
propload_cli(nan_in_table 2 "nan_in_table.xml:9: TwistTable: 'nan' is not a finite number" eval --case ${bad}/nan_in_table.xml --J 0.5 --pitch-deg 20)
propload_cli(hub_beyond_tip 2 "hub_beyond_tip.xml:2: hubRadius must be smaller than tipRadius" eval --case ${bad}/hub_beyond_tip.xml --J 0.5 --pitch-deg 20)
propload_cli(zero_blades 2 "zero_blades.xml:2: bladeCount must be a whole number from 1 to 64" eval --case ${bad}/zero_blades.xml --J 0.5 --pitch-deg 20)
propload_cli(nan_option 2 "--J: 'nan' is not a finite number" eval --case ${navy} --J nan --pitch-deg 20)
propload_cli(both_pitches 2 "exactly one of --pitch-deg and --beta75-deg" eval --case ${navy} --J 0.5 --pitch-deg 20 --beta75-deg 20)
propload_cli(unknown_option 2 "unrecognised option '--bogus'" eval --case ${navy} --J 0.5 --pitch-deg 20 --bogus 1)
propload_cli(missing_case 2 "nothere.xml: cannot open case file" eval --case ${bad}/nothere.xml --J 0.5 --pitch-deg 20)
propload_cli(extend_non_monotonic 2 "non_monotonic.polar:4: alpha_deg: first column must increase strictly" polar extend ${bad}/non_monotonic.polar ${CMAKE_CURRENT_BINARY_DIR}/never.polar)

propload_cli(export_jsbsim_format_2 0 "wrote .*_inclined_flow.xml" export --format jsbsim ${CMAKE_CURRENT_BINARY_DIR}/cross_flow_export.h5 ${CMAKE_CURRENT_BINARY_DIR}/jsbsim_format_2)
add_test(NAME cross_flow_export_table COMMAND $<TARGET_FILE:propload> generate --case ${PROJECT_SOURCE_DIR}/cases/thesis_listing31/case.xml
         --grid ${PROJECT_SOURCE_DIR}/tests/data/cross_flow_small.grid.xml -o ${CMAKE_CURRENT_BINARY_DIR}/cross_flow_export.h5 --quiet --error-points 0)
set_tests_properties(cross_flow_export_table PROPERTIES FIXTURES_SETUP cross_flow_export)
set_tests_properties(cli_export_jsbsim_format_2 PROPERTIES FIXTURES_REQUIRED cross_flow_export)

# A file on which HDF5 itself crashes, without a digest to protect it: refused, not a crash.
propload_cli(hdf5_crash_inspect 2 "hdf5_crash_no_digest.h5: " inspect ${CMAKE_CURRENT_SOURCE_DIR}/data/hdf5_crash_no_digest.h5 --check)
propload_cli(hdf5_crash_lookup 2 "hdf5_crash_no_digest.h5: " lookup --table ${CMAKE_CURRENT_SOURCE_DIR}/data/hdf5_crash_no_digest.h5 --case ${PROJECT_SOURCE_DIR}/cases/thesis_listing31/case.xml --J 1 --pitch-deg 30)
propload_cli(hdf5_crash_export 2 "hdf5_crash_no_digest.h5: " export ${CMAKE_CURRENT_SOURCE_DIR}/data/hdf5_crash_no_digest.h5 ${CMAKE_CURRENT_BINARY_DIR}/never.bin)
# ... and the same file with a digest that matches (a hostile writer gives it one).
propload_cli(hdf5_crash_valid_digest_inspect 2 "hdf5_crash_valid_digest.h5: " inspect ${CMAKE_CURRENT_SOURCE_DIR}/data/hdf5_crash_valid_digest.h5 --check)
propload_cli(hdf5_crash_valid_digest_lookup 2 "hdf5_crash_valid_digest.h5: " lookup --table ${CMAKE_CURRENT_SOURCE_DIR}/data/hdf5_crash_valid_digest.h5 --case ${PROJECT_SOURCE_DIR}/cases/thesis_listing31/case.xml --J 1 --pitch-deg 30)

# Every bundled case file is valid against the schema.
file(GLOB case_files ${PROJECT_SOURCE_DIR}/cases/*/case.xml)
add_test(NAME schema_cases COMMAND xmllint --noout --schema ${PROJECT_SOURCE_DIR}/schemas/propeller.xsd ${case_files})

# The unsteady CLI.
propload_cli(unsteady_json 0 "\"CFx\": .[-0-9.e]+, [-0-9.e]+., \"CFy\": .*\"converged\": true" unsteady --case ${navy} --J 0.8 --beta75-deg 25 --freq 1 --wrt alpha --json)
propload_cli(unsteady_sweep 0 "^freq,CFx_re,CFx_im,CFy_re" unsteady --case ${navy} --J 0.8 --beta75-deg 25 --freq 0:2:1 --wrt beta)
propload_cli(unsteady_negative_freq 2 "--freq must not be negative" unsteady --case ${navy} --J 0.8 --beta75-deg 25 --freq -1 --wrt alpha)
propload_cli(unsteady_nan_freq 2 "--freq: 'nan' is not a finite number" unsteady --case ${navy} --J 0.8 --beta75-deg 25 --freq nan --wrt alpha)
propload_cli(unsteady_bad_wrt 2 "--wrt must be 'alpha' or 'beta', not 'gamma'" unsteady --case ${navy} --J 0.8 --beta75-deg 25 --freq 1 --wrt gamma)

# Table generation on real files (h5diff, h5py from Debian's hdf5-tools and python3-h5py).
foreach(t threads resume resume_v2 damage h5py file_size_limit replace_killed user_block)
  add_test(NAME table_${t} COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/table/table_tests.sh $<TARGET_FILE:propload>
                                   ${PROJECT_SOURCE_DIR} ${CMAKE_CURRENT_BINARY_DIR}/table_${t} ${t})
endforeach()
set_tests_properties(table_resume table_replace_killed PROPERTIES RUN_SERIAL TRUE)
# The MPI test needs a propload built with -DPROPLOAD_MPI=ON (scripts/run_tests.sh builds one).
set(PROPLOAD_MPI_EXECUTABLE "" CACHE FILEPATH "propload built with PROPLOAD_MPI=ON, for the 2-rank test")
if(PROPLOAD_MPI_EXECUTABLE)
  add_test(NAME table_mpi COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/table/table_tests.sh $<TARGET_FILE:propload>
                                  ${PROJECT_SOURCE_DIR} ${CMAKE_CURRENT_BINARY_DIR}/table_mpi mpi)
  set_tests_properties(table_mpi PROPERTIES ENVIRONMENT "PROPLOAD_MPI_EXECUTABLE=${PROPLOAD_MPI_EXECUTABLE}" RUN_SERIAL TRUE)
endif()

# Bad grids: exit code 2 and a located message.
set(thesis ${PROJECT_SOURCE_DIR}/cases/thesis_listing31/case.xml)
propload_cli(grid_non_monotonic 2 "grid_non_monotonic.xml:4: axis 'alpha_deg': values must increase strictly" generate --case ${thesis} --grid ${bad}/grid_non_monotonic.xml -o ${CMAKE_CURRENT_BINARY_DIR}/never.h5)
propload_cli(grid_empty_axis 2 "grid_empty_axis.xml:4: axis 'alpha_deg' is empty" generate --case ${thesis} --grid ${bad}/grid_empty_axis.xml -o ${CMAKE_CURRENT_BINARY_DIR}/never.h5)
propload_cli(grid_nan 2 "grid_nan.xml:4: axis 'alpha_deg': 'nan' is not a finite number" generate --case ${thesis} --grid ${bad}/grid_nan.xml -o ${CMAKE_CURRENT_BINARY_DIR}/never.h5)
propload_cli(grid_unknown_axis 2 "grid_unknown_axis.xml:5: unknown axis name 'gamma_deg'" generate --case ${thesis} --grid ${bad}/grid_unknown_axis.xml -o ${CMAKE_CURRENT_BINARY_DIR}/never.h5)
propload_cli(grid_zero_step 2 "a Range needs step > 0" generate --case ${thesis} --grid ${bad}/grid_zero_step.xml -o ${CMAKE_CURRENT_BINARY_DIR}/never.h5)
propload_cli(grid_unsteady_target_error 2 "grid_unsteady_target_error.xml:6: unsteadyTargetError must be 0" generate --case ${thesis} --grid ${bad}/grid_unsteady_target_error.xml -o ${CMAKE_CURRENT_BINARY_DIR}/never.h5)
propload_cli(unsteady_target_error_flag 2 "--unsteady-target-error must be 0" generate --case ${thesis} --grid ${PROJECT_SOURCE_DIR}/tests/data/cross_flow_small.grid.xml --unsteady-target-error 0.7 -o ${CMAKE_CURRENT_BINARY_DIR}/never.h5)
propload_cli(unsteady_max_points_negative 2 "--unsteady-max-points must lie in" generate --case ${thesis} --grid ${PROJECT_SOURCE_DIR}/tests/data/cross_flow_small.grid.xml --unsteady-max-points -7 -o ${CMAKE_CURRENT_BINARY_DIR}/never.h5)
propload_cli(unsteady_target_error_needs_v2 2 "--unsteady-target-error and --unsteady-max-points need a grid of format version 2" generate --case ${thesis} --grid ${PROJECT_SOURCE_DIR}/tables/thesis_listing31_small.grid.xml --unsteady-target-error 0.05 -o ${CMAKE_CURRENT_BINARY_DIR}/never.h5)
propload_cli(inspect_missing 2 "cannot open as HDF5" inspect ${bad}/nothere.h5 --check)
file(GLOB grid_files ${PROJECT_SOURCE_DIR}/tables/*.grid.xml)
add_test(NAME schema_grids COMMAND xmllint --noout --schema ${PROJECT_SOURCE_DIR}/schemas/grid.xsd ${grid_files})

# The runtime's C example (a 1 kHz pitching manoeuvre) and an installed-package consumer.
add_test(NAME runtime_small_table COMMAND $<TARGET_FILE:propload> generate --case ${thesis}
         --grid ${PROJECT_SOURCE_DIR}/tables/thesis_listing31_small.grid.xml -o ${CMAKE_CURRENT_BINARY_DIR}/runtime_small.h5 --quiet)
set_tests_properties(runtime_small_table PROPERTIES FIXTURES_SETUP runtime_table)
add_test(NAME runtime_example COMMAND bash ${expect} 0 "^2\\.000,[0-9.]+,0\\.923" -- $<TARGET_FILE:pitching_manoeuvre>
         ${CMAKE_CURRENT_BINARY_DIR}/runtime_small.h5 25)
set_tests_properties(runtime_example PROPERTIES FIXTURES_REQUIRED runtime_table)
if(NOT PROPLOAD_SANITIZE) # an instrumented library does not link into a plain consumer
  add_test(NAME runtime_consumer COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/consumer/run_consumer.sh ${PROJECT_BINARY_DIR}
           ${PROJECT_SOURCE_DIR} ${CMAKE_CURRENT_BINARY_DIR}/consumer ${CMAKE_CURRENT_BINARY_DIR}/runtime_small.h5)
  set_tests_properties(runtime_consumer PROPERTIES FIXTURES_REQUIRED runtime_table)
endif()

# The validation report on one data set (Debian's python3-matplotlib).
add_test(NAME validation_report COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/validation/check_report.py
         $<TARGET_FILE:propload> ${PROJECT_SOURCE_DIR} ${CMAKE_CURRENT_BINARY_DIR}/validation_report)
propload_cli(lookup 0 "CFx +[-0-9.e+]+ +[-0-9.e+]+ " lookup --table ${CMAKE_CURRENT_BINARY_DIR}/runtime_small.h5 --case ${thesis} --J 0.9 --pitch-deg 25 --alpha-deg 5)
set_tests_properties(cli_lookup PROPERTIES FIXTURES_REQUIRED runtime_table)

# Hostile inputs and values (tests/hostile/hostile_inputs.sh): exit 2 with a located message.
foreach(t entity_expansion dev_zero grid_row_count_wrap grid_too_many_points grid_beyond_the_model values_beyond_the_model
          small_defects report_geometry)
  add_test(NAME hostile_${t} COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/hostile/hostile_inputs.sh $<TARGET_FILE:propload>
                                   ${PROJECT_SOURCE_DIR} ${CMAKE_CURRENT_BINARY_DIR}/hostile_${t} ${t})
  set_tests_properties(hostile_${t} PROPERTIES TIMEOUT 120) # the defects were unbounded reads
endforeach()

# Single-bit flips anywhere in a good table are refused (the digest in the user block).
add_test(NAME hostile_table_bit_flips COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/hostile/bit_flips.py
         $<TARGET_FILE:propload> ${CMAKE_CURRENT_BINARY_DIR}/runtime_small.h5 ${CMAKE_CURRENT_BINARY_DIR}/bit_flips)
set_tests_properties(hostile_table_bit_flips PROPERTIES FIXTURES_REQUIRED runtime_table)

# Hostile copies of a good table (tests/hostile/damage_table.py): refused with exit 2 and a message.
# The good table: runtime_small.h5 (format 1, fixture runtime_table) or cross_flow_export.h5
# (format 2, fixture cross_flow_export).
macro(propload_hostile_table_of good fixture defect regex)
  add_test(NAME hostile_table_${defect} COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/hostile/hostile_tables.sh
           $<TARGET_FILE:propload> ${PROJECT_SOURCE_DIR} ${CMAKE_CURRENT_BINARY_DIR}/${good}
           ${CMAKE_CURRENT_BINARY_DIR}/hostile_tables ${defect} "${regex}")
  set_tests_properties(hostile_table_${defect} PROPERTIES FIXTURES_REQUIRED ${fixture})
endmacro()
macro(propload_hostile_table defect regex)
  propload_hostile_table_of(runtime_small.h5 runtime_table ${defect} "${regex}")
endmacro()
macro(propload_hostile_table_v2 defect regex)
  propload_hostile_table_of(cross_flow_export.h5 cross_flow_export ${defect} "${regex}")
endmacro()
propload_hostile_table(schema_array "not a propload table")
propload_hostile_table_v2(v2_without_frame "format version 2 without the root attribute 'frame'")
propload_hostile_table_v2(v2_frame_foreign "format version 2 without the root attribute 'frame'")
propload_hostile_table_v2(v2_steady_rank "/steady/coefficients is not 4-D")
propload_hostile_table_v2(v2_missing_axis "missing dataset /steady/J_cross")
propload_hostile_table_v2(v2_version_1_layout "missing dataset /axes/J")
propload_hostile_table(schema_fixed_array "not a propload table")
propload_hostile_table(version_array "unsupported table format version")
propload_hostile_table(status_larger "/steady/status: size does not match its axes")
propload_hostile_table(inf_value "table 0: point 0 holds a value that is not finite")
propload_hostile_table(nan_derivative "table 1: point 0 holds a value that is not finite")
propload_hostile_table(huge_axis "axis /axes/J has 67108864 points .1 to 100000.")
propload_hostile_table(subnormal_axis "axis /axes/alpha: cell 0 is too narrow")
propload_hostile_table(float32_coefficients "/steady/coefficients: element type is not float64")
propload_hostile_table(integer_status "/steady/status: element type is not uint8")
propload_hostile_table(integer_axis "/axes/pitch: element type is not float64")
propload_hostile_table(compound_names "/unsteady/d_beta: element type is not a compound of float64 fields r and i")
propload_hostile_table(external_storage "/steady/coefficients: data held in an external file")
propload_hostile_table(missing_d_alpha "missing dataset /unsteady/d_alpha")
propload_hostile_table(missing_unsteady_group "missing dataset /unsteady/d_alpha")
propload_hostile_table(heap_zero_object "damaged global heap at byte [0-9]+ .an object of size 0.")
propload_hostile_table(heap_object_too_large "damaged global heap at byte [0-9]+ .an object larger than its collection.")
propload_hostile_table(heap_free_space_too_large "damaged global heap at byte [0-9]+ .an object larger than its collection.")
propload_hostile_table(short_axis_storage "/axes/alpha: its storage does not hold its shape")
set_tests_properties(hostile_table_heap_zero_object PROPERTIES TIMEOUT 120) # the defect was a hang

# The XFOIL pipeline (skipped when xfoil is missing).
foreach(t lift_slope regenerate no_convergence missing_xfoil bad_coordinates)
  add_test(NAME xfoil_${t} COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/polar/xfoil_tests.sh $<TARGET_FILE:propload>
                                   ${PROJECT_SOURCE_DIR} ${CMAKE_CURRENT_BINARY_DIR}/xfoil_${t} ${t})
  set_tests_properties(xfoil_${t} PROPERTIES SKIP_RETURN_CODE 77)
endforeach()
propload_cli(extend_nan 2 "nan.polar:3: polar .alpha_deg cL cD.: 'nan' is not a finite number" polar extend ${bad}/nan.polar ${CMAKE_CURRENT_BINARY_DIR}/never.polar)

# The Python module (python/): pytest on the small table, against the CLI (skipped when the
# module is not built or Debian's python3-pytest is missing).
execute_process(COMMAND /usr/bin/python3 -c "import pytest, numpy, h5py" RESULT_VARIABLE no_pytest
                OUTPUT_QUIET ERROR_QUIET)
if(PROPLOAD_PYTHON_MODULE AND no_pytest EQUAL 0)
  foreach(t table table_v2 model)
    add_test(NAME python_${t} COMMAND /usr/bin/python3 -m pytest -q -p no:cacheprovider
                                      ${CMAKE_CURRENT_SOURCE_DIR}/python/test_${t}.py)
    set_tests_properties(python_${t} PROPERTIES FIXTURES_REQUIRED "runtime_table;cross_flow_export" ENVIRONMENT
      "PYTHONPATH=${PROJECT_BINARY_DIR}/python;PYTHONDONTWRITEBYTECODE=1;PROPLOAD_EXECUTABLE=$<TARGET_FILE:propload>;PROPLOAD_TABLE=${CMAKE_CURRENT_BINARY_DIR}/runtime_small.h5;PROPLOAD_TABLE_V2=${CMAKE_CURRENT_BINARY_DIR}/cross_flow_export.h5;PROPLOAD_SOURCE_DIR=${PROJECT_SOURCE_DIR}")
  endforeach()
else()
  message(STATUS "Python module tests: skipped (the module is not built, or python3-pytest is missing)")
endif()

# JSBSim flies the exported propeller (tests/jsbsim): JSBSim is built from PROPLOAD_JSBSIM_SOURCE
# into ${XDG_CACHE_HOME:-~/.cache}/propload/jsbsim-<hash of the source path> on the first run
# (about 3-5 minutes on 2 cores), then reused; skipped (77) when the source is absent. The
# runtime reference is the Python module.
set(PROPLOAD_JSBSIM_SOURCE ${PROJECT_SOURCE_DIR}/../shared/jsbsim CACHE PATH
    "JSBSim source checkout for the JSBSim test (skipped when absent)")
if(PROPLOAD_PYTHON_MODULE AND no_pytest EQUAL 0)
  set(jsbsim_table ${CMAKE_CURRENT_BINARY_DIR}/jsbsim_test.h5)
  add_test(NAME jsbsim_table COMMAND $<TARGET_FILE:propload> generate --case ${thesis}
           --grid ${CMAKE_CURRENT_SOURCE_DIR}/jsbsim/jsbsim_test.grid.xml -o ${jsbsim_table} --quiet)
  set_tests_properties(jsbsim_table PROPERTIES FIXTURES_SETUP jsbsim_table)
  add_test(NAME jsbsim_flight COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/jsbsim/jsbsim_test.py
           $<TARGET_FILE:propload> "${PROPLOAD_JSBSIM_SOURCE}" ${CMAKE_CURRENT_BINARY_DIR}/jsbsim_flight ${jsbsim_table})
  set_tests_properties(jsbsim_flight PROPERTIES FIXTURES_REQUIRED jsbsim_table SKIP_RETURN_CODE 77 TIMEOUT 1800
                       ENVIRONMENT "PYTHONPATH=${PROJECT_BINARY_DIR}/python;PYTHONDONTWRITEBYTECODE=1")
else()
  message(STATUS "JSBSim test: skipped (needs the Python module, numpy and h5py)")
endif()

# propload export: bad input.
propload_cli(export_bad_format 2 "--format must be rt-binary or jsbsim, not 'fgfs'" export --format fgfs ${bad}/nothere.h5 ${CMAKE_CURRENT_BINARY_DIR}/never)
propload_cli(export_jsbsim_missing 2 "nothere.h5: cannot open" export --format jsbsim ${bad}/nothere.h5 ${CMAKE_CURRENT_BINARY_DIR}/never)
propload_cli(export_jsbsim_hub 2 "--hub-location-m: three numbers X,Y,Z expected" export --format jsbsim ${bad}/nothere.h5 ${CMAKE_CURRENT_BINARY_DIR}/never --hub-location-m 1,2)
# The export of a table with steady and unsteady tables is well-formed XML (the flight is
# jsbsim_flight).
add_test(NAME export_jsbsim_xml COMMAND bash -c "\"$0\" export --format jsbsim \"$1\" \"$2\" --name small && xmllint --noout \"$2/small.xml\" \"$2/small_inclined_flow.xml\""
         $<TARGET_FILE:propload> ${CMAKE_CURRENT_BINARY_DIR}/runtime_small.h5 ${CMAKE_CURRENT_BINARY_DIR}/export_jsbsim)
set_tests_properties(export_jsbsim_xml PROPERTIES FIXTURES_REQUIRED runtime_table)
propload_cli(export_jsbsim_sense 2 "--sense must be 1 or -1" export --format jsbsim ${bad}/nothere.h5 ${CMAKE_CURRENT_BINARY_DIR}/never --sense 2)

# The lookups' AVX2 clones against the baseline x86-64 build of the same C ABI, bit for bit
# (propload_rt_baseline_isa, runtime/CMakeLists.txt): one digest program linked against each.
foreach(variant lookup_digest lookup_digest_baseline_isa)
  add_executable(${variant} isa/lookup_digest.cpp)
  target_link_libraries(${variant} PRIVATE propload_warnings)
endforeach()
target_link_libraries(lookup_digest PRIVATE propload_rt)
target_link_libraries(lookup_digest_baseline_isa PRIVATE propload_rt_baseline_isa)
add_test(NAME runtime_isa_equivalence COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/isa/compare_digests.sh
         $<TARGET_FILE:lookup_digest> $<TARGET_FILE:lookup_digest_baseline_isa>
         ${CMAKE_CURRENT_BINARY_DIR}/runtime_small.h5 ${CMAKE_CURRENT_BINARY_DIR}/cross_flow_export.h5)
set_tests_properties(runtime_isa_equivalence PROPERTIES FIXTURES_REQUIRED "runtime_table;cross_flow_export")
