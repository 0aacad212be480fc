#!/usr/bin/env bash
# Regenerates the parts of the docs that come from the stage registry: the reference tables of
# docs/configuration.md (quadwalk params --markdown) and the layout tables of docs/pipeline.md
# (quadwalk params --layout). A test (Registry.ConfigurationPageIs...)
# fails when they are out of date. Usage: scripts/update_docs.sh [path/to/quadwalk]
set -euo pipefail
cd "$(dirname "$0")/.."
bin="${1:-build/quadwalk}"
/usr/bin/python3 - "$bin" <<'PY'
import subprocess, sys
for path, flag in (("docs/configuration.md", "--markdown"), ("docs/pipeline.md", "--layout")):
    table = subprocess.run([sys.argv[1], "params", flag], check=True,
                           capture_output=True, text=True).stdout
    page = open(path).read()
    begin = "<!-- BEGIN GENERATED: quadwalk params " + flag + " -->\n"
    end = "<!-- END GENERATED -->"
    a = page.index(begin) + len(begin)
    b = page.index(end, a)
    open(path, "w").write(page[:a] + table + page[b:])
PY
