#!/usr/bin/env bash
# Makes every committed result directory again with the build in build/, by the commands
# results/README.md gives for each, and prints each step's wall time. Usage:
#   scripts/regenerate_results.sh [STEP...]
# STEP: default book book-tm book-h2 baselines baselines-tm generated generated-tm generated-h2
# drill robustness surface pictures (all when none).
# Each directory is made afresh; runs.jsonl is left out of results/ (as committed) and kept
# under out/regenerate/ for inspection.
set -euo pipefail
cd "$(dirname "$0")/.."
BIN=build/pregrasp-bench
PY=/usr/bin/python3
OUT=out/regenerate
mkdir -p "$OUT"
steps=("$@")
[ ${#steps[@]} -eq 0 ] && steps=(default book book-tm book-h2 baselines baselines-tm generated generated-tm
  generated-h2 drill robustness surface pictures)

timed() {
  local name="$1"
  shift
  local t0=$SECONDS
  "$@"
  echo "regenerate: ${name}: $((SECONDS - t0)) s" >&2
}

# run NAME RESULT_DIR ARGS...: the run into RESULT_DIR (made afresh); its runs.jsonl is kept
# in out/regenerate/NAME.jsonl for the picture commands and removed from RESULT_DIR by
# finish once the analysis has read it.
run() {
  local name="$1" dest="$2"
  shift 2
  rm -rf "$dest"
  timed "$name" "$BIN" run "$@" --out "$dest"
}
finish() {
  local name="$1" dest="$2"
  mv "$dest/runs.jsonl" "$OUT/$name.jsonl"
  rm -f "$dest/.lock"
}

# results/robustness.md: H1 per point of every sweep made so far (robustness, surface), and the
# main runs of the book steps as the graspable surface's rows.
robustness_table() {
  local args=()
  for d in robustness robustness-tm surface surface-tm surface-generated surface-generated-tm; do
    [ -f "$OUT/$d/sweep.json" ] && args+=("$OUT/$d")
  done
  for run in book book-tm generated generated-tm; do
    [ -f "$OUT/$run.jsonl" ] && args+=(--runs "context.surface=graspable ($run)=$OUT/$run.jsonl")
  done
  "$PY" scripts/robustness.py "${args[@]}" --out results/robustness.md
}

analyze() {
  local dir="$1"
  shift
  "$PY" scripts/analyze.py "$dir" "$@"
  "$PY" scripts/plot.py "$dir" "$@"
}

for step in "${steps[@]}"; do
  case "$step" in
    default)
      run default results/default scenes/*.yaml
      finish default results/default
      ;;
    book)
      run book results/book scenes/book_*.yaml --config configs/book.yaml
      analyze results/book --h1-protocol single
      finish book results/book
      ;;
    book-tm)
      run book-tm results/book-tm scenes/book_*.yaml --config configs/book.yaml \
        --protocol time_matched --jobs 1
      analyze results/book-tm
      finish book-tm results/book-tm
      ;;
    book-h2)
      run book-h2 results/book-h2 scenes/book_*.yaml --config configs/book_h2.yaml \
        --protocol alpha_sweep
      analyze results/book-h2
      finish book-h2 results/book-h2
      ;;
    baselines)
      run baselines results/book-baselines scenes/book_*.yaml \
        --config configs/book_baselines.yaml --jobs 2
      "$PY" scripts/analyze.py results/book-baselines --h1-protocol single
      finish baselines results/book-baselines
      ;;
    baselines-tm)
      run baselines-tm results/book-baselines-tm scenes/book_*.yaml \
        --config configs/book_baselines.yaml --protocol time_matched --jobs 2
      "$PY" scripts/analyze.py results/book-baselines-tm
      finish baselines-tm results/book-baselines-tm
      ;;
    generated)
      # The generated benchmark set (scenes/generated/, scripts/generated_set.py), single
      # protocol: H1 with the scene as the unit.
      run generated results/book-generated scenes/generated/*.yaml --config configs/book.yaml
      analyze results/book-generated --h1-protocol single
      finish generated results/book-generated
      ;;
    generated-tm)
      # The same scenes, time-matched: every case's budget is its slowest first run, so the two
      # workers run two cases side by side on the two cores.
      run generated-tm results/book-generated-tm scenes/generated/*.yaml --config configs/book.yaml \
        --protocol time_matched --jobs 2
      analyze results/book-generated-tm
      finish generated-tm results/book-generated-tm
      ;;
    generated-h2)
      # H2 on the first 20 scenes of the set by name (the set's scenes are independent draws),
      # with the bundled sweep's configuration: 4 seeds, 5 alphas.
      mapfile -t first20 < <(ls scenes/generated/gen_*.yaml | head -n 20)
      run generated-h2 results/book-generated-h2 "${first20[@]}" --config configs/book_h2.yaml \
        --protocol alpha_sweep
      analyze results/book-generated-h2
      finish generated-h2 results/book-generated-h2
      ;;
    drill)
      for beta in beta_f beta_d; do
        run "drill-$beta" "results/drill/$beta" scenes/drill_*.yaml \
          --config "configs/drill_$beta.yaml"
        "$PY" scripts/plot_drill.py "results/drill/$beta"
        finish "drill-$beta" "results/drill/$beta"
      done
      ;;
    robustness)
      # H1 under the reach map's cell, the arm-aware lattice and the cost scale, both protocols
      # (results/README.md, "H1 robustness"); the sweeps' records stay in out/regenerate/.
      rm -rf "$OUT/robustness" "$OUT/robustness-tm"
      timed robustness "$BIN" sweep configs/h1_robustness.yaml --out "$OUT/robustness" --jobs 2 --quiet
      timed robustness-tm "$BIN" sweep configs/h1_robustness_tm.yaml --out "$OUT/robustness-tm" \
        --jobs 2 --quiet
      robustness_table
      ;;
    surface)
      # H1 under the two definitions of the constraint surface (graspable, the paper's reachable),
      # both protocols, on the bundled scenes and on the generated set.
      for s in surface surface-tm surface-generated surface-generated-tm; do
        rm -rf "$OUT/$s"
        timed "$s" "$BIN" sweep "configs/h1_${s//-/_}.yaml" --out "$OUT/$s" --jobs 2 --quiet
      done
      robustness_table
      ;;
    pictures)
      rm -rf "$OUT/pictures"
      timed pictures-book "$BIN" run scenes/book_*.yaml --config configs/book_pictures.yaml \
        --out "$OUT/pictures/book"
      timed pictures-drill "$BIN" run scenes/drill_0{1,4}.yaml \
        --config configs/drill_pictures.yaml --out "$OUT/pictures/drill"
      R="$PY scripts/render.py"
      F=results/figures
      P="$OUT/pictures"
      $R scene scenes/book_*.yaml --out $F/book_scenes.png
      $R costmap scenes/book_*.yaml --out $F/book_cost_maps.png
      $R push scenes/book_01.yaml --run "$P/book" --seed 0 --out $F/book_01_push.png
      $R push scenes/book_06.yaml --run "$P/book" --seed 1 --out $F/book_06_push.png
      $R grasps scenes/book_06.yaml --run "$P/book" --seed 1 --out $F/book_06_grasps.png
      $R arm scenes/book_06.yaml --run "$P/book" --seed 1 --out $F/book_06_arm.png
      $R arm scenes/drill_01.yaml --run "$P/drill" --seed 0 --out $F/drill_01_arm.png
      $R arm scenes/drill_04.yaml --run "$P/drill" --seed 0 --out $F/drill_04_arm.png
      $R scene scenes/drill_0*.yaml --out $F/drill_scenes.png
      $R drill results/drill/beta_f --out $F/drill_beta_f_sweep.png
      $R drill results/drill/beta_d --out $F/drill_beta_d_sweep.png
      ;;
    *)
      echo "regenerate_results.sh: unknown step $step" >&2
      exit 2
      ;;
  esac
done
