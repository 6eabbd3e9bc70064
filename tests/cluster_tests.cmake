# Tests of the cluster paths (Slurm job array, GNU parallel shards) on this machine.
# Label `cluster`: ctest -L cluster. Both skip (exit 77) when their tools are missing
# (scripts/setup installs slurm-wlm, munge and parallel); the Slurm test also skips unless root.
if(GG_BUILD_TOOLS)
  # scripts/slurm_campaign.sbatch on a private one-node Slurm cluster (munged, slurmctld,
  # slurmd started and stopped by the test): a 2-task array + the dependent merge = unsharded.
  # Its own time limit (240 s, after waiting up to 120 s for a concurrent run of itself) lies
  # below TIMEOUT so that it always stops its daemons.
  add_test(NAME cluster_slurm
           COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/scripts/test_slurm.sh $<TARGET_FILE:graphgain>
                   ${PROJECT_SOURCE_DIR} ${CMAKE_CURRENT_BINARY_DIR}/cluster/slurm)
  set_tests_properties(cluster_slurm PROPERTIES LABELS cluster TIMEOUT 420
                       SKIP_RETURN_CODE 77)
  # One --shard i/N per GNU parallel job through an --sshloginfile of local workers (":"),
  # merged = unsharded.
  add_test(NAME cluster_parallel_shards
           COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/scripts/test_parallel_shards.sh
                   $<TARGET_FILE:graphgain> ${PROJECT_SOURCE_DIR}
                   ${CMAKE_CURRENT_BINARY_DIR}/cluster/parallel)
  set_tests_properties(cluster_parallel_shards PROPERTIES LABELS cluster TIMEOUT 420
                       SKIP_RETURN_CODE 77)
endif()
