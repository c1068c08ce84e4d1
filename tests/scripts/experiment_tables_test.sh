#!/usr/bin/env bash
# SPDX-License-Identifier: Apache-2.0
# scripts/experiment_tables.py prints the tables of docs/experiment.md: on a
# small sweep CSV (two systems, a repeated shard header, runs without an
# efficiency, a timed-out run) its three tables are exactly the expected
# ones, worked out by hand (e.g. biimaps at 100 %: (100 + 50) / 2 = 75.0).
set -euo pipefail
src=${1:?usage: experiment_tables_test.sh SOURCE_DIR}
here=$src/tests/scripts
actual=$(for kind in efficiency composition totals; do
  python3 "$src/scripts/experiment_tables.py" "$kind" "$here/experiment_tables.csv"
done)
diff -u "$here/experiment_tables.expected" <(printf '%s\n' "$actual")
