# bench_sim: simulated seconds per wall second, 9-DOF + MF, RK4 1 ms, the paper's sine run.
add_executable(bench_sim bench_sim.c)
target_link_libraries(bench_sim PRIVATE rr_sim rr_scene rr_warnings)
target_compile_definitions(bench_sim PRIVATE RR_SOURCE_DIR_DEFAULT="${RR_SOURCE_DIR}")
