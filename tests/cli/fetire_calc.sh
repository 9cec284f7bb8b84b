# fetire-calc info and modal on the shipped default design: exit codes, the JSON keys, the named
# modes, the ParaView files, and that bad input (design or command line) exits 1 writing nothing.
source "$(dirname "$0")/lib.bash"
calc="$FTIRE_BIN/fetire-calc"
design="$FTIRE_SOURCE_DIR/designs/205_55R16/design.yaml"
# a coarse mesh keeps modal under a few seconds (the default 72 x 25 takes ~3 s per run)
coarse=(--n-circ 48 --n-mer 17)

# expect_none PATH DESCRIPTION: nothing may have been written there
expect_none() {
  if [ -e "$1" ]; then fails=$((fails + 1)); echo "FAIL: $2: $1 was written"; else passes=$((passes + 1)); fi
}

# ---- info
expect_rc 0 "info on the default design" -- "$calc" info "$design" --json "$tmp/info.json"
expect_grep "$tmp/out" "72 x 25 (n_circ x n_mer)" "info prints the mesh size"
expect_grep "$tmp/out" "DOF       10152" "info prints the DOF"
expect_grep "$tmp/out" "belt_zenith" "info lists the regions"
expect_grep "$tmp/out" "A \[N/m\]" "info prints A with its unit"
expect_grep "$tmp/out" "D \[N m\]" "info prints D with its unit"
expect_grep "$tmp/out" "not carried" "info says what the shell does not carry"
expect_grep "$tmp/out" " L at the reference" "info prints the cavity volume in litres"
for key in '"dof": 10152' '"mass_kg"' '"cavity_volume_m3"' '"regions"' '"name": "bead"' '"nodes"' '"quads"' \
           '"a_n_per_m"' '"b_n"' '"d_nm"' '"n_circ": 72' '"n_mer": 25'; do
  expect_grep "$tmp/info.json" "$key" "info JSON has $key"
done
expect_rc 0 "info with a mesh override" -- "$calc" info "$design" "${coarse[@]}" --json "$tmp/info2.json"
expect_grep "$tmp/info2.json" '"n_circ": 48' "the override sets n_circ"
expect_grep "$tmp/info2.json" '"dof": 5616' "the override changes the DOF"
expect_rc 1 "a mesh too coarse to build" -- "$calc" info "$design" --n-mer 2

# ---- modal (unit string for the pressure; 12 eigenpairs are 7 distinct modes)
expect_rc 0 "modal on a coarse mesh" -- "$calc" modal "$design" "${coarse[@]}" --modes 12 --pressure "2.2 bar" \
  --json "$tmp/modal.json" --vtk "$tmp/vtk/new"
for key in '"dof": 5616' '"pressure_pa": 220000' '"gas_kappa": 1.4' '"modes"' '"index"' '"frequency_hz"' \
           '"damping_ratio"' '"wave_number"' '"plane": "in"' '"plane": "out"' '"multiplicity": 2' \
           '"plane_fraction"' '"wave_fraction"' '"inflation"' '"newton_iterations"' '"volume_m3"' \
           '"solve_time_s"'; do
  expect_grep "$tmp/modal.json" "$key" "modal JSON has $key"
done
for name in in_plane_rotation in_plane_translation out_of_plane_translation out_of_plane_rotation; do
  expect_grep "$tmp/modal.json" "\"name\": \"$name\"" "modal finds $name"
  expect_grep "$tmp/out" "$name" "the modal table lists $name"
done
expect_grep "$tmp/out" "f \[Hz\]" "the table has frequencies in Hz"
expect_grep "$tmp/err" "increment 2" "progress of the inflation on stderr"
expect_grep "$tmp/err" "distinct modes" "progress of the modal solve on stderr"
if grep -q "increment" "$tmp/out"; then fails=$((fails + 1)); echo "FAIL: progress on stdout"; else passes=$((passes + 1)); fi
# every .vtu the collection lists exists, and there is one per mode plus the inflated state
expect_grep "$tmp/vtk/new/modes.pvd" 'file="inflated.vtu"' "the collection lists the inflated mesh"
expect_grep "$tmp/vtk/new/modes.pvd" 'file="mode_07.vtu"' "the collection lists the last mode"
listed=$(grep -o 'file="[^"]*"' "$tmp/vtk/new/modes.pvd" | sed 's/file="\(.*\)"/\1/')
missing=0
for f in $listed; do [ -s "$tmp/vtk/new/$f" ] || missing=$((missing + 1)); done
if [ "$missing" = 0 ] && [ "$(echo "$listed" | wc -l)" = 8 ]; then passes=$((passes + 1)); else
  fails=$((fails + 1)); echo "FAIL: the .pvd lists $(echo "$listed" | wc -l) files, $missing missing"
fi
expect_grep "$tmp/vtk/new/mode_01.vtu" '<Piece NumberOfPoints="' "a mode file is an UnstructuredGrid"
expect_grep "$tmp/vtk/new/mode_01.vtu" 'Name="mode_shape"' "a mode file carries the shape"
stray=$(ls -A "$tmp/vtk/new" | grep -v '\.vtu$' | grep -v '^modes\.pvd$')
if [ -z "$stray" ]; then passes=$((passes + 1)); else fails=$((fails + 1)); echo "FAIL: stray files: $stray"; fi

