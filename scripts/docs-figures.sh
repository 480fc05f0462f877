#!/usr/bin/env bash
# Regenerates every figure in docs/images and every number the README and
# docs/ quote from the tool, by running the tool.
#
#   scripts/docs-figures.sh           rewrite docs/images/*.png and the generated blocks
#   scripts/docs-figures.sh --check   change nothing; fail (exit 1) if a figure or a
#                                     generated block differs from what the tool gives now
#
# A generated block in a Markdown file is everything between
#
#   <!-- generated: NAME (scripts/docs-figures.sh) -->
#   <!-- end generated -->
#
# and is the output of the generator gen_NAME below. Text outside the
# blocks is written by hand and must not quote the tool's numbers. Speed
# figures are measurements, not outputs: they are quoted from benchmark runs
# (build/bench/vic_bench) with their date and load, and are not checked here.
set -euo pipefail
cd "$(dirname "$0")/.."
root=$(pwd)

source scripts/check-option.sh
parse_check_option docs-figures 18 "$@"

build=${VIC_BUILD_DIR:-build}
launcher=()
command -v ccache >/dev/null && launcher=(-DCMAKE_CXX_COMPILER_LAUNCHER=ccache)
# An existing build (scripts/test.sh's, in CI) is reused as configured:
# configuring it again with other options would rebuild everything.
[ -f "$build/CMakeCache.txt" ] || cmake -S . -B "$build" -DCMAKE_BUILD_TYPE=Release "${launcher[@]}" >/dev/null
cmake --build "$build" -j"$(nproc)" --target vic >/dev/null
case "$build" in /*) ;; *) build="$root/$build" ;; esac
vic="$build/vic"

work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
mkdir -p "$work/blocks" "$work/images" "$work/run"

# Every generator runs in $work/run, writes its block to stdout and any
# figure into $work/images under the name it has in docs/images.
run() { (cd "$work/run" && "$vic" "$@"); }
# The same where a non-zero exit code is the expected answer (a violated
# schedule, a diverged run): the output is what the block quotes.
run_any() { run "$@" || true; }
image() { cp "$work/run/$1" "$work/images/$2"; }

# ---------------------------------------------------------------------------
# Generators. Each block is fenced as it appears in the Markdown.

# Five significant digits, as a person writes a margin (awk's %.5g), for
# every numeric field of a tab-separated line.
sig5() { awk -F'\t' -v OFS='\t' '{ for (i = 1; i <= NF; ++i) if ($i ~ /^-?[0-9.]+(e[-+]?[0-9]+)?$/) $i = sprintf("%.5g", $i); print }'; }

gen_paper_verify() {
  # The paper's Table 1 schedule on the paper's leg and gait, both condition
  # sets, eps = 0 (vic verify's defaults); exit code 1 (violated) is expected.
  local json
  json=$(run_any verify --conditions both --json)
  echo '| condition | verdict | decided by | worst margin (at t) | proven lower bound | where it fails |'
  echo '|---|---|---|---|---|---|'
  jq -r '.conditions[] | [.id, .formula, .verdict, .method, .samples,
      (.worst_margin // .lowest_sample_margin), (.worst_margin_time_s // .lowest_sample_time_s),
      (.margin_lower_bound // ""), .unit,
      ([.violated_intervals[] | "\(.[0]) \(.[1])"] | join(";"))] | @tsv' <<<"$json" |
    sig5 | awk -F'\t' '{
      verdict = $3; if (verdict ~ /violated/) verdict = "**" verdict "**"
      method = $4; if (method == "sampled") method = "sampled (" $5 " samples; lowest sample)"
      bound = ($8 == "") ? "" : ">= " $8 " " $9
      fails = ""
      n = split($10, iv, ";")
      for (k = 1; k <= n; ++k) {
        split(iv[k], e, " ")
        fails = fails (k > 1 ? ", " : "") sprintf("[%.4g, %.4g] s", e[1], e[2])
      }
      if (fails != "") fails = "**" fails "**"
      printf "| %s: %s | %s | %s | %s %s (%s s) | %s | %s |\n", $1, $2, verdict, method, $6, $9, $7, bound, fails
    }'
}

gen_paper_table_fit() {
  # The fit of the paper's sampled gain table (vic verify --table).
  run_any verify --table "$root/data/paper_gain_table.csv" --json |
    jq -r '.table | [.harmonics, .rows, .residual.H.rms, .residual.D.rms, .residual.K.rms] | @tsv' |
    awk -F'\t' '{ printf "The fit: %d harmonic(s) from %d rows, RMS residual %.2g kg in H, %.2g N s/m in D, %.2g N/m in K.\n", $1, $2, $3, $4, $5 }'
}

gen_paper_derivative_bounds() {
  # The Weyl path's derivative bounds: the condition's own series against term by term.
  run_any verify --conditions both --json | jq -r '.conditions[] | select(.id == "C4p" or .id == "C4") |
    [.id, .derivative_bound, .termwise_derivative_bound, .unit] | @tsv' |
    awk -F'\t' '{ printf "- %s: |dS/dt| <= %.4g %s/s from its own series, %.4g term by term (%.1f times looser)\n", $1, $2, $4, $3, $3 / $2 }'
}

gen_simulate_model() {
  echo '```'
  echo '$ vic model --theta=0,-0.6,1.2 --thetadot=0.5,0,1'
  run model --theta=0,-0.6,1.2 --thetadot=0.5,0,1
  echo '```'
}

gen_simulate_model_json() {
  # Four of the keys with every digit; the others are elided here, not in the output.
  echo '```json'
  echo '{'
  run model --theta=0,-0.6,1.2 --thetadot=0.5,0,1 --json |
    jq -r '. as $j | ["M", "Cqd", "G", "foot"][] | "  \"\(.)\": \($j[.] | tojson),"'
  echo '  ...'
  echo '}'
  echo '```'
}

gen_go1_armature() {
  # Go1's front-right leg from its URDF, without rotor inertia (as the URDF
  # states it) and with the reflected rotor inertia of its motors: rotor
  # 1.11842e-4 kg m^2, gear ratios 6, 6, 9 (theory.md, "Rotor inertia").
  cat >"$work/run/go1_rotors.yaml" <<EOF
urdf: $root/data/robots/go1/go1.urdf
foot_link: FR_foot
gear_ratio: [6, 6, 9]
rotor_inertia_kgm2: [1.11842e-4, 1.11842e-4, 1.11842e-4]
EOF
  echo '| leg | armature (kg m^2) | lambda(M_e) at theta = (0, 0.9, -1.8) rad (kg) | lambda(M_e) over the joint limits (kg) |'
  echo '|---|---|---|---|'
  local leg name out armature at range
  for leg in "$root/data/go1_leg.yaml:URDF as written" "$work/run/go1_rotors.yaml:with rotor inertia"; do
    name=${leg#*:}
    out=$(run model --leg "${leg%%:*}" --theta=0,0.9,-1.8)
    armature=$(grep -o 'armature [0-9.e-]*' <<<"$out" | awk '{ printf "%s%s", sep, $2; sep = ", " }')
    at=$(grep 'eigenvalues of M_e' <<<"$out" | sed 's/.*eigenvalues of M_e: \([^k]*\) kg.*/\1/')
    range=$(grep 'lambda(M_e) over the joint limits' <<<"$out" | sed 's/.*limits: \([^k]*\) kg.*/\1/')
    echo "| $name | $armature | $at | $range |"
  done
}

