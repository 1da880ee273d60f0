#!/usr/bin/env bash
# NURBS Interpolation Workbench: the single entry point.
#
#   ./run.sh demo          install what is missing, then build out/demo.FCStd and out/report/
#   ./run.sh test          install what is missing, then run every test level (core, FreeCAD, GUI)
#
#   ./run.sh install       only install FreeCAD, xvfb and Debian's python3 packages (apt)
#   ./run.sh test-core | test-freecad | test-gui     one test level
#   ./run.sh test-suite    core + headless levels through freecadcmd -t nurbs_wb.test_suite
#   ./run.sh fc10          the FreeCAD 1.0 lane (Debian 13 chroot; see scripts/fc10_lane.sh)
#   ./run.sh gui           start the FreeCAD GUI with the workbench in an isolated user folder
#   ./run.sh bench         the benchmarks against OCC (slow)
#   ./run.sh fuzz          the property-based suite at length, with its outcome table
#
# Every run uses its own FREECAD_USER_HOME (under out/ for demo and gui, a temporary folder for
# tests) with the workbench linked into its Mod folder: a user's own FreeCAD settings are never
# touched.
set -uo pipefail
REPO=$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)
cd "$REPO"
PY=/usr/bin/python3
OUT=${NURBS_WB_OUT:-$REPO/out}
export MPLBACKEND=Agg PYTHONDONTWRITEBYTECODE=1

say() { echo "[nurbs_wb] $*"; }

