# Tests of the cluster paths (Slurm job array, GNU parallel shards) on this machine.
