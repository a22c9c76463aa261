#!/usr/bin/env bash
# Renders the default view of each shipped recording into docs/img/ (docs/viewer.md): the
# validate cases one recording each, the load reversal run, the torque-and-drag example and
# the rig comparison, a stick-slip map and a rig design study, each opened in the pinned viewer (rerun 0.36.3) under a virtual display
# and saved as a screenshot. Needs `rerun` on PATH (pip install rerun-sdk==0.36.3), Xvfb and
# a Vulkan driver (Debian: xvfb mesa-vulkan-drivers, lavapipe renders on the CPU) and
# Python's Pillow (the viewer renders at twice the window size; the PNGs are halved and
# reduced to a 256-colour palette, a few hundred kB each).
# Usage: docs/img/render.sh [BINARY]   (default target/debug/rackdrill)
set -euo pipefail
cd "$(dirname "$0")/../.."
bin=${1:-target/debug/rackdrill}
out=docs/img
work=$(mktemp -d)
display=${DISPLAY_NUM:-:99}
port=9877
Xvfb "$display" -screen 0 1600x1000x24 >/dev/null 2>&1 &
xvfb=$!
trap 'kill "$xvfb"; rm -rf "$work"' EXIT
sleep 2

# shot NAME: the recording $work/NAME.rrd to $out/NAME.png. The viewer exits with 102 once the
# screenshot is written. It takes the screenshot after a fixed number of frames: on a loaded
# machine a large recording may not have loaded by then (empty plots); look at the PNGs and run
# the script again if so. The viewer's offscreen harness has its own pointer, which can leave
# a hover tooltip in the picture.
shot() {
  local rc=0
  DISPLAY=$display timeout 300 rerun "$work/$1.rrd" --port "$port" --persist-state false --window-size 1600x1000 \
    --screenshot-to "$work/$1.png" >/dev/null 2>&1 || rc=$?
  if [ "$rc" -ne 102 ] && [ "$rc" -ne 0 ]; then
    echo "rerun exited with $rc on $1.rrd"; exit 1
  fi
  python3 -c 'import sys; from PIL import Image
im = Image.open(sys.argv[1]).convert("RGB").resize((1600, 1000), Image.LANCZOS)
im.quantize(256).save(sys.argv[2], optimize=True)' "$work/$1.png" "$out/$1.png"
  echo "$out/$1.png ($(du -k "$out/$1.png" | cut -f1) kB)"
}

# The validate cases are logged at 20 Hz (--rerun-rate): at their full 100 to 200 Hz, with the 3D
# string, the viewer had not loaded the larger cases when it took the screenshot (empty plots).
for case in derrick tripping_out paper_tripping drilling_start load_reversal; do
  "$bin" validate --case "$case" --rerun "save=$work/validate_$case.rrd" --rerun-rate 20 >/dev/null \
    || [ $? -eq 1 ]
  shot "validate_$case"
done
"$bin" run assets/scenarios/load_reversal.toml --model both \
  --rerun "save=$work/run_load_reversal.rrd" >/dev/null
shot run_load_reversal
"$bin" torque-drag --survey assets/wells/example_survey.csv --string assets/wells/example_string.toml \
  --wob 250000 --tob 8000 --rerun "save=$work/torque_drag.rrd" >/dev/null
shot torque_drag
"$bin" torque-drag --profile assets/wells/horizontal_profile.toml --string assets/wells/horizontal_string.toml \
  --model prototype --rerun "save=$work/string3d.rrd" >/dev/null
shot string3d
"$bin" compare-rigs --rerun "save=$work/compare_rigs.rrd" >/dev/null
shot compare_rigs
# The three-pinion rig's URDF through Rerun's own URDF loader (docs/urdf.md, "Viewing"), framed on
# its pinions, the collision geometry hidden.
python3 - "$work/urdf_three_pinions.rrd" <<'PY'
import sys
import rerun as rr
import rerun.blueprint as rrb
rr.init("urdf_three_pinions", spawn=False)
rr.save(sys.argv[1])
rr.log_file_from_path("urdf/three_pinions/rig.urdf")
eye = rrb.EyeControls3D(position=[4, 5, 17], look_target=[0, 0, 15.5], eye_up=[0, 0, 1])
view = rrb.Spatial3DView(origin="/", contents=["+ /**", "- /rackdrill_rig/collision_geometries/**"], eye_controls=eye)
rr.send_blueprint(rrb.Blueprint(view, collapse_panels=True))
PY
shot urdf_three_pinions
"$bin" sweep assets/scenarios/vertical_stick_slip.toml --speeds 4:30:8 --wobs 50000:150000:4 \
  --duration 30 --out "$work/map.csv" --rerun "save=$work/sweep.rrd" >/dev/null
shot sweep
# A rig design study: two keys of the tripping scenario on the analytical model (docs/scale-out.md).
"$bin" sweep assets/scenarios/tripping_out.toml --set rig.engaged_motors=4:8:3 \
  --set operation.hoisting_speed=0.2:0.6:5 --duration 20 --out "$work/rig.csv" \
  --rerun "save=$work/sweep_rig.rrd" >/dev/null
shot sweep_rig
