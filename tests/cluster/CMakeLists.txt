# The cluster path on a real Slurm (docs/cluster.md): registered where
# Debian's slurm-wlm and munge are installed (scripts/install-deps installs
# them, so the test command always runs it) and not under the sanitizers,
# whose slow program would only slow the array down.
find_program(FOOTHOLD_SBATCH sbatch)
find_program(FOOTHOLD_SLURMCTLD slurmctld PATHS /usr/sbin)
find_program(FOOTHOLD_MUNGED munged PATHS /usr/sbin)
if(FOOTHOLD_SANITIZE)
  return()
endif()
if(NOT FOOTHOLD_SBATCH OR NOT FOOTHOLD_SLURMCTLD OR NOT FOOTHOLD_MUNGED)
  message(STATUS "foothold: Slurm or munge not found, the Slurm test is not registered")
  return()
endif()
add_test(NAME Slurm.JobArrayWithACancelledTaskMergesToOneMachinesCollection
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/slurm_array_test.sh $<TARGET_FILE:foothold>
                 ${PROJECT_SOURCE_DIR})
set_tests_properties(Slurm.JobArrayWithACancelledTaskMergesToOneMachinesCollection PROPERTIES
                     LABELS cluster TIMEOUT 900 RUN_SERIAL TRUE)
