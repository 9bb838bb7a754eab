#!/usr/bin/env bash
# Regenerates the vision networks from MediaPipe's models: TFLite → ONNX (our converter) → burn code + weights.
#   scripts/vision/generate.sh WORK_DIR     (WORK_DIR holds a Python venv with the packages reference.py lists)
# Writes crates/vision/src/nets/<model>.rs (weights), nets/native/<model>.rs (the graph), crates/vision/models/<model>.bpk and the test fixtures.
set -euo pipefail
here="$(cd "$(dirname "$0")" && pwd)"
root="$(cd "$here/../.." && pwd)"
work="$(cd "${1:?usage: generate.sh WORK_DIR}" && pwd)"
"$work/venv/bin/python" "$here/reference.py" "$work"
models=(pose_landmark_full pose_detection hand_landmark_full face_landmark)
(cd "$here/codegen" && CARGO_TARGET_DIR="${CODEGEN_TARGET:-$work/codegen-target}" cargo run --release -- "$work/burn" \
  $(printf "$work/onnx/%s.onnx " "${models[@]}") | sed 's/^/  /')
for m in "${models[@]}"; do
  cp "$work/burn/$m.bpk" "$root/crates/vision/models/$m.bpk"
  # The generated code names the ONNX file it came from; keep that path machine-independent.
  sed "s|Generated from ONNX \".*/$m.onnx\"|Generated from ONNX \"$m.onnx\"|" "$work/burn/$m.rs" \
    > "$root/crates/vision/src/nets/$m.rs"
done
cp "$work/LICENSE" "$root/crates/vision/models/LICENSE"
# The graphs move onto the crate's own layers; burn's modules keep reading the weights.
python3 "$here/native.py" $(printf "$root/crates/vision/src/nets/%s.rs " "${models[@]}")
rustfmt --edition 2021 "$root"/crates/vision/src/nets/*.rs "$root"/crates/vision/src/nets/native/*.rs
echo "regenerated: ${models[*]}"
