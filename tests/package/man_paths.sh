#!/usr/bin/env bash
# The files the man pages name (FILES, SEE ALSO, EXAMPLE: every /usr/share/...
# path) are where the package puts them, under ROOT (the unpacked .deb, or a
# DESTDIR install with the prefix /usr). Run by test_deb.sh.
set -euo pipefail
root=$1
status=0
for page in seamline seamline-cli; do
  text=$(zcat "$root/usr/share/man/man1/$page.1.gz" | sed 's/\\-/-/g')
  paths=$(grep -o '/usr/share/[A-Za-z0-9_./-]*' <<<"$text" | sed 's/\.$//' | sort -u)
  [ -n "$paths" ] || { echo "FAIL: $page.1 names no installed file" >&2; exit 1; }
  for p in $paths; do
    if [ -e "$root$p" ]; then
      echo "$page.1: $p is installed"
    else
      echo "FAIL: $page.1 names $p, which the package does not have" >&2
      status=1
    fi
  done
done
exit $status
