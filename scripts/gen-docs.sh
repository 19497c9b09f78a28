#!/usr/bin/env bash
# Writes the generated pages of the documentation site from the program itself, so they cannot
# drift: docs/reference/cli.md from the CLI11 definitions (`ehstune --help-markdown`) and
# docs/reference/config.md from the config field lists (`ehstune --config-reference-markdown`).
# tests/docs_test.cpp fails when the committed pages differ from these.
# Usage: scripts/gen-docs.sh [BUILD_DIR]   (default build; builds ehstune there first)
set -euo pipefail
cd "$(dirname "$0")/.."
B=${1:-build}
cmake --build "$B" --target ehstune -j"${EHS_JOBS:-2}" >/dev/null
mkdir -p docs/reference
"$B/ehstune" --help-markdown > docs/reference/cli.md.tmp && mv docs/reference/cli.md.tmp docs/reference/cli.md
"$B/ehstune" --config-reference-markdown > docs/reference/config.md.tmp && mv docs/reference/config.md.tmp docs/reference/config.md
echo "wrote docs/reference/cli.md, docs/reference/config.md"
