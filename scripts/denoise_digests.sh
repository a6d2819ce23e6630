#!/usr/bin/env bash
# Prints, for every method on three shared clips, the exit code and the SHA-256 of what
# `mdn denoise` writes: the table tests/cli/denoise_identity_test.cpp checks the binary against.
# It was written once by the binary before the core redesign (issue 14), its Bandai rows once more
# when Bandai's Hips became the motion root (issue 15), and the rows of the fixed-rate methods on
# the two 120 fps clips once more when those came to read every phase of a faster clip (issue 15,
# 18 rows), and the One-Euro rows once more when a streaming method's offline run came to hold
# each joint it chooses until it moves, as its stream does (issue 17, 6 rows); rerunning it with a
# later binary shows what changed. Usage: scripts/denoise_digests.sh MDN_BINARY [DATA] > table.tsv
# The CPU kernels of OpenBLAS and ATen are pinned (AVX2), so that learned methods give the same
# bytes on any x86-64 machine that has AVX2 and FMA.
set -uo pipefail
MDN=${1:?usage: denoise_digests.sh MDN_BINARY [DATA]}
DATA=${2:-${MDN_DATA:-$(dirname "$0")/../../shared/data}}
export OPENBLAS_CORETYPE=Haswell ATEN_CPU_CAPABILITY=avx2 OMP_WAIT_POLICY=PASSIVE
MODELS=$(cd "$(dirname "$0")/../models" && pwd)
tmp=$(mktemp -d); trap 'rm -rf "$tmp"' EXIT
methods="noisy keyframe-nearest keyframe-linear keyframe-quadratic keyframe-cubic gaussian savgol butterworth one-euro
laplacian-adam laplacian latent-interp-nearest latent-interp-linear latent-interp-quadratic latent-interp-cubic latent-descent
sinusoid-dict mdn-denoiser lstm-sinusoid neural gaussian:sigma=3:--keep-root one-euro:min_cutoff=1:beta=0.3:--keep-root"
for clip in cmu/08/08_01.bvh other/threejs/pirouette.bvh other/bandai_namco/dataset-1_walk_normal_001.bvh; do
  for m in $methods; do
    args=(--method "${m%%:--*}")
    [[ $m == *:--keep-root ]] && args+=(--keep-root)
    [[ $m == neural ]] && args+=(--model "$MODELS/lstm-sinusoid.pt")
    out="$tmp/out.bvh"; rm -f "$out"
    "$MDN" -q denoise "$DATA/$clip" "$out" "${args[@]}" 2>/dev/null; rc=$?
    digest=$([ -f "$out" ] && sha256sum "$out" | cut -c1-64 || echo -)
    printf '%s\t%s\t%s\t%s\n' "$clip" "${args[*]/$MODELS/models}" "$rc" "$digest"
  done
done
