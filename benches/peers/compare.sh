#!/usr/bin/env bash
# One command for the peer comparison on the half ring: the Rust criterion bench and scipy's
# solve_bvp side by side, with the ratio. See compare.py for what is measured.
set -euo pipefail
exec python3 "$(dirname "$0")/compare.py" "$@"
