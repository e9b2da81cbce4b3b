# Replay library (label replay): options and their one set of defaults, frame times, the frame
# sequence on disk (writer thread, refusal, --force) without GL.
if(TARGET rr_replay)
  rr_add_test(NAME test_replay SOURCES test_replay.c LIBS rr_replay rr_io LABELS replay unit
    TIMEOUT 60 ENV ${RR_RENDER_TEST_ENV})
endif()
# Interruption and resume through the command line: signals at several points, SIGKILL, damaged
# frames, changed inputs, the lock (tests/replay/test_resume.sh; 160x96, 21 frames).
if(TARGET rr_replay AND TARGET rollreplay)
  add_test(NAME test_replay_resume
           COMMAND bash ${RR_SOURCE_DIR}/tests/replay/test_resume.sh $<TARGET_FILE:rollreplay>
           WORKING_DIRECTORY ${RR_SOURCE_DIR})
  set_tests_properties(test_replay_resume PROPERTIES LABELS "replay;cli" TIMEOUT 300
    ENVIRONMENT "${RR_RENDER_TEST_ENV}")
endif()
# Frame-range shards merged by `rollreplay frames DIR --check` (tests/replay/test_shards.sh).
if(TARGET rr_replay AND TARGET rollreplay)
  add_test(NAME test_replay_shards
           COMMAND bash ${RR_SOURCE_DIR}/tests/replay/test_shards.sh $<TARGET_FILE:rollreplay>
           WORKING_DIRECTORY ${RR_SOURCE_DIR})
  set_tests_properties(test_replay_shards PROPERTIES LABELS "replay;cli" TIMEOUT 300
    ENVIRONMENT "${RR_RENDER_TEST_ENV}")
endif()
# Comparisons that cannot pass vacuously (tests/replay/test_compare.sh).
if(TARGET rr_replay AND TARGET rr_compare AND TARGET rollreplay)
  add_test(NAME test_replay_compare
           COMMAND bash ${RR_SOURCE_DIR}/tests/replay/test_compare.sh $<TARGET_FILE:rollreplay>
           WORKING_DIRECTORY ${RR_SOURCE_DIR})
  set_tests_properties(test_replay_compare PROPERTIES LABELS "compare;replay;cli" TIMEOUT 300
    ENVIRONMENT "${RR_RENDER_TEST_ENV}")
endif()
# render --slurm 3 --submit on the private 3-node cluster of tests/slurm/cluster.sh.
if(TARGET rr_replay AND TARGET rollreplay)
  add_test(NAME test_replay_slurm
           COMMAND bash ${RR_SOURCE_DIR}/tests/replay/test_slurm.sh $<TARGET_FILE:rollreplay>
           WORKING_DIRECTORY ${RR_SOURCE_DIR})
  # one private cluster at a time, as the other slurm tests (the same lock): run beside them
  # under ctest -j2 it failed once in a clean clone and passed alone
  set_tests_properties(test_replay_slurm PROPERTIES LABELS "slurm;replay" TIMEOUT 300
    SKIP_RETURN_CODE 77 RESOURCE_LOCK slurm_cluster ENVIRONMENT "${RR_RENDER_TEST_ENV}")
endif()
