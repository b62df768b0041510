#!/usr/bin/env bash
# (l) What sets theta_c in the model (issue 12, step 5): the theory's
# theta_c = (phi v^2 tau / D_eff)^(1/(1+alpha)), tested part by part, each
# family an eta(theta) curve at THETAS (60..140 deg in 10 deg steps unless
# given), DURATION s (2700 unless given), 4 seeds, time series and end
# checkpoints kept:
#   phi at fixed rod count: fill 1.2 (the rod count follows the trap), box
#       19.3, 27.3 and 39 rod lengths (phi falls 4x; the paper's two boxes);
#   rod count at fixed box: fill 0.6, 1.2, 2.4 in the 19.3-rod-length box;
#   rod-trap friction mu: 0, 0.03 (default), 0.1, 0.3;
#   rod speed v: 0.17, 0.34, 0.68 cm/s, all at dt 0.01 s (0.68 cm/s needs
#       dt <= 0.0147 s: one dt for the family, so that only v changes).
# NOISE sets the rotational noise of every run: it must put theta_c inside
# the swept angles. The default is (i2)'s kick noise at epsilon = 0.7 cm^-1
# with impact friction (persistence ~0.2 s), where theta_c is ~120-130 deg in
# the paper's box; tau 20 s traps up to 140 deg in (h), so it would show no
# threshold. At that noise the trap fills by diffusion, with a relaxation time
# of ~900 s in the paper's box (docs/experiments.md, (i2)), hence 2700 s;
# relaxation.py says which points are still relaxing, and running this script
# again with a longer DURATION extends every run from its end checkpoint (a
# family alone: the sweep line of that family). The theory's theta_c scales as
# phi^(1/(1+alpha)): the 4x lower phi of the 39-rod-length box moves it by a
# factor ~0.6-0.7, hence the wide angle range. Fit D_eff and alpha to all
# families at once: bench/experiments/thetac_fit_rows.py turns the tables into
# rows with phi at each threshold, then `thetac-predict fit --fit-alpha`.
# Resumable; shard k holds seed k+1 of every point.
source "$(dirname "$0")/common.sh"
read -r -a noise <<< "${NOISE:---tau inf --kick-persistence friction --epsilon 0.7}"
common=(--timeseries --checkpoint-every 300 --keep-checkpoints --grid "trap.theta=${THETAS:-60:140:10}"
        --seeds 4)
run=(--duration "${DURATION:-2700}" --output.sample-every 2 --output.average-last 0.3333333333 "${noise[@]}")
sharded_sweep thetac_box_19l 4 "${common[@]}" --grid box.side=8.685,12.285,17.55 -- "${run[@]}"
sharded_sweep thetac_fill_19l 4 "${common[@]}" --grid fill=0.6,1.2,2.4 -- "${run[@]}"
sharded_sweep thetac_mu_19l 4 "${common[@]}" --grid contact.rod-trap-friction=0,0.03,0.1,0.3 -- "${run[@]}"
sharded_sweep thetac_v_19l 4 "${common[@]}" --grid v=0.17,0.34,0.68 -- "${run[@]}" --dt 0.01
for f in box.side fill contact.rod-trap-friction v; do
  name=$(case $f in box.side) echo box ;; fill) echo fill ;; v) echo v ;; *) echo mu ;; esac)
  "$THETAC" "$DATA/thetac_${name}_19l.csv" --param "$f" --out "$DATA/thetac_${name}_19l_table.csv"
done
