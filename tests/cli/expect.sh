#!/usr/bin/env bash
# expect.sh CODE REGEX -- COMMAND...
# Runs COMMAND (10 s limit, or EXPECT_TIMEOUT seconds), fails unless it exits
# with CODE and its combined output matches the extended regex REGEX (empty: no check).
set -u
code=$1; regex=$2; shift 2; [ "$1" = "--" ] && shift
out=$(timeout "${EXPECT_TIMEOUT:-10}" "$@" 2>&1); rc=$?
if [ "$rc" -ne "$code" ]; then
  echo "FAIL: exit $rc, expected $code: $*"; echo "$out"; exit 1
fi
if [ -n "$regex" ] && ! grep -Eq -- "$regex" <<<"$out"; then
  echo "FAIL: output does not match /$regex/: $*"; echo "$out"; exit 1
fi
echo "ok: exit $rc: $*"; echo "$out" | head -5
