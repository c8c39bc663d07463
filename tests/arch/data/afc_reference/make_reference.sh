#!/bin/sh
# Rebuilds tests/arch/data/afc_reference.json outside the tree. Needs git,
# python3 and OCaml (Debian: ocaml-nox); ZLSCHECK is a clone of
# github.com/ismailbennani/zlscheck.
set -e
ZLSCHECK=${1:?usage: make_reference.sh ZLSCHECK_CLONE OUT_DIR}
OUT=${2:?usage: make_reference.sh ZLSCHECK_CLONE OUT_DIR}
HERE=$(cd "$(dirname "$0")" && pwd)
REV=60c17b53145d843b7987f35ef9eb0e44b79b9b1a
mkdir -p "$OUT" && cd "$OUT"
for f in afc_d.ml afc_utils.ml afc_interp.ml afc_delay.ml; do
  git -C "$ZLSCHECK" show "$REV:examples/arch20/models/afc/$f" > "$f"
done
# The generated file ends with the Zelus example's main (a Scope plot): drop it.
sed -i '/^open Scope/,$d' afc_d.ml
cp "$HERE/ztypes.ml" "$HERE/myOp.ml" "$HERE/driver.ml" "$HERE/gen.py" .
python3 "$HERE/patch.py"
ocamlopt -o driver ztypes.ml myOp.ml afc_interp.ml afc_delay.ml afc_utils.ml afc_d.ml driver.ml
python3 gen.py 1e-5
echo "wrote $OUT/afc_reference.json"
