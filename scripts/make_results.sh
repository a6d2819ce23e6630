#!/usr/bin/env bash
# Regenerates docs/results.md: every table is written by `mdn eval --markdown` (nothing typed).
# Usage: scripts/make_results.sh [--with-latent] [--only PART,...]
#   parts: cmu bandai cross unseen seams feet keypoints streaming latent bandai_latent (default: all but the last two;
#   --with-latent adds them, about 20 minutes). docs/results.md is always assembled from every
#   table file there is, so one part can be measured again without the others.
set -euo pipefail
cd "$(dirname "$0")/.."
data="${MDN_DATA:-../shared/data}/cmu"
bandai="${MDN_DATA:-../shared/data}/bandai"
parts="cmu bandai cross unseen seams feet keypoints streaming"
while [ $# -gt 0 ]; do
  case "$1" in
    --with-latent) parts="$parts latent bandai_latent" ;;
    --only) parts="${2//,/ }"; shift ;;
    *) echo "make_results.sh: unknown argument '$1'" >&2; exit 2 ;;
  esac
  shift
done
want() { [[ " $parts " == *" $1 "* ]]; }
# The skeleton-agnostic model's rows, where it ships; the cross-dataset models, where they are.
agnostic=""
[ -f models/mdn-agnostic.pt ] && agnostic=",mdn-agnostic"
mdn=./build/release/mdn
out=docs/results
mkdir -p "$out"
classical=noisy,keyframe-linear,gaussian:sigma=2,gaussian,savgol,butterworth,one-euro,laplacian
if want cmu; then
  "$mdn" -q eval --data "$data" --protocol paper --methods "$classical,lstm-sinusoid,mdn-denoiser$agnostic" --markdown "$out/paper.md" > /dev/null
  "$mdn" -q eval --data "$data" --protocol extended --methods "noisy,gaussian,savgol,butterworth,one-euro,laplacian,mdn-denoiser$agnostic" \
    --markdown "$out/extended.md" > /dev/null
  "$mdn" -q eval --data "$data" --protocol extended --split validation --methods "noisy,gaussian,savgol,butterworth,one-euro,laplacian,mdn-denoiser$agnostic" \
    --markdown "$out/extended_validation.md" > /dev/null
fi
if want bandai; then
  "$mdn" -q eval --data "$bandai" --protocol paper --methods "noisy,keyframe-linear,gaussian,savgol,butterworth,one-euro,laplacian$agnostic" \
    --markdown "$out/bandai_paper.md" > /dev/null
  "$mdn" -q eval --data "$bandai" --protocol extended --methods "noisy,gaussian,savgol,butterworth,one-euro,laplacian$agnostic" \
    --markdown "$out/bandai_extended.md" > /dev/null
  "$mdn" -q eval --data "$bandai" --protocol extended --split validation --methods "noisy,gaussian,savgol,butterworth,one-euro,laplacian$agnostic" \
    --markdown "$out/bandai_extended_validation.md" > /dev/null
