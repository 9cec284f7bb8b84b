# ftire-sim static, cleat, sweep and run on the shipped default tire (hand-parameterized internal data): the
# table, JSON and CSV of a small flat case and a short cleat run; bad input exits 1 and writes
# nothing; TYDEX output is not there yet (exit 2).
source "$(dirname "$0")/lib.bash"
sim="$FTIRE_BIN/ftire-sim"
tire="$FTIRE_SOURCE_DIR/designs/205_55R16/ftire.yaml"

expect_none() {
  if [ -e "$1" ]; then fails=$((fails + 1)); echo "FAIL: $2: $1 was written"; else passes=$((passes + 1)); fi
}

# ---- static flat, deflection control
expect_rc 0 "static flat" -- "$sim" static "$tire" --case flat --deflection "10 mm" --steps 2 \
  --json "$tmp/flat.json" --csv "$tmp/flat.csv"
expect_grep "$tmp/out" "FTire/static" "the table names the model"
expect_grep "$tmp/out" "C-axis" "the table states its axis system"
expect_grep "$tmp/out" "^    2   10.000" "the second step is at 10 mm"
for key in '"case": "flat"' '"dof": 500' '"pressure_pa": 250000' '"steps"' '"deflection_m": 0.01' '"fx_n"' \
           '"fz_n"' '"mz_nm"' '"displacement_m"' '"contact_area_m2"' '"footprint_length_m"' \
           '"footprint_width_m"' '"peak_pressure_pa"' '"solve_time_s"'; do
  expect_grep "$tmp/flat.json" "$key" "static JSON has $key"
done
expect_grep "$tmp/flat.csv" "^step \[-\],tangential \[-\],deflection \[m\],fx \[N\]" "the CSV header has names and units"

# ---- static lateral, load control: the tangential stage is there and Fy follows the road
expect_rc 0 "static lateral" -- "$sim" static "$tire" --case lateral --load 3000 --steps 2 --tangential-steps 2 \
  --json "$tmp/lat.json"
expect_grep "$tmp/lat.json" '"stage": "tangential"' "lateral has a tangential stage"
expect_grep "$tmp/out" "travel \[mm\]" "the table has the travel"

# ---- bad input: exit 1, nothing written
expect_rc 1 "unknown case" -- "$sim" static "$tire" --case bogus --json "$tmp/bad1.json"
expect_grep "$tmp/err" "expected one of flat" "the error lists the cases"
expect_none "$tmp/bad1.json" "unknown case"
expect_rc 1 "deflection and load" -- "$sim" static "$tire" --case flat --deflection 0.01 --load 3000 --json "$tmp/bad2.json"
expect_none "$tmp/bad2.json" "deflection and load"
expect_rc 1 "camber without case" -- "$sim" static "$tire" --case flat --camber "2 deg" --json "$tmp/bad3.json"
expect_none "$tmp/bad3.json" "camber on flat"
# hand-set internal data without the belt values: exit 1 naming the missing value, the file untouched
cp "$FTIRE_SOURCE_DIR/tests/data/tire/full.yaml" "$tmp/full.yaml"
expect_rc 1 "no usable basic data" -- "$sim" static "$tmp/full.yaml" --case flat --json "$tmp/bad4.json"
expect_grep "$tmp/err" "preprocessed.internal.belt_radius_m" "the error names the missing value"
expect_none "$tmp/bad4.json" "no usable basic data"
if cmp -s "$tmp/full.yaml" "$FTIRE_SOURCE_DIR/tests/data/tire/full.yaml"; then passes=$((passes + 1)); else
  fails=$((fails + 1)); echo "FAIL: full.yaml was modified"; fi
expect_rc 1 "output over input" -- "$sim" static "$tire" --case flat --json "$tire"

# ---- cleat: a short run
expect_rc 0 "cleat" -- "$sim" cleat "$tire" --speed "30 km/h" --load "3000 N" --cleat 20x10 --duration "0.02 s" \
  --json "$tmp/cleat.json" --csv "$tmp/cleat.csv"
