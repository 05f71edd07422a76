#!/usr/bin/env bash
# Checks the conformance report in a real browser (headless Chromium): the page loads from
# disk, its images appear, and the failed-only filter (URL hash #failed) hides passing rows.
# Usage: report_browser_test.sh BUMPVIEW SOURCE_DIR WORK_DIR
set -euo pipefail
bumpview=$1 source=$2 work=$3
rm -rf "$work" && mkdir -p "$work"

# The broken variants fail, so the run exits 1; anything else is a broken runner.
status=0
"$bumpview" conform "$source/tests/data/conform" --reference "$source/tests/conform" --size 400x225 \
  --method normal none --report "$work/report" --junit "$work/junit.xml" >"$work/stdout.txt" 2>"$work/stderr.txt" || status=$?
[[ $status -eq 1 ]] || { echo "conform exited $status, expected 1"; cat "$work/stderr.txt"; exit 1; }
grep -q 'world 8 of 8' "$work/stderr.txt" || { echo "no progress on stderr"; exit 1; }

/usr/bin/python3 - "$work/junit.xml" <<'PY'
import sys, xml.etree.ElementTree as ET
suite = ET.parse(sys.argv[1]).getroot().find('testsuite')
cases = suite.findall('testcase')
assert len(cases) == 8, len(cases)
assert suite.get('failures') == str(sum(c.find('failure') is not None for c in cases))
PY

browse() {  # URL, then extra Chromium options
  local url=$1; shift
  chromium --no-sandbox --disable-gpu --no-first-run --disable-background-networking --disable-component-update \
    --disable-sync --headless --user-data-dir="$work/profile" --virtual-time-budget=10000 "$@" "$url" 2>>"$work/chromium.log"
}
page="file://$work/report/index.html"
browse "$page#failed" --window-size=1400,1000 --screenshot="$work/failed.png" >/dev/null
[[ -s "$work/failed.png" ]] || { echo "no screenshot"; exit 1; }
browse "$page" --dump-dom >"$work/all.html"
browse "$page#failed" --dump-dom >"$work/failed.html"
browse "$page#method=none" --dump-dom >"$work/none.html"

/usr/bin/python3 - "$work" <<'PY'
import re, sys
work = sys.argv[1]
def rows(name):
    html = open(f"{work}/{name}").read()
    return html, re.findall(r'<tr class="result ([a-z]+)( hidden)?" data-status="([a-z]+)" data-method="([a-z0-9-]+)"', html)
html, all_rows = rows("all.html")
assert len(all_rows) == 8, all_rows
assert not any(hidden for _, hidden, _, _ in all_rows), "rows hidden without a filter"
m = re.search(r'id="images">(\d+) of (\d+) images loaded<', html)
assert m and m.group(1) == m.group(2) and int(m.group(2)) == 24, m and m.group(0)
_, failed_rows = rows("failed.html")
for _, hidden, status, _ in failed_rows:
    assert bool(hidden) == (status not in ("fail", "error")), (status, hidden)
assert sum(not h for _, h, _, _ in failed_rows) == 5, failed_rows
_, none_rows = rows("none.html")
for _, hidden, _, method in none_rows:
    assert bool(hidden) == (method != "none"), (method, hidden)
print("report checked:", len(all_rows), "rows, 24 images,", sum(not h for _, h, _, _ in failed_rows), "shown with #failed")
PY
