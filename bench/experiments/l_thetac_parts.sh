#!/usr/bin/env bash
# (l) What sets theta_c in the model (issue 12, step 5): the theory's
# theta_c = (phi v^2 tau / D_eff)^(1/(1+alpha)), tested part by part, each
# family an eta(theta) curve at THETAS (60..140 deg in 20 deg steps unless
# given: a first pass, as (i2) was, to be refined at 5 deg steps where a
# threshold shows), 4 seeds, time series and end checkpoints kept:
#   phi at fixed rod count: fill 1.2 (the rod count follows the trap), box
#       19.3, 27.3 and 39 rod lengths (phi falls 4x; the paper's two boxes);
#   rod count at fixed box: fill 0.6, 1.2, 2.4 in the 19.3-rod-length box;
#   rod-trap friction mu: 0, 0.03 (default), 0.1, 0.3;
#   rod speed v: 0.17, 0.25, 0.34, 0.68 cm/s, each at the default dt 0.02 s where
#       the speed bound allows it (docs/model.md: dt <= 0.0294 s x 0.34 / v,
#       so below v = 0.5 cm/s) and at dt 0.01 s above (0.68 cm/s: dt <= 0.0147
#       s). (h) found dt 0.01 and 0.02 s to agree in the paper's box, so the
#       speeds share the converged accuracy, not one dt; a per-step
#       displacement no larger than (i2)'s at every speed. DT_CHECK=1 also
#       runs v = 0.34 at dt 0.01 s (thetac_v0.34_dt0.01_19l.d) against the
#       reference rows at dt 0.02 s: the dt check at this noise.
# NOISE sets the rotational noise of every run: it must put theta_c inside
# the swept angles. The default is (i2)'s kick noise at epsilon = 0.7 cm^-1
# with impact friction (persistence tau ~0.2 s), where theta_c is ~126-129
# deg in the paper's box; tau 20 s traps up to 140 deg in (h), so it would
# show no threshold. At that noise the trap fills by diffusion: relaxation
# times of 700-1100 s in the paper's box ((i2), I2RTABLE), of the order of
# the time A_box / (2 pi D) a rod of diffusivity D = v^2 tau / 2 takes to
# sweep the box. So each point runs DURATION (2700 s unless given, ~3 T in
# the paper's box at v = 0.34 cm/s) scaled as that time is: by the box's
# area over the paper's, and by (0.34 / v)^2. Each box side and speed is its
# own workdir (thetac_box<side>_19l.d, thetac_v<v>_19l.d), so that each keeps
# its own length and is extended alone: running this script again with a
# longer DURATION extends every run from its end checkpoint;
# relaxation.py says which points are still relaxing. The theory's theta_c
# scales as phi^(1/(1+alpha)): the 4x lower phi of the 39-rod-length box
# moves it by a factor ~0.6-0.7, hence the wide angle range. Fit D_eff and
# alpha to all families at once: bench/experiments/thetac_fit_rows.py turns
# the tables into rows with phi at each threshold, then `thetac-predict fit
# --fit-alpha`. FAMILIES (default "box fill mu v") picks the families to run,
# SIDES (e.g. "12.285") the box family's sides, SPEEDS (default "0.17 0.25 0.34 0.68", in that
# order) the v family's speeds: the slowest costs ~2x the others together.
# Resumable; shard k holds seed k+1 of every point.
# The box, fill, friction and speed families each pass through the paper's box
# at fill 1.2, friction 0.03 and v = 0.34 cm/s: at the default NOISE, DURATION
# and THETAS that point is (i2)'s epsilon = 0.7 sweep (8 seeds, same flags, so the same runs),
# and reference_rows.py lends its rows to each family's table instead of the
# point being run again (~0.8 core-hours a family). With any of the three
# set, the point is run in the family.
source "$(dirname "$0")/common.sh"
reuse=1
[ -z "${NOISE:-}${DURATION:-}${THETAS:-}" ] || reuse=
read -r -a noise <<< "${NOISE:---tau inf --kick-persistence friction --epsilon 0.7}"
base="${DURATION:-2700}"
# reference FAMILY KEY=VALUE: the (i2) rows as the family's point at the
# defaults, into $DATA/thetac_FAMILY_19l_reference.csv (echoed, for the table).
reference() {
  local out="$DATA/thetac_$1_19l_reference.csv"
  [ -n "${STATUS:-}" ] || $PY "$ROOT/bench/experiments/reference_rows.py" "$DATA/kick_friction_strong_19l.csv" \
    --where epsilon=0.7 --set "$2" --out "$out" >&2
  echo "$out"
}
# grid_without DEFAULT VALUES...: the comma-joined VALUES, DEFAULT left out when reused.
grid_without() {
  local d=$1 v out=()
  shift
  for v in "$@"; do [ -n "$reuse" ] && [ "$v" = "$d" ] || out+=("$v"); done
  (IFS=,; echo "${out[*]}")
}
common=(--timeseries --checkpoint-every 300 --keep-checkpoints --grid "trap.theta=${THETAS:-60:140:20}"
        --seeds 4)
