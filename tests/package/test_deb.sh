#!/usr/bin/env bash
# The .deb as a user gets it (issue 14): cpack builds it from this build folder, its
# contents and declared dependencies are checked, it is unpacked into a scratch root
# with dpkg -x (no root, nothing touches the system) and the programs run from there:
# --version names the build's features and the unpacked data folder, detect-edges
# finds the seams of the bundled T-joint sample. No LD_LIBRARY_PATH: our libraries
# are static, the rest come from the system as the Depends line says.
set -euo pipefail
build=$1 source=$2 version=$3 cpack=${4:-cpack}
scratch=$(mktemp -d "${TMPDIR:-/tmp}/seamline-deb.XXXXXX")
trap 'rm -rf "$scratch"' EXIT
fail() { echo "FAIL: $*" >&2; exit 1; }

"$cpack" --config "$build/CPackConfig.cmake" -G DEB -B "$scratch/out" >"$scratch/cpack.log" 2>&1 ||
  { cat "$scratch/cpack.log" >&2; fail "cpack could not build the package"; }
shopt -s nullglob
debs=("$scratch"/out/seamline_"$version"_*.deb)
[ ${#debs[@]} -eq 1 ] || fail "expected one seamline_${version}_ARCH.deb, got: $(ls "$scratch/out")"
deb=${debs[0]}
echo "package: $(basename "$deb"), $(stat -c %s "$deb") bytes"

# Contents: where Debian expects each kind of file.
dpkg -c "$deb" >"$scratch/contents"
for f in ./usr/bin/seamline ./usr/bin/seamline-cli \
         ./usr/share/seamline/config/default.yaml ./usr/share/seamline/config/d435-close-range.yaml \
         ./usr/share/seamline/samples/tjoint_kinect.pcd ./usr/share/seamline/samples/tjoint_kinect.truth \
         ./usr/share/applications/seamline.desktop ./usr/share/icons/hicolor/scalable/apps/seamline.svg \
         ./usr/share/mime/packages/seamline.xml \
         ./usr/share/man/man1/seamline.1.gz ./usr/share/man/man1/seamline-cli.1.gz \
         ./usr/share/doc/seamline/README.md ./usr/share/doc/seamline/CHANGELOG.md \
         ./usr/share/doc/seamline/docs/cli.md ./usr/share/doc/seamline/docs/user-guide.md; do
  grep -q " $f\$" "$scratch/contents" || fail "$f is not in the package"
done
# Nothing of the build or the tests: only the two programs are executables in bin.
[ "$(grep -c ' ./usr/bin/.' "$scratch/contents")" -eq 2 ] || fail "unexpected files in /usr/bin: $(grep ' ./usr/bin/.' "$scratch/contents")"
grep -q -E ' \./usr/(lib|include)/' "$scratch/contents" && fail "libraries or headers in the package"
echo "contents: $(wc -l <"$scratch/contents") entries"

# Depends from the shared libraries (dpkg-shlibdeps), not a hand-kept list: the C
# library, Qt for the workbench, OpenNI2 for capture, libfreenect when built with it.
depends=$(dpkg-deb -f "$deb" Depends)
echo "Depends: $depends"
for p in libc6 libstdc++6 libqt5widgets5 libopenni2-0 libyaml-cpp; do
  grep -q "$p" <<<"$depends" || fail "Depends does not name $p"
done

root="$scratch/root"
dpkg -x "$deb" "$root"
cli="$root/usr/bin/seamline-cli"

# --version: the version, the features, the unpacked data folder (found from the
# program's own place, not from this build or the source tree).
out=$("$cli" --version) || fail "seamline-cli --version exited $?"
echo "$out"
grep -qx "seamline-cli $version (RealSense: \(yes\|no\), Kinect via libfreenect: \(yes\|no\))" <<<"$(head -n1 <<<"$out")" ||
  fail "seamline-cli --version's first line: $out"
data=$(cd "$root/usr/share/seamline" && pwd -P)
grep -qxF "configuration and samples: $data" <<<"$(sed -n 2p <<<"$out")" || fail "seamline-cli --version does not name $data: $out"
gui=$("$root/usr/bin/seamline" --version) || fail "seamline --version exited $?"
first=$(head -n1 <<<"$out")
[ "$gui" = "seamline ${first#seamline-cli }"$'\n'"$(sed -n 2p <<<"$out")" ] || fail "the two programs disagree: '$gui' vs '$out'"

# The installed programs hold no path of the source tree or the build folder.
for exe in "$root/usr/bin/seamline" "$cli"; do
  if grep -q -a -F -e "$source/" -e "$build/" "$exe"; then fail "$exe names the source or build folder"; fi
done

# A run on the bundled sample, from the unpacked tree.
(cd "$scratch" && "$cli" detect-edges "$root/usr/share/seamline/samples/tjoint_kinect.pcd" -o lines.txt --json report.json) \
  >"$scratch/run.out" 2>"$scratch/run.err" || { cat "$scratch/run.err" >&2; fail "detect-edges on the installed sample failed"; }
cat "$scratch/run.out"
[ "$(head -n1 "$scratch/lines.txt")" = "# seamline lines v1" ] || fail "no lines file: $(head -n3 "$scratch/lines.txt")"
rows=$(grep -c -v '^#' "$scratch/lines.txt" || true)
[ "$rows" -ge 1 ] || fail "detect-edges found no seam on the T-joint sample"
grep -q '"lines"' "$scratch/report.json" || fail "no report"

# The man pages are readable roff with the version.
for page in seamline seamline-cli; do
  # Read whole first: grep -q would stop early and pipefail count zcat's SIGPIPE.
  text=$(zcat "$root/usr/share/man/man1/$page.1.gz") || fail "$page.1.gz is not gzip"
  grep -q "^\.TH .*\"Seamline $version\"" <<<"$text" || fail "$page.1.gz has no title line with $version"
done
bash "$(dirname "$0")/man_paths.sh" "$root" || fail "a man page names a file the package does not have"
echo "the .deb works: $rows seam(s) on the installed sample"
