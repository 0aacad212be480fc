#!/usr/bin/env bash
# build/quadwalk, built with QUADWALK_STATIC_DEPS (cmake/QuadwalkStatic.cmake), needs no shared
# library but the C library's own (libc, libm, the dynamic loader): every other dependency is
# linked from its archive. A dependency added as a shared library fails here by name.
# Usage: static_link.sh QUADWALK_BINARY
set -euo pipefail
bin=$1
needed=$(readelf -d "$bin" | sed -n 's/.*(NEEDED).*\[\(.*\)\]/\1/p')
[ -n "$needed" ] || { echo "static_link: readelf found no NEEDED entry in $bin" >&2; exit 1; }
bad=0
for lib in $needed; do
  case "$lib" in
    libc.so.* | libm.so.* | ld-linux*.so.*) ;;
    *) echo "static_link: $bin needs the shared library $lib" >&2; bad=1 ;;
  esac
done
[ "$bad" = 0 ] && echo "static_link: $bin needs only: $(echo $needed)"
exit "$bad"
