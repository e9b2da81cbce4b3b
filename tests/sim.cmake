# Simulator tests (label sim). test_vehicle uses the real .tir reader and Magic Formula.
rr_add_test(NAME test_vehicle SOURCES test_vehicle.c LIBS rr_scene LABELS sim physics
            TIMEOUT 300)
# The rollover states, the tip-over event and the roll-plane continuation (docs/rollover.md).
rr_add_test(NAME test_rollover SOURCES test_rollover.c LIBS rr_scene LABELS sim physics
            TIMEOUT 300)