gen_paper_divergence() {
  # The paper's Table 1 schedule (H ~ 2.5e-4 kg, far below lambda_min(M_e))
  # with the paper's 0.3 N in stance, under what a real leg's controller has.
  echo '| controller | controller model | step | outcome |'
  echo '|---|---|---|---|'
  local rate scale dt out outcome model ctl n=0
  while IFS='|' read -r rate scale dt; do
    n=$((n + 1))
    cat >"$work/run/case$n.yaml" <<EOF
name: paper schedule, case $n
leg: $root/data/paper_leg.yaml
gait: $root/data/paper_gait.yaml
schedule: $root/data/paper_schedule.yaml
controller_model: {mass_scale: [$scale]}
environment: {kind: stance-force, stance_force_N: [0, 0, 0.3]}
controller: {rate_Hz: $rate, force_feedback: observer}
integration: {duration_s: 1.0, dt_s: $dt}
EOF
    out=$(run_any simulate "case$n.yaml" --out "case$n" --no-plots 2>&1)
    outcome=$(grep -o 'diverged at t = [0-9.e+-]* s' <<<"$out" || true)
    [ -z "$outcome" ] && outcome="completes 1 s, $(grep -o 'foot tracking error  rms [0-9.e+-]* mm' <<<"$out" | sed 's/foot tracking error  //')"
    model="exact"
    [ "$scale" != "1, 1, 1" ] && model="link masses x ($scale)"
    ctl="continuous"
    [ "$rate" != "0" ] && ctl="$rate Hz, zero-order hold"
    echo "| $ctl | $model | $dt s | $outcome |"
  done <<'CASES'
0|1, 1, 1|1.0e-4
0|1.1, 0.9, 1.1|1.0e-4
0|1.1, 0.9, 1.1|1.0e-5
0|1.2, 0.8, 1.2|1.0e-4
1000|1, 1, 1|1.0e-4
500|1, 1, 1|1.0e-4
CASES
}