for key in '"real_time_factor"' '"simulated_time_s"' '"cpu_time_s"' '"belt_segments": 100' '"contact_elements"' \
           '"channels"' '"time_s"' '"fx_n"' '"fz_n"' '"axle_height_m"'; do
  expect_grep "$tmp/cleat.json" "$key" "cleat JSON has $key"
done
expect_grep "$tmp/cleat.csv" "^time \[s\],x \[m\],fx \[N\]" "the cleat CSV header"
expect_grep "$tmp/out" "preload Fz 3000.0 N" "the preload is met"
expect_rc 1 "bad rig" -- "$sim" cleat "$tire" --speed 10 --load 3000 --cleat 20x10 --rig moon --json "$tmp/bad5.json"
expect_none "$tmp/bad5.json" "bad rig"
expect_rc 1 "load and axle height" -- "$sim" cleat "$tire" --speed 10 --load 3000 --axle-height 0.3 --cleat 20x10 \
  --json "$tmp/bad6.json"
expect_none "$tmp/bad6.json" "load and axle height"
expect_rc 1 "not a cleat" -- "$sim" cleat "$tire" --speed 10 --load 3000 --cleat "$tmp/none.yaml" --json "$tmp/bad7.json"
expect_none "$tmp/bad7.json" "not a cleat"
# synthetic errors need the TYDEX output; bad input writes no TYDEX file
expect_rc 2 "noise without tydex" -- "$sim" cleat "$tire" --speed 10 --load 3000 --cleat 20x10 --add-noise 5
expect_rc 1 "tydex with a bad offset" -- "$sim" cleat "$tire" --speed 10 --load 3000 --cleat 20x10 --tydex "$tmp/t.tdx" --add-offset 3parsecs
expect_none "$tmp/t.tdx" "tydex"

# ---- sweep: one side-force point (free rolling found first), JSON keys; bad kind exits 1
expect_rc 0 "sweep" -- "$sim" sweep "$tire" --kind side-force --load 3000 --speed 10 --range=2deg:2deg:1deg \
  --json "$tmp/sweep.json" --csv "$tmp/sweep.csv"
for key in '"kind": "side-force"' '"slip_angle_rad"' '"fy_n"' '"mz_nm"' '"rolling_radius_m"'; do
  expect_grep "$tmp/sweep.json" "$key" "sweep JSON has $key"
done
expect_grep "$tmp/out" "tan(alpha) = -v_y / v_x" "the sweep states its slip-angle convention"
expect_rc 1 "bad sweep kind" -- "$sim" sweep "$tire" --kind sideways --load 3000 --speed 10 --json "$tmp/bad8.json"
expect_none "$tmp/bad8.json" "bad sweep kind"
expect_rc 1 "bad range" -- "$sim" sweep "$tire" --kind mu-slip --load 3000 --speed 10 --range 0.1:0.2 --json "$tmp/bad9.json"
expect_none "$tmp/bad9.json" "bad range"

# ---- run: the shipped scenario (shortened), channels; a bad scenario exits 1
sed 's/^duration: .*/duration: 0.01 s/' "$FTIRE_SOURCE_DIR/designs/205_55R16/scenarios/cleat.yaml" > "$tmp/short.yaml"
expect_rc 0 "run" -- "$sim" run "$tire" --scenario "$tmp/short.yaml" --json "$tmp/run.json" --csv "$tmp/run.csv"
for key in '"channels"' '"time_s"' '"fz_n"' '"pressure_pa"' '"real_time_factor"'; do
  expect_grep "$tmp/run.json" "$key" "run JSON has $key"
done
expect_grep "$tmp/run.csv" "^time \[s\],x \[m\],fx \[N\]" "the run CSV header"
printf 'duration: 1 s\nrim: {time: [0, 1], x: [0, 1], z: [0.3, 0.3], spin_rate: [0, 0]}\ncolour: red\n' > "$tmp/bad.yaml"
expect_rc 1 "bad scenario" -- "$sim" run "$tire" --scenario "$tmp/bad.yaml" --json "$tmp/bad10.json"
expect_grep "$tmp/err" "colour" "the error names the unknown key"
expect_none "$tmp/bad10.json" "bad scenario"
finish
