#!/bin/sh
# Regenerates the README's figures (docs/figures/*.svg) from the study of `ringstiff reproduce`.
# With rsvg-convert on the PATH, also renders each to PNG under target/figures-png/ for a look.
set -eu
cd "$(dirname "$0")/.."
cargo run --release --quiet -- reproduce --figures-only --out docs/figures
if command -v rsvg-convert >/dev/null 2>&1; then
    mkdir -p target/figures-png
    for f in docs/figures/*.svg; do
        rsvg-convert -o "target/figures-png/$(basename "${f%.svg}").png" "$f"
    done
    echo "PNG renderings in target/figures-png/"
fi