gen_simulate_go1() {
  echo '```'
  run simulate "$root/data/go1_ground.yaml" --out go1_ground --no-plots 2>&1 | sed 's|^wrote .*/|wrote out/|'
  echo '```'
}

gen_readme_paper_figures() {
  run simulate --paper stance-force --out paper_stance_force >/dev/null
  image paper_stance_force_position.png paper_stance_force_position.png
  echo '![Foot position against desired, the paper'"'"'s 0.3 N in stance](docs/images/paper_stance_force_position.png)'
}

gen_design_results() {
  # The default problem's design (seed 1): each schedule's terms from
  # comparison.json (null = not measured), then the two ratios.
  run_any design --out design_results --quiet >/dev/null
  image design_results/schedule.png design_schedule.png
  image design_results/validation.png design_validation.png
  local json=$work/run/design_results/comparison.json
  echo '| schedule | certified | swing error, RMS | stance error along the ground, RMS | peak contact force | max joint torque | objective sqrt(J) |'
  echo '|---|---|---|---|---|---|---|'
  jq -r '.schedules[] | [.name, (if .certified then "yes" elif .name == "switched" then "no (not certifiable)" else "**no**" end),
      (.swing_rms_error_m // "null"), (.stance_tangential_rms_error_m // "null"), (.peak_contact_force_N // "null"),
      ([.max_torque_Nm[] | (. // "null")] | map(tostring) | join(" ")), (.objective // "null")] | @tsv' "$json" |
    awk -F'\t' '
      function mm(v) { return v == "null" ? "not measured" : sprintf("%.4f mm", 1e3 * v) }
      function n(v) { return v == "null" ? "not measured" : sprintf("%.3g N", v) }
      function nm(v,   t, k, out) {
        split(v, t, " "); out = ""
        for (k = 1; k <= 3; ++k) out = out (k > 1 ? ", " : "") (t[k] == "null" ? "-" : sprintf("%.3g", t[k]))
        return "[" out "] N m"
      }
      { printf "| %s | %s | %s | %s | %s | %s | %s |\n", $1, $2, mm($3), mm($4), n($5), nm($6), mm($7) }'
  jq -r '[(.ratio_designed_to_constant // "null"), (.ratio_designed_to_switched // "null")] | @tsv' "$json" |
    awk -F'\t' '
      function r(v) { return v == "null" ? "not measured" : sprintf("%.4f", v) }
      { printf "\nObjective ratios under the same limits: designed / constant %s, designed / switched %s.\n", r($1), r($2) }'
}

gen_leg_designs() {
  # vic design --leg on the shipped URDF legs (seed 1): certification and
  # the two objective ratios from comparison.json.
  echo '| leg | `--leg`, `--foot` | designed certified | designed / constant | designed / switched |'
  echo '|---|---|---|---|---|'
  local name urdf foot json
  while IFS=: read -r name urdf foot; do
    run_any design --leg "$root/data/robots/$urdf" --foot "$foot" --out "legs_$foot" --quiet --no-plots >/dev/null
    json=$work/run/legs_$foot/comparison.json
    jq -r --arg name "$name" --arg args "data/robots/$urdf, $foot" '[$name, $args,
        (if (.schedules[] | select(.name == "designed") | .certified) then "yes" else "**no**" end),
        (.ratio_designed_to_constant // "null"), (.ratio_designed_to_switched // "null")] | @tsv' "$json" |
      awk -F'\t' 'function r(v) { return v == "null" ? "not measured" : sprintf("%.4f", v) }
        { printf "| %s | %s | %s | %s | %s |\n", $1, $2, $3, r($4), r($5) }'
  done <<'LEGS'
the paper's leg:paper/paper_leg.urdf:foot
Unitree Go1, front left:go1/go1.urdf:FL_foot
Unitree Go1, front right:go1/go1.urdf:FR_foot
LEGS
}

gen_mujoco_check() {
  # The plant check against MuJoCo of the paper leg and the Go1 leg.
  echo '```'
  echo '$ vic model --theta=0,0.6,1.2 --check-mujoco | tail -6'
  run model --theta=0,0.6,1.2 --check-mujoco | tail -6
  echo '$ vic model --leg data/go1_leg.yaml --theta=0,-0.6,-1.2 --check-mujoco | tail -1'
  run model --leg "$root/data/go1_leg.yaml" --theta=0,-0.6,-1.2 --check-mujoco | tail -1
  echo '```'
}

gen_mujoco_engines() {
  # data/go1_ground.yaml on both engines, with its ground, without it
  # (free swing) and with 5 N in stance instead; every step recorded.
  echo '| environment | engine | steps | foot error, RMS | force estimate error, RMS | peak contact force | max joint torque |'
  echo '|---|---|---|---|---|---|---|'
  local kind engine out env
  for kind in free stance-force ground; do
    env="{kind: $kind}"
    [ "$kind" = stance-force ] && env="{kind: stance-force, stance_force_N: [0, 0, 5]}"
    # The file with its leg path made absolute, every step recorded and,
    # but for the ground, its environment block replaced.
    sed -e "s|^leg: go1_leg.yaml|leg: $root/data/go1_leg.yaml|" \
        -e "s|^  record_interval_s: .*|  record_interval_s: 0|" "$root/data/go1_ground.yaml" |
      awk -v env="$env" -v kind="$kind" '
        kind != "ground" && /^environment:/ { print "environment: " env; skip = 1; next }
        skip && /^[a-z]/ { skip = 0 }
        !skip { print }' >"$work/run/go1_$kind.yaml"
    for engine in vic mujoco; do
      out=$(run simulate "go1_$kind.yaml" --engine "$engine" --out "go1_${kind}_$engine" --no-plots 2>/dev/null)
      awk -v kind="$kind" -v engine="$engine" '
        /^simulated/ { steps = $8 }
        /foot tracking error/ { rms = $5 }
        /force estimate error/ { fe = $5; peak = $10 }
        /joint torque/ { tq = $4 }
        END { printf "| %s | %s | %s | %s mm | %s N | %s N | %s N m |\n", kind, engine, steps, rms, fe, peak, tq }' <<<"$out"
    done
  done
  # The ground again with MuJoCo's contact at larger impedances.
  for d in 0.9 0.99; do
    out=$(run simulate go1_ground.yaml --engine mujoco --mujoco-impedance "$d" --out "go1_ground_d$d" --no-plots 2>/dev/null)
    awk -v d="$d" '
      /^simulated/ { steps = $8 }
      /foot tracking error/ { rms = $5 }
      /force estimate error/ { fe = $5; peak = $10 }
      /joint torque/ { tq = $4 }
      END { printf "| ground | mujoco, d = %s | %s | %s mm | %s N | %s N | %s N m |\n", d, steps, rms, fe, peak, tq }' <<<"$out"
  done
}

gen_mujoco_design() {
  # The default problem's design (gen_design_results' run, seed 1): its
  # designed and constant schedules on the terrain scenario, both engines.
  # The scenario file is built from data/default_design.yaml: its leg and
  # gait, the 'changing terrain' entry without its weight, samples every ms.
  local d=$work/run/design_results sc=$work/run/terrain.yaml
  awk '
    /^[a-z_]+:/ { top = $1 }
    (top == "leg:" || top == "gait:") { print; next }
    top == "scenarios:" && /^  - name: changing terrain/ { take = 1; print "name: changing terrain"; next }
    take && /^  - / { take = 0 }
    take && /^    weight:/ { next }
    take && /^    / { print substr($0, 5) }
  ' "$root/data/default_design.yaml" >"$sc"
  echo "  record_interval_s: 1.0e-3" >>"$sc"
  echo '| schedule | engine | swing error, RMS | stance error along the ground, RMS | peak contact force | observer error, RMS |'
  echo '|---|---|---|---|---|---|'
  local family file engine
  for family in designed constant; do
    file=$d/schedule.yaml
    [ "$family" = constant ] && file=$d/constant_schedule.yaml
    { cat "$sc"; echo "schedule: $file"; } >"$work/run/terrain_$family.yaml"
    for engine in vic mujoco; do
      run simulate "terrain_$family.yaml" --engine "$engine" --out "terrain_${family}_$engine" --no-plots >/dev/null 2>&1
      awk -F, -v family="$family" -v engine="$engine" '
        /^#/ || /^t_s/ { next }
        {
          e2 = $8 * $8 + $9 * $9 + $10 * $10
          if ($27 == 1) { sw += e2; ns++ } else { st += $8 * $8 + $9 * $9; nt++ }
          f = sqrt($20 * $20 + $21 * $21 + $22 * $22); if (f > peak) peak = f
          o += ($20 - $23) ^ 2 + ($21 - $24) ^ 2 + ($22 - $25) ^ 2; n++
        }
        END { printf "| %s | %s | %.4f mm | %.4f mm | %.3g N | %.3g N |\n", family, engine,
              1e3 * sqrt(sw / ns), 1e3 * sqrt(st / nt), peak, sqrt(o / n) }' "$work/run/terrain_${family}_$engine.csv"
    done
  done
}

gen_mujoco_validation() {
  # The default problem without its body designed with validation.engines:
  # [vic, mujoco] (seed 1), at the engine's contact impedance and at MuJoCo's usual
  # d = 0.9: comparison.json's "engines" rows, then each engine's designed /
  # constant objective. The search is the same in both runs; only MuJoCo's
  # validation differs.
  echo '| schedule | engine | scenario | swing error, RMS | stance error along the ground, RMS | peak contact force | observer error, RMS | objective sqrt(J) |'
  echo '|---|---|---|---|---|---|---|---|'
  local d name extra ratios=""
  for d in default 0.9; do
    name=mujoco_validation_$d extra=""
    [ "$d" = default ] || extra=", mujoco_contact_impedance: $d"
    # Without its body: MuJoCo's engine holds the hip (no slider), and the
    # stance-force scenario then has its 0.3 N.
    { grep -v '^body:' "$root/data/default_design.yaml"; echo "validation: {engines: [vic, mujoco]$extra}"; } >"$work/run/$name.yaml"
    run_any design "$name.yaml" --out "$name" --quiet --no-plots >/dev/null
    jq -r --arg d "$d" '.engines[] | select($d == "default" or .engine == "mujoco") |
        [.schedule, .engine, (if .scenario == "" then "all" else .scenario end),
         (.swing_rms_error_m // "null"), (.stance_tangential_rms_error_m // "null"),
         (.peak_contact_force_N // "null"), (.observer_rms_error_N // "null"), (.objective // "null")] | @tsv' \
      "$work/run/$name/comparison.json" |
      awk -F'\t' -v d="$d" '
        function mm(v) { return v == "null" ? "not measured" : sprintf("%.4f mm", 1e3 * v) }
        function n(v) { return v == "null" ? "not measured" : sprintf("%.4g N", v) }
        { engine = ($2 == "mujoco" && d != "default") ? "mujoco, d = " d : $2
          printf "| %s | %s | %s | %s | %s | %s | %s | %s |\n", $1, engine, $3, mm($4), mm($5), n($6), n($7), mm($8) }'
    ratios+=$(jq -r --arg d "$d" '. as $c |
        def obj(e; s): [$c.engines[] | select(.engine == e and .schedule == s and .scenario == "") | .objective][0];
        [if $d == "default" then "vic", "mujoco" else "mujoco" end] | map(. as $e |
          (obj($e; "designed") / obj($e; "constant")) as $r |
          (if $e == "mujoco" and $d != "default" then "mujoco with d = " + $d else $e end) + ": " + ($r * 10000 | round / 10000 | tostring)) |
        join(", ")' "$work/run/$name/comparison.json")
    [ "$d" = default ] && ratios+=", "
  done
  echo
  echo "Objective ratios designed / constant: $ratios."
}

# ---------------------------------------------------------------------------
# Design studies: `vic design` (two threads, seeds 1-3) of the default
# problem or of a copy with one change each. A variant's sed must change the
# file, so a changed default stops the script instead of silently rerunning
# the default.
variant() { # NAME SED-EXPRESSION...: writes $work/run/NAME.yaml
  local name=$1 base=$root/data/default_design.yaml
  shift
  local args=(-e '')
  for e in "$@"; do args+=(-e "$e"); done
  sed "${args[@]}" "$base" >"$work/run/$name.yaml"
  if [ $# -gt 0 ] && cmp -s "$base" "$work/run/$name.yaml"; then
    echo "docs-figures: the variant '$name' changed nothing in data/default_design.yaml" >&2
    exit 2
  fi
}
study_runs=0
# design_seeds_row LABEL PROBLEM: one row over seeds 1, 2 and 3, since a
# budget-limited search's path is decided by round-off and one seed's
# result can sit anywhere in their scatter: | LABEL | designed / constant
# for each seed | its median | designed / switched, median | simulations,
# mean | tightening rounds, most |.
design_seeds_row() {
  local label=$1 problem=$2 seed dir tsv=""
  for seed in 1 2 3; do
    study_runs=$((study_runs + 1))
    dir=study$study_runs
    run_any design "$problem" --seed "$seed" --threads 2 --quiet --no-plots --out "$dir" >/dev/null 2>&1
    local cmp=$work/run/$dir/comparison.json cert=$work/run/$dir/certificate.json
    if [ ! -f "$cmp" ]; then
      echo "| $label | seed $seed: none feasible | | | | |"
      return
    fi
    tsv+=$(jq -r --slurpfile c "$cert" '
        [(.ratio_designed_to_constant // "null"), (.ratio_designed_to_switched // "null"),
         $c[0].design.simulations, $c[0].design.designed.tightening_rounds] | map(tostring) | @tsv' "$cmp")$'\n'
  done
  printf '%s' "$tsv" | awk -F'\t' -v label="$label" '
      function r(v) { return v == "null" ? "not measured" : sprintf("%.4f", v) }
      function median3(a, b, c) { return (a - b) * (b - c) >= 0 ? b : ((b - a) * (a - c) >= 0 ? a : c) }
      { dc[NR] = $1; ds[NR] = $2; sims += $3; if ($4 > rounds) rounds = $4 }
      END {
        med_dc = (dc[1] == "null" || dc[2] == "null" || dc[3] == "null") ? "null" : median3(dc[1], dc[2], dc[3])
        med_ds = (ds[1] == "null" || ds[2] == "null" || ds[3] == "null") ? "null" : median3(ds[1], ds[2], ds[3])
        printf "| %s | %s, %s, %s | %s | %s | %.0f | %d |\n", label, r(dc[1]), r(dc[2]), r(dc[3]),
               r(med_dc), r(med_ds), sims / NR, rounds }'
}
seeds_header() {
  echo '| problem | designed / constant, seeds 1, 2, 3 | median | designed / switched, median | simulations, mean | tightening rounds, most |'
  echo '|---|---|---|---|---|---|'
}

gen_design_search_choices() {
  variant default
  variant unscreened 's/^  gradient_evaluations: 25 /  gradient_evaluations: 30 /' \
    's/^  screening_evaluations: 5 /  screening_evaluations: 0 /' 's/^  best_point_restarts: 2 /  best_point_restarts: 1 /'
  variant slsqp 's/^  gradient_method: ccsaq /  gradient_method: slsqp /'
  variant mma 's/^  gradient_method: ccsaq /  gradient_method: mma /'
  variant step2ms 's/^  design_dt_s: 1.0e-3 /  design_dt_s: 2.0e-3 /'
  seeds_header
  design_seeds_row "the default (CCSAQ; screen 5, 25 a stage, 2 restarts)" default.yaml
  design_seeds_row "no screen, 30 a stage, 1 restart" unscreened.yaml
  design_seeds_row "SLSQP" slsqp.yaml
  design_seeds_row "MMA" mma.yaml
  design_seeds_row "a 2 ms search step" step2ms.yaml
}

gen_design_family_options() {
  variant default
  variant h2 's/^  harmonics: 4$/  harmonics: 2/'
  variant h6 's/^  harmonics: 4$/  harmonics: 6/'
  variant full 's/^  structure: diagonal$/  structure: full/'
  seeds_header
  design_seeds_row "2 harmonics, diagonal (46 variables)" h2.yaml
  design_seeds_row "4 harmonics, diagonal (82 variables, the default)" default.yaml
  design_seeds_row "6 harmonics, diagonal (118 variables)" h6.yaml
  design_seeds_row "4 harmonics, full (163 variables)" full.yaml
}

gen_design_ratio_limits() {
  variant default
  variant torque 's/^  torque_limit_Nm: \[15, 15, 15\]/  torque_limit_Nm: [30, 30, 30]/'
  variant rate 's/^      rate_Hz: 500\b/      rate_Hz: 1000/'
  variant stiffness 's/^  K_N_per_m: \[10, 20000\]/  K_N_per_m: [10, 80000]/'
  variant lowered 's/height_m: -0.467}/height_m: -0.487}/' 's/height_m: -0.462}/height_m: -0.482}/' \
    's/height_m: -0.477}/height_m: -0.485}/'
  variant unpriced 's/^  contact_force_weight_m2_per_N2: 1.0e-8$/  contact_force_weight_m2_per_N2: 0/'
  seeds_header
  design_seeds_row "none" default.yaml
  design_seeds_row "actuators of 30 N m instead of 15" torque.yaml
  design_seeds_row "control at 1 kHz instead of 500 Hz" rate.yaml
  design_seeds_row "stiffness box up to 80000 N/m instead of 20000" stiffness.yaml
  design_seeds_row "terrain at or below the desired stance height" lowered.yaml
  design_seeds_row "no contact-force term in the objective" unpriced.yaml
}

gen_design_pareto() {
  # The sweep's points per family from pareto.csv: the limit, then the
  # swing error and the measured peak force of each family's point.
  run_any design --pareto 8 --threads 2 --quiet --out pareto8 >/dev/null 2>&1
  image pareto8/pareto.png design_pareto.png
  echo '| force limit | designed (certified) | constant | switched (not certifiable) |'
  echo '|---|---|---|---|'
  awk -F, '!/^#/ && $1 != "force_limit_N" {
      key = $1; if (!(key in seen)) { seen[key] = 1; order[++n] = key }
      cell = ($4 == "") ? "none feasible" : sprintf("%.2f mm at %.0f N", 1e3 * $4, $6)
      if ($2 == "designed" && $4 != "" && $3 != 1) cell = cell " (not certified)"
      v[key, $2] = cell
    }
    END { for (i = 1; i <= n; ++i) { k = order[i]
            printf "| %.0f N | %s | %s | %s |\n", k, v[k, "designed"], v[k, "constant"], v[k, "switched"] } }' \
    "$work/run/pareto8/pareto.csv"
}

generators=(paper_verify paper_table_fit paper_derivative_bounds simulate_model simulate_model_json simulate_go1 go1_armature readme_paper_figures paper_divergence design_results
  mujoco_check mujoco_engines mujoco_design mujoco_validation design_search_choices design_family_options design_ratio_limits design_pareto leg_designs)

for g in "${generators[@]}"; do
  "gen_$g" >"$work/blocks/$g.md"
done

# ---------------------------------------------------------------------------
# Splice the blocks into the Markdown files (or compare them).

status=0
mapfile -t docs < <(git ls-files '*.md')
for f in "${docs[@]}"; do
  out="$work/spliced"
  awk -v blocks="$work/blocks" -v file="$f" '
    /^<!-- generated: [a-z0-9_]+ \(scripts\/docs-figures\.sh\) -->$/ {
      print
      name = $3
      path = blocks "/" name ".md"
      if ((getline line < path) < 0) {
        printf "docs-figures: %s: no generator named %s\n", file, name > "/dev/stderr"
        bad = 1
      } else {
        print line
        while ((getline line < path) > 0) print line
      }
      close(path)
      skipping = 1
      next
    }
    /^<!-- end generated -->$/ { skipping = 0 }
    !skipping { print }
    END { if (skipping) { printf "docs-figures: %s: a generated block has no end marker\n", file > "/dev/stderr"; bad = 1 }
          exit bad }
  ' "$f" >"$out" || status=2
  if ! cmp -s "$f" "$out"; then
    if $check; then
      echo "docs-figures: $f quotes numbers the tool no longer prints:" >&2
      diff -u "$f" "$out" | sed 's/^/  /' >&2 || true
      status=1
    else
      cp "$out" "$f"
      echo "docs-figures: updated $f"
    fi
  fi
done

for img in "$work"/images/*.png; do
  name=$(basename "$img")
  if ! cmp -s "$img" "docs/images/$name"; then
    if $check; then
      echo "docs-figures: docs/images/$name differs from what the tool draws now" >&2
      status=1
    else
      cp "$img" "docs/images/$name"
      echo "docs-figures: updated docs/images/$name"
    fi
  fi
done

if $check && [ $status -eq 0 ]; then echo "docs-figures: every generated block and figure is current"; fi
exit $status
