#!/usr/bin/env bash
# Data-parallel training throughput and quality (docs/performance.md, "Data-parallel training"):
# the recipe of the shipped denoiser's first member (docs/models.md, runs/j2) for EPOCHS epochs,
# trained by one process and by two ranks (one thread each, the same global batch of 32) over
# loopback, and, where this user may create network namespaces, by two ranks in two namespaces
# joined by a veth pair (each rank's Gloo traffic on its own interface). Prints steps/s, wall time
# and the best validation objective of each run.
# Usage: bash bench/ddp_training.sh [EPOCHS [STEPS]] (default 8 300; test.sh runs 1 3).
# Skips, saying so, without the shared data.
set -euo pipefail
cd "$(dirname "$0")/.."
epochs="${1:-8}"
steps="${2:-300}"
data="${MDN_DATA:-../shared/data}"
mdn="$PWD/build/release/mdn"
[ -d "$data/cmu" ] || { echo "ddp_training: skipped ($data/cmu is absent)"; exit 0; }
[[ "$("$mdn" methods)" == *mdn-denoiser* ]] || { echo "ddp_training: skipped (built without LibTorch)"; exit 0; }
work="$(mktemp -d)"
ns=""
cleanup() {
  if [ -n "$ns" ]; then ip netns del mdn_r0 2>/dev/null || true; ip netns del mdn_r1 2>/dev/null || true; fi
  [ -n "${MDN_KEEP:-}" ] || rm -rf "$work"
}
trap cleanup EXIT
recipe=(-q train-denoiser --data "$data/cmu" --arch bigru --layers 2 --batch 32 --steps "$steps" --epochs "$epochs" --sigma-draw log
  --sigma-max 0.25 --curriculum 0 --hidden 128 --base-sigma 1 --pos-loss mpjpe --w-pos 1 --noise gaussian --sigma-min 0.002 --w-acc 90
  --threads 1)
export OPENBLAS_NUM_THREADS=1 OMP_WAIT_POLICY=PASSIVE
port=$(/usr/bin/python3 -c "import socket; s=socket.socket(); s.bind(('127.0.0.1', 0)); print(s.getsockname()[1])")

report() {  # NAME MODEL SECONDS
  /usr/bin/python3 - "$1" "$2" "$3" "$epochs" "$steps" <<'PY'
import json, sys, os
name, model, secs, epochs, steps = sys.argv[1], sys.argv[2], float(sys.argv[3]), int(sys.argv[4]), int(sys.argv[5])
h = json.load(open(os.path.splitext(model)[0] + ".ckpt/history.json"))
best = min(h, key=lambda e: e["val_objective"])
print(f"ddp_training {name}: {epochs * steps / secs:.2f} steps/s, {secs:.0f} s for {epochs} x {steps} steps; best validation objective "
      f"{best['val_objective']:.6f} (epoch {best['epoch']}: mse {best['val_mse']:.6f}, mpjpe {best['val_mpjpe_mm']:.2f} mm, accel {best['val_accel']:.2f})")
PY
}
timed() { local t0=$EPOCHREALTIME; "$@"; /usr/bin/python3 -c "import sys; print(float(sys.argv[2]) - float(sys.argv[1]))" "$t0" "$EPOCHREALTIME"; }

s1=$(timed "$mdn" "${recipe[@]}" --out "$work/one.pt" | tail -1)
report "1 rank" "$work/one.pt" "$s1"
two() {
  "$mdn" "${recipe[@]}" --out "$work/two_r1.pt" --world-size 2 --rank 1 --master "127.0.0.1:$port" &
  "$mdn" "${recipe[@]}" --out "$work/two.pt" --world-size 2 --rank 0 --master "127.0.0.1:$port"
  wait $!
}
s2=$(timed two | tail -1)
report "2 ranks, loopback" "$work/two.pt" "$s2"

netns() {  # two namespaces joined by a veth pair; fails (and leaves nothing) where this user may not
  [ "$(id -u)" = 0 ] && command -v ip > /dev/null || return 1
  ns=1
  ip netns add mdn_r0 && ip netns add mdn_r1 && ip link add mdn_v0 type veth peer name mdn_v1 &&
    ip link set mdn_v0 netns mdn_r0 && ip link set mdn_v1 netns mdn_r1 &&
    ip -n mdn_r0 addr add 10.77.0.1/24 dev mdn_v0 && ip -n mdn_r1 addr add 10.77.0.2/24 dev mdn_v1 &&
    ip -n mdn_r0 link set mdn_v0 up && ip -n mdn_r1 link set mdn_v1 up && ip -n mdn_r0 link set lo up && ip -n mdn_r1 link set lo up
}
if netns 2> /dev/null; then
  apart() {
    GLOO_SOCKET_IFNAME=mdn_v1 ip netns exec mdn_r1 "$mdn" "${recipe[@]}" --out "$work/ns_r1.pt" --world-size 2 --rank 1 --master 10.77.0.1:29500 &
    GLOO_SOCKET_IFNAME=mdn_v0 ip netns exec mdn_r0 "$mdn" "${recipe[@]}" --out "$work/ns.pt" --world-size 2 --rank 0 --master 10.77.0.1:29500
    wait $!
  }
  s3=$(timed apart | tail -1)
  report "2 ranks, two network namespaces (veth)" "$work/ns.pt" "$s3"
else
  echo "ddp_training: two network namespaces: skipped (needs root and ip netns)"
fi
