#!/usr/bin/env bash
# SPDX-License-Identifier: MIT
# Regenerates docs/plugins.md from `armbench list` (a test fails when the page is stale).
set -euo pipefail
cd "$(dirname "$0")/.."
bash tools/setup.sh
{
  echo '# Plugins'
  echo
  echo 'Output of `armbench list`: every registered controller, observer and reference kind, its'
  echo 'parameters, defaults, meaning and type. Vectors accept one scalar for every joint.'
  echo 'Regenerate with `tools/gen_plugins_doc.sh`.'
  echo
  echo '```'
  build/armbench list
  echo '```'
} > docs/plugins.md
