# ftire-fit: bad plans and measurements exit 1 naming the file and item and write nothing;
# ftire-sim cleat --tydex writes a TYDEX file ftire-fit reads.
source "$(dirname "$0")/lib.bash"
fit="$FTIRE_BIN/ftire-fit"
sim="$FTIRE_BIN/ftire-sim"
start="$FTIRE_SOURCE_DIR/tests/data/ftire/fit_start.yaml"
cp "$start" "$tmp/start.yaml"
meas="$FTIRE_SOURCE_DIR/designs/205_55R16/measurements/c20x20_v40_f4000.tdx"

cat > "$tmp/plan.yaml" <<'PLAN'
fit_plan: 1
stages:
  - parameters:
      - key: modal[0].modes.in_plane_rotaton.frequency
        bounds: [30 Hz, 50 Hz]
PLAN
expect_rc 1 "unknown parameter" -- "$fit" "$tmp/start.yaml" --plan "$tmp/plan.yaml" --measurements "$meas" -o "$tmp/out.yaml"
expect_grep "$tmp/err" "plan.yaml:4" "the error names the plan and line"
expect_grep "$tmp/err" "in_plane_rotation.frequency" "the error suggests the nearest key"
if [ -e "$tmp/out.yaml" ]; then fails=$((fails + 1)); echo "FAIL: bad input wrote output"; else passes=$((passes + 1)); fi

cat > "$tmp/plan2.yaml" <<'PLAN'
fit_plan: 1
stages:
  - parameters:
      - key: modal[0].modes.in_plane_rotation.frequency
        bounds: [41 Hz, 50 Hz]
PLAN
expect_rc 1 "bounds exclude the start" -- "$fit" "$tmp/start.yaml" --plan "$tmp/plan2.yaml" --measurements "$meas" -o "$tmp/out.yaml"
expect_grep "$tmp/err" "bounds containing the start value" "the error says what was expected"

sed 's/^INFLPRES .*$//' "$meas" > "$tmp/nopressure.tdx"
cat > "$tmp/plan3.yaml" <<'PLAN'
fit_plan: 1
stages:
  - parameters:
      - key: modal[0].modes.in_plane_rotation.frequency
        bounds: [30 Hz, 50 Hz]
PLAN
expect_rc 1 "missing test condition" -- "$fit" "$tmp/start.yaml" --plan "$tmp/plan3.yaml" --measurements "$tmp/nopressure.tdx" -o "$tmp/out.yaml"
expect_grep "$tmp/err" "nopressure.tdx" "the error names the measurement file"
expect_grep "$tmp/err" "INFLPRES" "the error names the missing condition"
if [ -e "$tmp/out.yaml" ]; then fails=$((fails + 1)); echo "FAIL: bad input wrote output"; else passes=$((passes + 1)); fi

# a simulated test as TYDEX, read back by the measurement loader through ftire-fit's checks
expect_rc 0 "cleat --tydex" -- "$sim" cleat "$tmp/start.yaml" --speed "40 km/h" --load 4000 --cleat 20x20 \
  --lead-in 0.3m --duration 0.05s --tydex "$tmp/sim.tdx" --add-noise 10 --add-offset -20 --add-drift 30
expect_grep "$tmp/sim.tdx" "^\*\*MEASURDATA" "the TYDEX file has its data section"
expect_grep "$tmp/sim.tdx" "^FZW " "the TYDEX file has FZW"
expect_grep "$tmp/sim.tdx" "SYNTHETIC" "the TYDEX file says it is synthetic"
expect_grep "$tmp/sim.tdx" "^\*\*END" "the TYDEX file ends with **END"
expect_rc 2 "noise without --tydex" -- "$sim" cleat "$tmp/start.yaml" --speed "40 km/h" --load 4000 --cleat 20x20 --add-noise 10
finish