install_deps() {
  local missing=()
  command -v freecadcmd >/dev/null 2>&1 || missing+=(freecad)
  command -v xvfb-run >/dev/null 2>&1 || missing+=(xvfb xauth)
  [ -x "$PY" ] && "$PY" -c "import numpy, scipy, matplotlib, pytest, hypothesis" >/dev/null 2>&1 \
    || missing+=(python3 python3-numpy python3-scipy python3-matplotlib python3-pytest
                 python3-hypothesis)
  if [ ${#missing[@]} -eq 0 ]; then return 0; fi
  say "installing: ${missing[*]}"
  local sudo=""
  [ "$(id -u)" = 0 ] || sudo=sudo
  $sudo apt-get update -qq || return 1
  DEBIAN_FRONTEND=noninteractive $sudo apt-get install -y -qq "${missing[@]}" >/dev/null || return 1
}

fc_lib() {
  for d in /usr/lib/freecad-python3/lib /usr/lib/freecad/lib; do
    [ -d "$d" ] && { echo "$d"; return; }
  done
}

# make_user_home DIR: an isolated FreeCAD user folder with this workbench linked in.
make_user_home() {
  local home=$1
  mkdir -p "$home/Mod" "$home/.local/share/FreeCAD/Mod"
  ln -sfn "$REPO" "$home/Mod/NurbsWB"
  # FreeCAD 1.0 looks in the XDG data folder below the user home.
  ln -sfn "$REPO" "$home/.local/share/FreeCAD/Mod/NurbsWB"
}

# summary counters collected over the levels
PASSED=0; FAILED=0; LEVEL_FAIL=()

count_pytest() {  # parse the last pytest summary in file $1 (every summary with $2 = all)
  local line p f e
  while IFS= read -r line; do
    p=$(echo "$line" | grep -oE "[0-9]+ passed" | grep -oE "[0-9]+"); p=${p:-0}
    f=$(echo "$line" | grep -oE "[0-9]+ failed" | grep -oE "[0-9]+"); f=${f:-0}
    e=$(echo "$line" | grep -oE "[0-9]+ errors?" | grep -oE "[0-9]+"); e=${e:-0}
    PASSED=$((PASSED + p)); FAILED=$((FAILED + f + e))
  done < <(grep -E "^(=+ )?[0-9]+ (passed|failed|errors?).* in [0-9.]+s" "$1" \
           | if [ "${2:-}" = all ]; then cat; else tail -1; fi)
}

run_pytest_level() {  # name, paths...
  local name=$1; shift
  local log="$OUT/logs/test-$name.log"
  mkdir -p "$OUT/logs"
  say "test level $name: $*"
  local home; home=$(mktemp -d /tmp/nurbswb-home.XXXXXX)
  make_user_home "$home"
  NURBS_WB_TEST_HOME="$home" FREECAD_LIB=$(fc_lib) "$PY" -m pytest -q -p no:cacheprovider "$@" 2>&1 | tee "$log"
  local rc=${PIPESTATUS[0]}
  rm -rf "$home"
  count_pytest "$log"
  grep -E "^(=+ )?[0-9]+ (passed|failed|errors?).* in [0-9.]+s" "$log" | tail -1 | sed "s/^/[nurbs_wb] $name: /"
  if [ "$rc" -ne 0 ]; then LEVEL_FAIL+=("$name"); fi
  return "$rc"
}

test_core() { run_pytest_level core tests/core; }
test_freecad() { run_pytest_level freecad tests/freecad; }

test_gui() {
  local log="$OUT/logs/test-gui.log"
  mkdir -p "$OUT/logs" "$OUT/screenshots"
  local home; home=$(mktemp -d /tmp/nurbswb-guihome.XXXXXX)
  make_user_home "$home"
  say "test level gui: FreeCAD under xvfb-run, FREECAD_USER_HOME=$home"
  FREECAD_USER_HOME="$home" QTWEBENGINE_DISABLE_SANDBOX=1 NURBS_WB_OUT="$OUT" \
    timeout 1200 xvfb-run -a -s "-screen 0 1280x1024x24" freecad -t nurbs_wb.gui_test_suite > "$log" 2>&1
  local rc=$?
  rm -rf "$home"
  local ran ok fails errs
  ran=$(grep -oE "^Ran [0-9]+ tests?" "$log" | tail -1 | grep -oE "[0-9]+"); ran=${ran:-0}
  fails=$(grep -oE "failures=[0-9]+" "$log" | tail -1 | grep -oE "[0-9]+"); fails=${fails:-0}
  errs=$(grep -oE "errors=[0-9]+" "$log" | tail -1 | grep -oE "[0-9]+"); errs=${errs:-0}
  local bad=$((fails + errs))
  if grep -q "Traceback" "$log"; then
    say "gui: a Traceback appeared in FreeCAD's output:"
    grep -n -A 12 "Traceback" "$log" | head -60
    rc=1
  fi
  if [ "$ran" -eq 0 ]; then say "gui: no test ran"; rc=1; fi
  [ "$rc" -ne 0 ] && [ "$bad" -eq 0 ] && bad=1
  PASSED=$((PASSED + ran - (fails + errs))); FAILED=$((FAILED + bad))
  tail -n 4 "$log" | sed "s/^/[nurbs_wb] gui: /"
  say "gui: $((ran - fails - errs)) passed, $bad failed"
  if [ "$rc" -ne 0 ]; then LEVEL_FAIL+=(gui); fi
  return "$rc"
}

# The core and headless levels through FreeCAD's own test runner, as FreeCAD's Test workbench
# runs them: freecadcmd -t nurbs_wb.test_suite, the workbench in a fresh user folder.
test_suite() {
  local log="$OUT/logs/test-suite.log"
  mkdir -p "$OUT/logs"
  local home; home=$(mktemp -d /tmp/nurbswb-suitehome.XXXXXX)
  make_user_home "$home"
  say "test suite: freecadcmd -t nurbs_wb.test_suite, FREECAD_USER_HOME=$home"
  FREECAD_USER_HOME="$home" NURBS_WB_TEST_HOME="$home" FREECAD_LIB=$(fc_lib) \
    timeout 1800 freecadcmd -t nurbs_wb.test_suite > "$log" 2>&1
  local rc=$?
  rm -rf "$home"
  count_pytest "$log" all                 # one pytest run per level (nurbs_wb/test_suite.py)
  grep -E "^(=+ )?[0-9]+ (passed|failed|errors?).* in [0-9.]+s" "$log" | sed "s/^/[nurbs_wb] suite: /"
  grep -qE "^Ran [0-9]+ tests?" "$log" || { say "suite: FreeCAD's runner ran nothing"; rc=1; }
  grep -qE "^OK$" "$log" || rc=1
  if [ "$rc" -ne 0 ]; then
    tail -n 30 "$log" | sed "s/^/[nurbs_wb] suite: /"
    LEVEL_FAIL+=(suite); [ "$FAILED" -eq 0 ] && FAILED=1
  fi
  return "$rc"
}

finish() {
  echo "$PASSED passed, $FAILED failed"
  if [ ${#LEVEL_FAIL[@]} -gt 0 ]; then say "FAILED levels: ${LEVEL_FAIL[*]}"; return 1; fi
  return 0
}

run_demo() {
  local home="$OUT/freecad-home"
  make_user_home "$home"
  say "demo: FREECAD_USER_HOME=$home (workbench linked at $home/Mod/NurbsWB)"
  FREECAD_USER_HOME="$home" FREECAD_LIB=$(fc_lib) "$PY" -m nurbs_wb.demo --out "$OUT"
}

cmd=${1:-help}
case "$cmd" in
  install) install_deps ;;
  demo) install_deps || exit 1; run_demo ;;
  test)
    install_deps || exit 1
    t0=$SECONDS
    test_core; test_freecad; test_gui
    say "all levels took $((SECONDS - t0)) s"
    finish ;;
  test-core) install_deps || exit 1; test_core; finish ;;
  test-freecad) install_deps || exit 1; test_freecad; finish ;;
  test-gui) install_deps || exit 1; test_gui; finish ;;
  test-suite) install_deps || exit 1; test_suite; finish ;;
  fc10) exec "$REPO/scripts/fc10_lane.sh" "${@:2}" ;;
  gui)
    install_deps || exit 1
    home="$OUT/freecad-home"; make_user_home "$home"
    FREECAD_USER_HOME="$home" QTWEBENGINE_DISABLE_SANDBOX=1 exec freecad "${@:2}" ;;
  fuzz)
    # the property-based suite at length: NURBS_WB_FUZZ_EXAMPLES per function (default
    # 20000), new random examples each run (no example database), outcome table at the end
    install_deps || exit 1
    mkdir -p "$OUT/logs"
    NURBS_WB_FUZZ_EXAMPLES=${NURBS_WB_FUZZ_EXAMPLES:-20000} NURBS_WB_FUZZ_RANDOM=1 \
      NURBS_WB_FUZZ_TABLE="$OUT/logs/fuzz-table.txt" \
      "$PY" -m pytest -q -p no:cacheprovider tests/core/fuzz "${@:2}" 2>&1 | tee "$OUT/logs/fuzz.log"
    exit "${PIPESTATUS[0]}" ;;
  bench)
    install_deps || exit 1
    for b in benchmarks/bench_*.py; do say "$b"; "$PY" "$b" || exit 1; done ;;
  *) sed -n '2,19p' "$0" | sed 's/^# \{0,1\}//'; exit 2 ;;
esac
