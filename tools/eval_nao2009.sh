#!/usr/bin/env bash
# Issue 7's figures on the nao-2009 frames, from `build/activa perceive` itself (the Perception
# component through an Engine on the replay backend), calibrated from the dev split only:
#   [CALIBRATION=FILE] tools/eval_nao2009.sh [dev|eval|all]   (default: all; run from the repository root)
# dev: recall on frames with at least half the ball in view (labels-dev.tsv), balls on ball-free
# frames (red arms/feet), centre error against the labels in the 640-wide grid, whole blue goals
# with both posts. eval: the same against INDEX.tsv only (it has no labels, so no centre error);
# the eval split is reported, never tuned on. Exit 1 if the command fails.
set -euo pipefail
cd "$(dirname "$0")/.."
data=../shared/datasets/nao-2009
bin=build/activa
cal=${CALIBRATION:-primitives/vision/calibration/nao2009_lab.yaml}  # CALIBRATION=FILE: score another one
[[ -f $data/INDEX.tsv ]] || { echo "$data: no such dataset (it stays in the shared folder)" >&2; exit 1; }
[[ -x $bin ]] || { echo "$bin: not built (cmake --build build --target activa)" >&2; exit 1; }

# Scores the JSON lines on stdin against INDEX.tsv and labels-dev.tsv.
score=$(cat <<'EOF'
import csv, json, math, sys
split, index_path, labels_path = sys.argv[1:4]
index = {r["frame"]: r for r in csv.DictReader(open(index_path), delimiter="\t")}
labels = {r["frame"]: r for r in csv.DictReader(open(labels_path), delimiter="\t")}
ball_frames = found = free = false_balls = traps = trap_balls = goals = goals_found = 0
errs, notes = [], []
for line in sys.stdin:
    d = json.loads(line)
    name = d["frame"].rsplit(".", 1)[0]
    row = index[name]
    if "error" in d:
        notes.append(f"{name}: ERROR {d['error']}")
        continue
    ball = d["ball"]
    lab = labels.get(name)
    if row["ball"] == "yes":
        if lab and lab["ball_visible"] == "1" and lab["cut_by_border"] == "1":
            w = int(lab["x1"]) - int(lab["x0"]) + 1
            h = int(lab["y1"]) - int(lab["y0"]) + 1
            if h / w < 0.5:  # less than half the ball in view: not counted
                notes.append(f"{name}: less than half the ball in view, not counted")
                continue
        ball_frames += 1
        if ball["visible"]:
            found += 1
            if lab and lab["ball_visible"] == "1":  # x in the 640-wide frame = 2 x preview x (+0.5: pixel centres)
                e = math.hypot(ball["cx"] - (2 * float(lab["cx"]) + 0.5), ball["cy"] - float(lab["cy"]))
                errs.append(e)
                if e > 3: notes.append(f"{name}: centre {e:.2f} px from the label")
        else:
            notes.append(f"{name}: ball missed ({row['what_it_shows']})")
    else:
        free += 1
        trap = "arm" in row["what_it_shows"] or "foot" in row["what_it_shows"]
        traps += trap
        if ball["visible"]:
            false_balls += 1
            trap_balls += trap
            notes.append(f"{name}: ball reported on a ball-free frame ({row['what_it_shows']})")
    if row["blue_goal"] == "yes":
        goals += 1
        g = d["blue_goal"]
        if g["visible"] and g.get("posts"): goals_found += 1
        else: notes.append(f"{name}: whole blue goal not found with both posts")
pct = 100.0 * found / ball_frames if ball_frames else 0.0
print(f"{split}: ball recall {found}/{ball_frames} ({pct:.1f} %)")
print(f"{split}: ball on ball-free frames {false_balls}/{free} (red arm/foot frames {trap_balls}/{traps})")
if errs:
    print(f"{split}: ball centre error vs labels-dev.tsv (640-wide grid): mean {sum(errs)/len(errs):.2f} px, "
          f"max {max(errs):.2f} px, {sum(e <= 3 for e in errs)}/{len(errs)} within 3 px")
else:
    print(f"{split}: ball centre error: no labels for this split, not measurable")
print(f"{split}: whole blue goal found with both posts {goals_found}/{goals}")
for n in notes: print("  " + n)
EOF
)

splits=${1:-all}
[[ $splits == all ]] && splits="dev eval"
for split in $splits; do
  frames=$(awk -F'\t' -v s="$split" '$1 ~ /^bh2009_/ && $2 == s {print "'"$data"'/frames/" $1 ".yuyv"}' "$data/INDEX.tsv")
  echo "== $split: $bin perceive --calibration $cal --size 640x240 <$(echo "$frames" | wc -l) $split frames>"
  # shellcheck disable=SC2086
  "$bin" perceive --calibration "$cal" --size 640x240 $frames |
    python3 -c "$score" "$split" "$data/INDEX.tsv" "$data/labels-dev.tsv"
done