out=(--output.sample-every 2 --output.average-last 0.3333333333 "${noise[@]}")
# reused_speed V: whether V is the reference point's speed (compared as a number), reused.
reused_speed() { [ -n "$reuse" ] && awk -v v="$1" 'BEGIN { exit !(v == 0.34) }'; }
# scaled FACTOR: DURATION times FACTOR, in whole seconds.
scaled() { awk -v d="$base" -v f="$1" 'BEGIN { printf "%d", d * f + 0.5 }'; }
for family in ${FAMILIES:-box fill mu v}; do
  case $family in
    box)
      sides=(8.685 12.285 17.55)
      [ -z "$reuse" ] || sides=(12.285 17.55)
      [ -z "${SIDES:-}" ] || read -r -a sides <<< "$SIDES"
      for side in "${sides[@]}"; do
        sharded_sweep "thetac_box${side}_19l" 4 "${common[@]}" --grid "box.side=$side" \
          -- --duration "$(scaled "$(awk -v s="$side" 'BEGIN { print (s / 8.685)^2 }')")" "${out[@]}"
      done
      tables=("$DATA"/thetac_box[0-9]*_19l.csv)
      [ -z "$reuse" ] || tables+=("$(reference box box.side=8.685)")
      "$THETAC" "${tables[@]}" --param box.side --out "$DATA/thetac_box_19l_table.csv" ;;
    fill)
      sharded_sweep thetac_fill_19l 4 "${common[@]}" --grid "fill=$(grid_without 1.2 0.6 1.2 2.4)" \
        -- --duration "$base" "${out[@]}"
      tables=("$DATA/thetac_fill_19l.csv")
      [ -z "$reuse" ] || tables+=("$(reference fill fill=1.2)")
      "$THETAC" "${tables[@]}" --param fill --out "$DATA/thetac_fill_19l_table.csv" ;;
    mu)
      sharded_sweep thetac_mu_19l 4 "${common[@]}" \
        --grid "contact.rod-trap-friction=$(grid_without 0.03 0 0.03 0.1 0.3)" -- --duration "$base" "${out[@]}"
      tables=("$DATA/thetac_mu_19l.csv")
      [ -z "$reuse" ] || tables+=("$(reference mu contact.rod-trap-friction=0.03)")
      "$THETAC" "${tables[@]}" --param contact.rod-trap-friction --out "$DATA/thetac_mu_19l_table.csv" ;;
    v)
      speeds="0.17 0.25 0.34 0.68"
      for v in ${SPEEDS:-$speeds}; do
        reused_speed "$v" && continue
        dt=$(speed_dt "$v")
        sharded_sweep "thetac_v${v}_19l" 4 "${common[@]}" --grid "v=$v" \
          -- --duration "$(scaled "$(awk -v v="$v" 'BEGIN { print (0.34 / v)^2 }')")" "${out[@]}" --dt "$dt"
      done
      # The table: every speed whose sweep is whole (merged), whichever SPEEDS ran now.
      tables=()
      for v in $speeds; do
        reused_speed "$v" && continue
        [ ! -f "$DATA/thetac_v${v}_19l.csv" ] || tables+=("$DATA/thetac_v${v}_19l.csv")
      done
      [ -z "${DT_CHECK:-}" ] || sharded_sweep thetac_v0.34_dt0.01_19l 4 "${common[@]}" --grid v=0.34 \
        -- --duration "$base" "${out[@]}" --dt 0.01
      [ -z "$reuse" ] || tables+=("$(reference v v=0.34)")
      "$THETAC" "${tables[@]}" --param v --out "$DATA/thetac_v_19l_table.csv" ;;
    *) echo "l_thetac_parts.sh: FAMILIES: $family is none of box, fill, mu, v" >&2; exit 2 ;;
  esac
done
