leg_add_test(mujoco_model_test SOURCES mujoco_model_test.cpp LIBS leggen_mujoco_bench)
# The MJCF export in MuJoCo (docs/export.md).
leg_add_test(mjcf_export_test SOURCES mjcf_export_test.cpp LIBS leggen_mujoco_bench)
