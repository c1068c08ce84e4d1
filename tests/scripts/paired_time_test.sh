#!/usr/bin/env bash
# SPDX-License-Identifier: Apache-2.0
# scripts/paired_time.py: on a small runs CSV (two plans, two trials, a
# third system to ignore) the table is the one worked out by hand: plan a
# 1 - 90/100 = 10 %, plan b 1 - 160/200 = 20 %, mean 15 %, sd 7.07 %,
# half width 12.706 * 7.07 / sqrt(2) = 63.5 %.
set -euo pipefail
src=${1:?usage: paired_time_test.sh SOURCE_DIR}
here=$src/tests/scripts
diff -u "$here/paired_time.expected" \
  <(python3 "$src/scripts/paired_time.py" "$here/paired_time.csv")
