#!/usr/bin/env bash
# Writes docs/tools.md from each tool's own --help, so the option reference cannot drift from
# the code (as GDAL's docs are made from its parsers). With --check, compares instead and
# exits 1 when docs/tools.md is out of date (a ctest test runs that).
set -euo pipefail
top=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
bin=${SOLIDUS_BIN:-$top/build/tools}
tools=(solidus-mesh solidus-heat solidus-seed solidus-sph solidus-pores solidus-info)

render() {
  cat "$top/docs/tools.intro.md"
  for t in "${tools[@]}"; do
    exe="$bin/$t/$t"
    [ -x "$exe" ] || continue
    printf '\n## %s\n\n```text\n' "$t"
    # The usage line names the program as invoked; normalise it.
    "$exe" --help | sed -e "s|$exe|$t|g"
    printf '```\n'
  done
}

if [ "${1:-}" = "--check" ]; then
  if ! diff -u "$top/docs/tools.md" <(render) >/dev/null; then
    echo "docs/tools.md is out of date with the tools' --help: run pipelines/tool-docs.sh" >&2
    diff -u "$top/docs/tools.md" <(render) | head -40 >&2
    exit 1
  fi
else
  render > "$top/docs/tools.md.tmp" && mv "$top/docs/tools.md.tmp" "$top/docs/tools.md"
fi
