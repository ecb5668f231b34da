#!/usr/bin/env bash
# The browser tests of the built book, run RUNS times in a row (default 3) while a parallel
# run of the unit tier (pytest -n LOAD_JOBS, default 4, restarted until the last browser run
# ends) loads the machine. It shows that the browser tests wait for the states they need, not
# for fixed times. Needs `make book` first (_build/html). Not part of `make test`.
#
#   tools/stress_browser.sh                      # or: make browser-stress
#   RUNS=3 LOAD_JOBS=4 BROWSER_TESTS="tests/test_browser.py tests/test_lab_browser.py" tools/stress_browser.sh
#
# The browser tests run as `make browser` runs them (BROWSER_ARGS: on every core, the tests of a
# page (one class) on one worker).
#
# Logs in _build/stress/; prints one line per run (passed/failed, wall time) and exits non-zero
# if any run failed.
set -uo pipefail
cd "$(dirname "$0")/.."
RUNS=${RUNS:-3}
LOAD_JOBS=${LOAD_JOBS:-4}
BROWSER_TESTS=${BROWSER_TESTS:-tests/test_browser.py}
PYTEST=${PYTEST:-.venv/bin/pytest}
BROWSER_ARGS=${BROWSER_ARGS:--n auto --dist loadscope}
LOGS=_build/stress

if [ ! -f _build/html/index.html ]; then
  echo "no built book in _build/html: run make book first" >&2
  exit 2
fi
mkdir -p "$LOGS"

# The load: the unit tier on LOAD_JOBS workers, over and over, in its own process group.
setsid bash -c "while :; do $PYTEST -q -p no:cacheprovider -n $LOAD_JOBS \
  -m 'not browser and not coursework' tests/ >>'$LOGS/load.log' 2>&1; done" &
load=$!
stop_load() { kill -TERM -- "-$load" 2>/dev/null; wait "$load" 2>/dev/null; }
trap stop_load EXIT
sleep 5   # let the load start before the first browser run

failed=0
for i in $(seq 1 "$RUNS"); do
  start=$(date +%s)
  $PYTEST -v -p no:cacheprovider $BROWSER_ARGS -m browser $BROWSER_TESTS >"$LOGS/browser-$i.log" 2>&1
  rc=$?
  end=$(date +%s)
  [ "$rc" -eq 0 ] || failed=1
  printf 'run %d: exit %d, %s, %d s wall, load average %s\n' "$i" "$rc" \
    "$(tail -n 1 "$LOGS/browser-$i.log" | tr -d '=' | sed 's/^ *//;s/ *$//')" \
    "$((end - start))" "$(cut -d' ' -f1-3 /proc/loadavg)" | tee -a "$LOGS/summary.txt"
done
exit "$failed"
