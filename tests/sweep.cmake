# Design studies (rr_sweep): expansion, bad files, hashes (test_sweep, C); the command as a user
# runs it: rows equal simulate --set, threads, shards, SIGKILL + resume, tyre change, non-finite
# rows, GNU parallel, threshold search against a fine scan (test_sweep_cli, bash + python3).
rr_add_test(NAME test_sweep SOURCES test_sweep.c LIBS rr_sweep LABELS sweep unit)
add_test(NAME test_sweep_cli COMMAND bash ${RR_SOURCE_DIR}/tests/test_sweep_cli.sh
         $<TARGET_FILE:rollreplay> WORKING_DIRECTORY ${RR_SOURCE_DIR})
set_tests_properties(test_sweep_cli PROPERTIES LABELS "sweep;cli" TIMEOUT 600)
# What is made from a finished sweep: figures DIR, sweep render (cases chosen, simulated again
# with the input-hash check, frames.json), and no GL stack or assimp at start-up of the commands
# that draw nothing (test_sweep_render, bash + python3).
if(TARGET rr_replay AND TARGET rr_plot)
  add_test(NAME test_sweep_render COMMAND bash ${RR_SOURCE_DIR}/tests/test_sweep_render.sh
           $<TARGET_FILE:rollreplay> WORKING_DIRECTORY ${RR_SOURCE_DIR})
  set_tests_properties(test_sweep_render PROPERTIES LABELS "sweep;cli;render" TIMEOUT 300
    ENVIRONMENT "${RR_RENDER_TEST_ENV}")
endif()
