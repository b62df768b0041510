#!/usr/bin/env bash
# (j) Sorting with errors (issue 12): the mixtures of (e), each with 8 seeds,
# on the v3 engine, in the experiment's cell (13 cm, scalloped rim) with a 70
# deg trap, 150 type-A rods and 225 others, 900 s, time series kept; and the
# paper's shape-only sorting: type-A rods against R&T-shaped rods (3.5 mm,
# stepped) that run and tumble not at all, with the same angular white noise
# (tau 20 s for both), so that only the outline differs. Resumable (abrods-
# sweep workdirs, checkpointed); shard k holds seed k+1 of every mixture.
# The purity of the trapped rods is in each run's time series (n_rest_A,
# n_rest_B / n_rest_RT columns).
source "$(dirname "$0")/common.sh"
common=(--config "$ROOT/models/circular-cell.ini" --trap.theta 70 --A.count 150 --A.tau 20
        --duration 900 --output.sample-every 2 --output.average-last 0.3333333333)
# A against A with more rotational noise.
sharded_sweep sorting_AA_19 8 --timeseries --checkpoint-every 300 --keep-checkpoints \
  --grid B.tau=5,1,0.2 --seeds 8 -- "${common[@]}" --species A,B --B.count 225
# A against run-and-tumble R&T rods, and against R&T-shaped rods with A's noise.
sharded_sweep sorting_A_RT 8 --timeseries --checkpoint-every 300 --keep-checkpoints \
  --grid RT.run-time=0.5,inf --seeds 8 -- "${common[@]}" --species A,RT --RT.shape rt \
  --RT.tau 20 --RT.tumble-time 1 --RT.count 225
