# Tyre module tests (label "tyre"): the Magic Formula evaluator and the .tir reader.
rr_add_test(NAME test_tyre_mf SOURCES test_tyre_mf.c LIBS rr_scene LABELS tyre unit TIMEOUT 60)
rr_add_test(NAME test_tir SOURCES test_tir.c LIBS rr_scene LABELS tyre unit TIMEOUT 60)
# Summary table (peak Fy, Kya at 4000 N, peak Mz per shipped tyre) and an evaluation timing.
rr_add_test(NAME tyre_table SOURCES tyre_table.c LIBS rr_scene LABELS tyre TIMEOUT 60)