fi
if want cross; then
  rm -f "$out/cross.md"
  for model in models/cross/*.pt; do
    [ -f "$model" ] || continue
    for d in "$data" "$bandai"; do
      echo "#### $(basename "$model" .pt) (\`neural\`) on $(basename "$d") test" >> "$out/cross.md"
      "$mdn" -q eval --data "$d" --protocol paper --methods "noisy,laplacian,neural$agnostic" --model "$model" | sed -n '3,$p' >> "$out/cross.md"
      echo >> "$out/cross.md"
    done
  done
fi
want unseen && [ -f models/mdn-agnostic.pt ] && bash scripts/unseen_skeletons.sh > "$out/unseen.md"
want seams && "$mdn" -q eval --data "$data" --seams --methods "noisy,gaussian:sigma=2,laplacian,mdn-denoiser$agnostic" --markdown "$out/seams.md" > /dev/null
if want feet; then
  "$mdn" -q eval --data "$data" --keep-contacts --methods "noisy,gaussian,savgol,butterworth,one-euro,laplacian,mdn-denoiser$agnostic" \
    --markdown "$out/feet_cmu.md" > /dev/null
  "$mdn" -q eval --data "$bandai" --keep-contacts --methods "noisy,gaussian,savgol,butterworth,one-euro,laplacian$agnostic" \
    --markdown "$out/feet_bandai.md" > /dev/null
  # A stream's pins (feet/foot_pin_stream.hpp): contacts decided as frames arrive, at lookahead 2.
  cmu_stream="kalman" bandai_stream="kalman"
  [ -f models/mdn-stream-L2.pt ] && cmu_stream+=",mdn-stream"
  [ -f models/mdn-agnostic-stream.pt ] && bandai_stream+=",mdn-agnostic-stream"
  "$mdn" -q eval --data "$data" --protocol paper --streaming 2 --keep-contacts --methods "$cmu_stream" --markdown "$out/feet_stream_cmu.md" > /dev/null
  "$mdn" -q eval --data "$bandai" --protocol paper --streaming 2 --keep-contacts --methods "$bandai_stream" --markdown "$out/feet_stream_bandai.md" > /dev/null
fi
if want keypoints; then
  # The learned keypoint model's rows, where it ships (trained on h36m-17 alone: coco-17 is a layout it never saw).
  kp_methods="noisy,gaussian,savgol,butterworth,one-euro,laplacian"
  [ -f models/mdn-keypoints.pt ] && kp_methods="$kp_methods,mdn-keypoints"
  rm -f "$out/keypoints.md"
  for d in "$data" "$bandai"; do
    for layout in h36m-17 coco-17; do
      "$mdn" -q eval --data "$d" --keypoints "$layout" --keep-contacts --methods "$kp_methods" >> "$out/keypoints.md"
      echo >> "$out/keypoints.md"
    done
  done
  # A stream's pins on 3D keypoints (feet/foot_pin_stream.hpp), lookahead 2: the classical streams (no learned keypoint stream ships).
  rm -f "$out/keypoints_stream.md"
  for d in "$data" "$bandai"; do
    "$mdn" -q eval --data "$d" --keypoints h36m-17 --streaming 2 --keep-contacts --methods "one-euro,kalman,savgol-online,butterworth-online" >> "$out/keypoints_stream.md"
    echo >> "$out/keypoints_stream.md"
  done
  rm -f "$out/keypoints_levels.md"
  for d in "$data" "$bandai"; do
    for scale in 0.5 1.5 2.5; do
      "$mdn" -q eval --data "$d" --keypoints h36m-17 --keypoint-scale "$scale" --methods "$kp_methods" >> "$out/keypoints_levels.md"
      echo >> "$out/keypoints_levels.md"
    done
  done
  rm -f "$out/keypoints_2d.md"
  for d in "$data" "$bandai"; do
    for layout in h36m-17 coco-17; do
      "$mdn" -q eval --data "$d" --keypoints "$layout" --keypoint-dims 2 --methods "$kp_methods" >> "$out/keypoints_2d.md"
      echo >> "$out/keypoints_2d.md"
    done
  done
fi
if want latent; then
  "$mdn" -q eval --data "$data" --protocol paper --tune-windows 20 \
    --methods noisy,latent-interp-linear,latent-interp-cubic,latent-descent,sinusoid-dict,gaussian --markdown "$out/latent.md" > /dev/null
  "$mdn" -q eval --data "$data" --protocol paper --methods latent-interp-linear:step=10,latent-interp-cubic:step=10 \
    --markdown "$out/latent_paper_presets.md" > /dev/null
fi
# The paper's models on the second skeleton: its own prior and lstm-sinusoid, where they ship.
if want bandai_latent; then
  if [ -f models/bandai_prior.pt ]; then
    paper_net="" model_args=()
    [ -f runs/bandai_lstm-sinusoid.pt ] && { paper_net=",neural"; model_args=(--model runs/bandai_lstm-sinusoid.pt); }
    "$mdn" -q eval --data "$bandai" --protocol paper --tune-windows 20 --prior models/bandai_prior.pt "${model_args[@]}" \
      --methods "noisy,latent-interp-linear,latent-interp-cubic,latent-descent,sinusoid-dict,gaussian,laplacian$paper_net$agnostic" \
      --markdown "$out/bandai_latent.md" > /dev/null
  fi
fi
if want streaming; then
  learned_stream="" any_stream=""  # the learned streaming models' rows, where they ship
  ls models/mdn-stream-L*.pt > /dev/null 2>&1 && learned_stream=",mdn-stream"
  [ -f models/mdn-agnostic-stream.pt ] && any_stream=",mdn-agnostic-stream"
  for L in 0 1 2 4 8; do
    "$mdn" -q eval --data "$data" --protocol paper --streaming "$L" --methods "one-euro,kalman,savgol-online,butterworth-online$learned_stream$any_stream" \
      --markdown "$out/streaming_L$L.md" > /dev/null
    "$mdn" -q eval --data "$bandai" --protocol paper --streaming "$L" --methods "one-euro,kalman,savgol-online,butterworth-online$any_stream" \
      --markdown "$out/streaming_bandai_L$L.md" > /dev/null
  done
fi
show() { if [ -f "$out/$1.md" ]; then cat "$out/$1.md"; else echo "(not measured yet: scripts/make_results.sh writes $out/$1.md)"; fi; }
streaming_tables() {  # PREFIX: the summary over the lookaheads, then each table
  if ls "$out/$1"*.md > /dev/null 2>&1; then
    /usr/bin/python3 scripts/streaming_summary.py $(ls "$out/$1"*.md | sort -V)
    for f in $(ls "$out/$1"*.md | sort -V); do echo; cat "$f"; done
  else
    echo "(not measured yet: scripts/make_results.sh --only streaming)"
  fi
}
{
  echo "# Results"
  echo
  echo "Generated by \`scripts/make_results.sh\` on $(date -u +%Y-%m-%d) from \`mdn eval\` (PROTOCOL.md: test split, subjects 02 and 08;"
  echo "windows of 60 frames at 30 fps, seed 0; a method given without parameters is tuned on the validation split, subject 07)."
  echo "The CMU clips start at the take: the reference T-pose and the converter's blend from it (raw frames 0-8 at 120 fps, up to"
  echo "0.5 rad per frame) are dropped, on PROTOCOL.md's grid of every 4th frame (data/dataset.hpp). \"worst window MPJPE\" is the"
  echo "largest MPJPE of one window: a method should not make it higher than the noisy input's."
  echo "The percentages compare with the best Gaussian row of the same table. Models: docs/models.md."
  echo
  echo "## Paper protocol: classical filters and the neural denoisers"
  echo
  show paper
  echo
  echo "## Extended protocol: other sigmas and noise models"
  echo
  echo "Every classical filter is tuned on validation for each table separately; mdn-denoiser is one model for all."
  echo "mdn-denoiser and mdn-agnostic first repair outliers (denoise/outlier_repair.hpp): runs of exactly repeated frames (a"
  echo "tracker's held pose) are bridged by a cubic and single-frame rotation spikes replaced; the classical rows run without"
  echo "it, as they ship. What the repair alone does for a classical filter (\`repair=1\`): docs/models.md, \"Outlier repair\"."
  echo
  show extended
  echo
  echo "## Extended protocol on the validation split (how the default model was chosen)"
  echo
  echo "The same tables measured on validation (subject 07; \`mdn eval --split validation\`). The shipped ensemble was chosen"
  echo "among the trained models and ensembles by these tables, not by the test ones (docs/models.md). Each classical filter is"
  echo "measured here on the very windows it was tuned on, which favours it."
  echo
  show extended_validation
  echo
  echo "## The second skeleton: Bandai Namco Research Motiondataset-1 (PROTOCOL.md)"
  echo
  echo "Test styles angry, old, proud; validation happy, tired; noise on the rotations, R exp(e), and MSE the squared"
  echo "geodesic angle / 3 (the frames of this skeleton carry 90-180 degree rest rotations). Every classical filter is tuned on"
  echo "Bandai validation for each table."
  echo
  show bandai_paper
  echo
  show bandai_extended
  if [ -f "$out/bandai_extended_validation.md" ]; then
    echo
    echo "The same Bandai tables on validation (happy, tired), by which the agnostic model was chosen:"
    echo
    cat "$out/bandai_extended_validation.md"
  fi
  if [ -s "$out/cross.md" ]; then
    echo
    echo "## Across datasets (paper protocol, test splits)"
    echo
    echo "The skeleton-agnostic recipe trained on one dataset (\`neural\`, models/cross/) against the shipped one trained on both"
    echo "(\`mdn-agnostic\`), measured on each test split (docs/models.md)."
    echo
    cat "$out/cross.md"
  fi
  if [ -f "$out/unseen.md" ]; then
    echo
    echo "## Skeletons no model was trained on (other/, scripts/unseen_skeletons.sh)"
    echo
    echo "Each file whole, noised once (sigma 0.1, seed 0, in the space mdn chooses for its skeleton) and measured against itself"
    echo "as one window (\`mdn eval --clean\`). MPJPE and accel in the file's units as mdn reads them (mm for most; the"
    echo "MotionBuilder CMU rigs are in other units), so compare within a row. The Laplacian is tuned on CMU and Bandai validation."
    echo
    cat "$out/unseen.md"
  fi
  echo
  echo "## Window seams (whole test clips, sigma 0.1)"
  echo
  echo "Acceleration error (mm/frame^2) within 5 frames of a window edge against elsewhere (eval/seam_analysis.hpp);"
  echo "methods without windows get the 60-frame layout, so their ratio shows how much the content alone varies."
  echo
  show seams
  echo
  echo "## Feet: foot skating, ground penetration and --keep-contacts (paper protocol, sigma 0.1)"
  echo
  echo "Definitions in docs/feet.md. Each method twice: as it is, and with its output's feet pinned on the contacts detected"
  echo "on the noisy window (\`+keep-contacts\`). The last column compares the legs' accel error within 5 frames of a"
  echo "contact's start or end with elsewhere."
  echo
  echo "### CMU"
  echo
  show feet_cmu
  echo
  echo "### Bandai"
  echo
  show feet_bandai
  echo
  echo "### In a stream (\`mdn stream --keep-contacts\`, lookahead 2)"
  echo
  echo "Each window fed one frame at a time; the pins decide contacts on the input already in (docs/feet.md, \"in a stream\")."
  echo
  echo "CMU:"
  echo
  show feet_stream_cmu
  echo
  echo "Bandai:"
  echo
  show feet_stream_bandai
  echo
  echo "## Keypoint tracks (3D, from the clips' joint positions; estimator-like noise)"
  echo
  echo "Layouts and noise in docs/formats.md (\`mdn eval --keypoints LAYOUT\`). mdn-keypoints is the learned keypoint model"
  echo "(docs/models.md), trained on h36m-17 tracks of the CMU and Bandai training clips: the coco-17 tables are a layout it never"
  echo "saw. \"affected MPJPE\": the point-frames the noise swapped left for right or missed, alone. The foot metrics are the"
  echo "rotation tables' (docs/feet.md) on the layout's ankles (coco-17, h36m-17); \"+keep-contacts\": the method's estimate with"
  echo "its feet pinned on the contacts detected on the noisy window (the keypoint leg IK of docs/feet.md)."
  echo
  show keypoints
  echo
  echo "In a stream (\`mdn stream --keep-contacts\` on JSON lines of 3D points, \`mdn eval --keypoints h36m-17 --streaming 2 --keep-contacts\`):"
  echo "every method runs as its stream at lookahead 2, and its +keep-contacts row pins the feet as a stream does, on contacts decided"
  echo "on the noisy points already in (docs/feet.md, \"in a stream\")."
  echo
  show keypoints_stream
  echo
  echo "Noise levels (h36m-17): the estimator noise's jitter and drift at 0.5x, 1.5x and 2.5x (\`--keypoint-scale\`), inputs of about 20, 60 and 100 mm."
  echo
  show keypoints_levels
  echo
  echo "## Keypoint tracks in 2D (pixels: each window seen by a camera, docs/formats.md)"
  echo
  echo "The same windows and noise as above, imaged by a Human3.6M-like camera 5 m away at a random azimuth per window"
  echo "(\`mdn eval --keypoints LAYOUT --keypoint-dims 2\`). The same mdn-keypoints model as in 3D."
  echo
  show keypoints_2d
  echo
  echo "## Streaming: each frame as it arrives (CMU, paper protocol, sigma 0.1)"
  echo
  echo "\`mdn eval --streaming LOOKAHEAD\`: every window is fed to the method one frame at a time (denoise/stream_run.hpp), so"
  echo "the estimate of frame t uses the frames up to t + lookahead only; each method is tuned on validation at each lookahead."
  echo "The offline default, for comparison: the mdn-denoiser row of the paper protocol table above. mdn-stream is the learned"
  echo "streaming denoiser (docs/streaming.md): at each lookahead, the shipped model trained for the largest lookahead not above it."
  echo
  streaming_tables streaming_L
  echo
  echo "## Streaming on the Bandai skeleton (paper protocol, sigma 0.1)"
  echo
  echo "The same evaluation on Bandai Namco's skeleton (PROTOCOL.md's style split). mdn-agnostic-stream is the learned"
  echo "streaming denoiser for any skeleton (docs/streaming.md): one model for every lookahead from 0 to 8."
  echo
  streaming_tables streaming_bandai_L
  if [ -f "$out/latent.md" ]; then
    echo
    echo "## Latent-space methods (paper section 4), shipped prior"
    echo
    echo "Tuned on 20 validation windows (\`--tune-windows 20\`)."
    echo
    cat "$out/latent.md"
    [ -f "$out/latent_paper_presets.md" ] && { echo; echo "The paper's 1-in-10 keyframes:"; echo; cat "$out/latent_paper_presets.md"; }
  fi
  if [ -f "$out/bandai_latent.md" ]; then
    echo
    echo "## The paper's methods on the Bandai skeleton: its own prior (models/bandai_prior.pt) and lstm-sinusoid"
    echo
    echo "Prior and lstm-sinusoid trained on Bandai train with the CMU recipes (docs/models.md); \`neural\` is"
    echo "runs/bandai_lstm-sinusoid.pt, which is not shipped (29 MB, worse than the noisy input): its row appears where"
    echo "docs/models.md's command has trained it. Tuned on 20 validation windows (\`--tune-windows 20\`)."
    echo
    cat "$out/bandai_latent.md"
  fi
} > docs/results.md
echo "wrote docs/results.md"
