#!/bin/sh
# needs_none_of.sh BINARY LIB...: fails if BINARY's ELF NEEDED entries name
# any of the LIBs (by prefix), or if its dynamic section cannot be read.
binary="$1"
shift
needed="$(objdump -p "$binary" | awk '$1 == "NEEDED" { print $2 }')" || exit 2
[ -n "$needed" ] || { echo "no NEEDED entries read from $binary" >&2; exit 2; }
status=0
for lib in "$@"; do
  if printf '%s\n' "$needed" | grep -q "^$lib"; then
    echo "$binary needs $(printf '%s\n' "$needed" | grep "^$lib" | tr '\n' ' ')" >&2
    status=1
  fi
done
exit $status
