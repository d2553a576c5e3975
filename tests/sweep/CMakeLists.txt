# The sweep on a real single-node Slurm cluster that the test starts and stops itself
# (slurm_cluster.sh; needs root and Debian's slurm-wlm, which .ci/install-deps.sh installs).
# A missing Slurm fails the test: it is never skipped.
if(TARGET mindgraph)
  add_test(NAME sweep.slurm
    COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/slurm_cluster.sh $<TARGET_FILE:mindgraph>
            ${PROJECT_SOURCE_DIR})
  # Serial: its runs are timed against scancel, and it wants the machine's two cores.
  set_tests_properties(sweep.slurm PROPERTIES LABELS "slurm" TIMEOUT 600 RUN_SERIAL TRUE)
endif()
