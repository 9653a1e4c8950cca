#!/bin/bash
# A stand-in for the surge tools that `surge campaign` runs (SURGE_EXE=this script), so the
# campaign's tests run in seconds. It writes what each tool would, with known values:
#   scale BASE S -o OUT        copies BASE to OUT
#   gencase XML OUTDIR [--dp]  OUTDIR/case.xml (the XML it was given), OUTDIR/case.h5 and OUTDIR/args
#   run CASEDIR ...            CASEDIR/out/run_summary.json: finished, wall_seconds 1.5, at t = --tmax (or 1);
#                              CASEDIR/out/checkpoint.h5 (refuses --restart without one, as surge run)
#   post breaking CASEDIR -o F {"xb": 2.0 x S, "tb": 1.0}, S read from .../scale_S/...
#                              (x $FAKE_SURGE_XB_FACTOR at scales other than 1 when set)
#   post floating CASEDIR -o F one body, dx = 0.05 m, mode sliding, stopped (final speed 0)
# FAKE_SURGE_FAIL=TEXT: `run` fails (status 1, run_summary "failed") when CASEDIR contains TEXT.
# FAKE_SURGE_INTERRUPT=TEXT: `run` stops as on SIGINT (status 130, run_summary "interrupted",
# a checkpoint written) when its command line (run CASEDIR ARGS) contains TEXT; with
# FAKE_SURGE_INTERRUPT_STATUS=N it exits with N instead (139: as if SIGSEGV had killed it).
# FAKE_SURGE_MOVING=TEXT: `post floating` says the body still moves (4 mm/s) when CASEDIR
# contains TEXT.
# FAKE_SURGE_LOG=FILE: every call is appended to FILE (one line each).
set -euo pipefail
[ -n "${FAKE_SURGE_LOG:-}" ] && echo "$*" >> "$FAKE_SURGE_LOG"
scale_of() { echo "$1" | sed -n 's#.*/scale_\([0-9.eE+-]*\)/.*#\1#p'; }
case "$1" in
  scale)
    [ "$4" = "-o" ] || { echo "fake scale: usage scale BASE S -o OUT" >&2; exit 2; }
    cp "$2" "$5" ;;
  gencase)
    mkdir -p "$3"
    cp "$2" "$3/case.xml"
    echo fake > "$3/case.h5"
    echo "${*:4}" > "$3/gencase_args" ;;
  run)
    casedir="$2"
    mkdir -p "$casedir/out"
    echo "${*:3}" > "$casedir/run_args"
    if [[ " ${*:3} " == *" --restart "* ]] && [ ! -f "$casedir/out/checkpoint.h5" ]; then
      echo "fake run: $casedir/out/checkpoint.h5: no checkpoint to restart from" >&2
      exit 1
    fi
    echo fake > "$casedir/out/checkpoint.h5"
    if [ -n "${FAKE_SURGE_FAIL:-}" ] && [[ "$casedir" == *"$FAKE_SURGE_FAIL"* ]]; then
      echo '{"status": "failed", "message": "fake blow-up", "wall_seconds": 0.5}' > "$casedir/out/run_summary.json"
      echo "fake run: blow-up in $casedir" >&2
      exit 1
    fi
    if [ -n "${FAKE_SURGE_INTERRUPT:-}" ] && [[ "$*" == *"$FAKE_SURGE_INTERRUPT"* ]]; then
      echo '{"status": "interrupted", "message": "fake SIGINT", "wall_seconds": 0.5}' > "$casedir/out/run_summary.json"
      echo "fake run: interrupted in $casedir" >&2
      exit "${FAKE_SURGE_INTERRUPT_STATUS:-130}"
    fi
    t=$(echo "${*:3}" | sed -n 's/.*--tmax \([0-9.eE+-]*\).*/\1/p')
    echo "{\"status\": \"finished\", \"message\": \"fake\", \"wall_seconds\": 1.5, \"simulated_seconds\": ${t:-1}}" > "$casedir/out/run_summary.json" ;;
  post)
    [ "$4" = "-o" ] || { echo "fake post: usage post TOOL CASEDIR -o FILE" >&2; exit 2; }
    case "$2" in
      breaking)
        s="$(scale_of "$3")"
        f="${FAKE_SURGE_XB_FACTOR:-1}"; [ "$s" = 1 ] && f=1
        xb=$(awk -v s="$s" -v f="$f" 'BEGIN { printf "%.10g", 2.0 * s * f }')
        echo "{\"xb\": $xb, \"tb\": 1.0, \"hb\": 0.03}" > "$5" ;;
      floating)
        printf 'body,mkbound,mk,t0 [s],t1 [s],x0 [m],y0 [m],z0 [m],x1 [m],y1 [m],z1 [m],dx [m],displacement [m],max_speed [m/s],max_rotation [deg],final_speed [m/s],mode,still_moving\n' > "$5"
        if [ -n "${FAKE_SURGE_MOVING:-}" ] && [[ "$3" == *"$FAKE_SURGE_MOVING"* ]]; then
          printf 'B111,20,30,0,1,2,0,0.03,2.05,0,0.035,0.05,0.0502,0.3,2,0.004,sliding,yes\n' >> "$5"
        else
          printf 'B111,20,30,0,1,2,0,0.03,2.05,0,0.035,0.05,0.0502,0.3,2,0,sliding,no\n' >> "$5"
        fi ;;
      *) echo "fake post: unknown tool $2" >&2; exit 2 ;;
    esac ;;
  *) echo "fake surge: unknown command $1" >&2; exit 2 ;;
esac
