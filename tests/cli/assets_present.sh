#!/usr/bin/env bash
# assets_present.sh DIR...: every shared-assets folder the suite reads exists.
# Missing: exit 1 under SNELL_REQUIRE_ASSETS=1 (CI), else 77 (ctest: skipped)
# with the reason, so a clone without ../shared says what it did not test.
missing=()
for d in "$@"; do [ -d "$d" ] || missing+=("$d"); done
if [ ${#missing[@]} -eq 0 ]; then echo "ok: $*"; exit 0; fi
echo "shared assets missing: ${missing[*]} (set SNELL_ASSETS_DIR or -DSNELL_ASSETS_DIR=...)"
if [ "${SNELL_REQUIRE_ASSETS:-}" = "1" ]; then echo "SNELL_REQUIRE_ASSETS=1: failing"; exit 1; fi
exit 77
