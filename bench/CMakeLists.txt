# propload_bench: lookup against direct evaluation. `cmake --build build --target bench` runs it
# on the bundled default table (built first if missing).
add_executable(propload_bench propload_bench.cpp unsteady_table_error.cpp)
target_link_libraries(propload_bench PRIVATE propload_table propload_io)
target_include_directories(propload_bench PRIVATE ${PROJECT_SOURCE_DIR}/generator)
set(bench_case ${PROJECT_SOURCE_DIR}/cases/thesis_listing31/case.xml)
set(bench_grid ${PROJECT_SOURCE_DIR}/tables/thesis_listing31.grid.xml)
set(bench_table ${PROJECT_BINARY_DIR}/tables/thesis_listing31.h5)
set(bench_smooth_case ${CMAKE_CURRENT_SOURCE_DIR}/smooth_polar/case.xml)
add_custom_command(OUTPUT ${bench_table}
                   COMMAND ${CMAKE_COMMAND} -E make_directory ${PROJECT_BINARY_DIR}/tables
                   COMMAND propload generate --case ${bench_case} --grid ${bench_grid} -o ${bench_table} --quiet
                   DEPENDS propload ${bench_case} ${bench_grid})
add_custom_target(bench
                  COMMAND propload_bench --case ${bench_case} --table ${bench_table} --grid ${bench_grid}
                          --smooth-case ${bench_smooth_case}
                  COMMAND propload_bench --case ${bench_case} --table ${bench_table} --grid ${bench_grid}
                          --smooth-case ${bench_smooth_case} --json
                          > ${PROJECT_BINARY_DIR}/bench.json
                  DEPENDS propload_bench ${bench_table} USES_TERMINAL)

# propload_model_accuracy: the direct model against its converged reference at random points of
# every bundled case (`cmake --build build --target model_accuracy`): the default 100 points per
# case take over an hour on 2 cores, `--points 40` about 35 minutes, most of it the reference at a
# few stalled points.
add_executable(propload_model_accuracy model_accuracy.cpp)
target_link_libraries(propload_model_accuracy PRIVATE propload_io)
target_include_directories(propload_model_accuracy PRIVATE ${PROJECT_SOURCE_DIR}/generator)
add_custom_target(model_accuracy
                  COMMAND propload_model_accuracy ${PROJECT_SOURCE_DIR}
                  DEPENDS propload_model_accuracy USES_TERMINAL)