# the two solution methods: the JSON says which ran, and the frequencies agree to the printed digits
expect_grep "$tmp/modal.json" '"method": "cyclic: 25 wave problems' "a uniform mesh is solved by wave numbers"
expect_rc 0 "modal --method lanczos" -- "$calc" modal "$design" "${coarse[@]}" --modes 12 --pressure "2.2 bar" \
  --method lanczos --json "$tmp/modal_lanczos.json"
expect_grep "$tmp/modal_lanczos.json" '"method": "Lanczos"' "--method lanczos solves the whole model"
freqs() { grep -o '"frequency_hz": [0-9.e+-]*' "$1" | sed 's/.*: //' | xargs printf '%.6f\n'; }
if [ "$(freqs "$tmp/modal.json")" = "$(freqs "$tmp/modal_lanczos.json")" ] && [ -n "$(freqs "$tmp/modal.json")" ]; then
  passes=$((passes + 1)); else fails=$((fails + 1)); echo "FAIL: cyclic and Lanczos frequencies differ"; fi
expect_rc 2 "--method unknown" -- "$calc" modal "$design" "${coarse[@]}" --method qr
# a graded circumferential mesh is not cyclic: auto takes Lanczos, --method cyclic is bad input
# (the copy in a designs/ folder beside templates/, where its template is looked up)
mkdir -p "$tmp/designs/graded" && ln -s "$FTIRE_SOURCE_DIR/templates" "$tmp/templates"
graded="$tmp/designs/graded/design.yaml"
sed 's/^  tread_nodes_per_quad: 4.*/&\n  grading: {factor: 2}/' "$design" > "$graded"
expect_rc 0 "modal on a graded mesh" -- "$calc" modal "$graded" "${coarse[@]}" --modes 6 --json "$tmp/graded.json"
expect_grep "$tmp/graded.json" '"method": "Lanczos"' "a graded mesh is solved by Lanczos"
expect_rc 1 "--method cyclic on a graded mesh" -- "$calc" modal "$graded" "${coarse[@]}" --method cyclic \
  --json "$tmp/graded_cyclic.json"
expect_grep "$tmp/err" "not cyclically symmetric" "--method cyclic says why it cannot"
expect_none "$tmp/graded_cyclic.json" "--method cyclic on a graded mesh"

# --quiet after the subcommand silences stderr
expect_rc 0 "modal --quiet" -- "$calc" modal "$design" "${coarse[@]}" --modes 4 --quiet
if [ -s "$tmp/err" ]; then fails=$((fails + 1)); echo "FAIL: --quiet printed on stderr"; else passes=$((passes + 1)); fi
expect_rc 0 "modal --help" -- "$calc" modal --help
expect_grep "$tmp/out" "multiplicity 2" "--help says pairs are listed once with multiplicity 2"

# ---- bad input: exit 1, nothing written
mkdir -p "$tmp/root/designs/bad" "$tmp/root/designs/notemplate"
ln -s "$FTIRE_SOURCE_DIR/templates" "$tmp/root/templates"
sed 's/^size: .*/size: "205\/55 R16 91V/' "$design" >"$tmp/root/designs/bad/design.yaml"  # unclosed quote
sed 's/^template: .*/template: no_such_template/' "$design" >"$tmp/root/designs/notemplate/design.yaml"
for d in bad notemplate; do
  for sub in info modal; do
    expect_rc 1 "$sub on a design with $d" -- "$calc" "$sub" "$tmp/root/designs/$d/design.yaml" \
      --json "$tmp/$d-$sub.json" $([ "$sub" = modal ] && echo --vtk "$tmp/$d-vtk")
    expect_grep "$tmp/err" "design.yaml:[0-9]" "the $d error names file and line"
    expect_none "$tmp/$d-$sub.json" "$sub on a design with $d"
    expect_none "$tmp/$d-vtk" "$sub on a design with $d"
  done
done
expect_rc 1 "a missing design file" -- "$calc" info "$tmp/no/such/design.yaml"
for p in -1 0 "2 kg" "2.5 bars"; do
  expect_rc 1 "--pressure '$p'" -- "$calc" modal "$design" "${coarse[@]}" --pressure "$p" --json "$tmp/p.json" \
    --vtk "$tmp/p-vtk"
  expect_grep "$tmp/err" "pressure" "the error about '$p' names the pressure"
  expect_none "$tmp/p.json" "--pressure '$p'"
  expect_none "$tmp/p-vtk" "--pressure '$p'"
done
# outputs never go over an input
cp "$design" "$tmp/copy.yaml"
expect_rc 1 "--json over the design" -- "$calc" info "$design" --json "$design"
if cmp -s "$design" "$tmp/copy.yaml"; then passes=$((passes + 1)); else fails=$((fails + 1)); echo "FAIL: design overwritten"; fi
expect_rc 2 "--modes 0" -- "$calc" modal "$design" --modes 0
touch "$tmp/a-file"
expect_rc 1 "--vtk naming a file" -- "$calc" modal "$design" "${coarse[@]}" --vtk "$tmp/a-file" --json "$tmp/v.json"
expect_none "$tmp/v.json" "--vtk naming a file"

finish
