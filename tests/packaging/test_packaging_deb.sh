#!/bin/sh
# The Debian package: cpack -G DEB from this build, unpacked with dpkg -x into a scratch root.
# It must hold the executables, the desktop entry, the AppStream metainfo (valid), the hicolor
# SVG icon, the man page and the translations (German and Simplified Chinese); recommend a CJK
# font; carry the project's homepage, no placeholder; depend on runtime packages only (from
# dpkg-shlibdeps, no -dev); and its vgr-operator must print the project's version and a --help
# that lists every option of the man page (both come from one option table).
# Usage: test_packaging_deb.sh BUILD_DIR VERSION APP_ID
set -eu
build="$1"
version="$2"
app_id="$3"
scratch="$(mktemp -d)"
trap 'rm -rf "$scratch"' EXIT
fail() { echo "FAIL: $*"; exit 1; }

start=$(date +%s)
cpack --config "$build/CPackConfig.cmake" -G DEB -B "$scratch/out" > "$scratch/cpack.log" 2>&1 ||
  { cat "$scratch/cpack.log"; fail "cpack -G DEB failed"; }
echo "cpack took $(( $(date +%s) - start )) s"
deb="$(ls "$scratch"/out/vgr-operator_"$version"_*.deb 2>/dev/null | head -n 1)"
[ -f "$deb" ] || { ls -l "$scratch/out"; fail "no vgr-operator_${version}_*.deb was made"; }
echo "package: $(basename "$deb"), $(du -k "$deb" | cut -f1) kB"

depends="$(dpkg-deb -f "$deb" Depends)"
echo "Depends: $depends"
echo "$depends" | grep -q 'libqt6widgets6' || fail "Depends lacks libqt6widgets6: shlibdeps did not run"
echo "$depends" | grep -q 'libvtk9' || fail "Depends lacks VTK's runtime library"
if echo "$depends" | tr ',' '\n' | grep -- '-dev'; then fail "Depends names -dev packages"; fi

root="$scratch/root"
dpkg -x "$deb" "$root"
for f in \
  usr/bin/vgr-operator \
  usr/bin/vgr-egm-sim \
  usr/bin/vgr-campaign \
  "usr/share/applications/$app_id.desktop" \
  "usr/share/metainfo/$app_id.metainfo.xml" \
  "usr/share/icons/hicolor/scalable/apps/$app_id.svg" \
  usr/share/man/man1/vgr-operator.1.gz \
  usr/share/vgr-operator/translations/vgr-operator_de.qm \
  usr/share/vgr-operator/translations/vgr-operator_zh_CN.qm; do
  [ -s "$root/$f" ] || fail "the package lacks $f"
done
if find "$root" -name '*.a' -o -name 'test_*' | grep .; then fail "the package holds test files"; fi

recommends="$(dpkg-deb -f "$deb" Recommends)"
echo "Recommends: $recommends"
echo "$recommends" | grep -q 'fonts-noto-cjk\|fonts-wqy' || fail "Recommends lacks a CJK font for the Chinese window"
metainfo="$root/usr/share/metainfo/$app_id.metainfo.xml"
if grep -Ein 'example\.(com|org|net)|TODO|FIXME|@[A-Z_]+@' "$metainfo"; then
  fail "the metainfo holds a placeholder"
fi
homepage="$(dpkg-deb -f "$deb" Homepage)"
grep -q "<url type=\"homepage\">$homepage</url>" "$metainfo" ||
  fail "the metainfo's homepage is not the package's ($homepage)"
appstreamcli validate --no-net "$root/usr/share/metainfo/$app_id.metainfo.xml" ||
  fail "appstreamcli validate refuses the metainfo"
desktop-file-validate "$root/usr/share/applications/$app_id.desktop" ||
  fail "desktop-file-validate refuses the desktop entry"
grep -q "^Icon=$app_id$" "$root/usr/share/applications/$app_id.desktop" ||
  fail "the desktop entry does not name the icon $app_id"

exe="$root/usr/bin/vgr-operator"
out="$("$exe" --version)" || fail "--version exited with $?"
[ "$out" = "vgr-operator $version" ] || fail "--version printed '$out', expected 'vgr-operator $version'"
"$exe" --help > "$scratch/help.txt" || fail "--help exited with $?"
zcat "$root/usr/share/man/man1/vgr-operator.1.gz" > "$scratch/man.txt"
grep -q '^\.SH OPTIONS' "$scratch/man.txt" || fail "the man page has no OPTIONS section"
grep -q "vgr-operator $version" "$scratch/man.txt" || fail "the man page does not carry the version"
# Options named in the man page (\-\-name) and in --help (--name): the same set.
sed -n 's/^\.B \\-\\-\([a-z\\-]*\).*/\1/p' "$scratch/man.txt" | sed 's/\\//g' | sort -u > "$scratch/man-options"
grep -o '^ *\(-[a-zA-Z], \)\?--[a-z-]*' "$scratch/help.txt" | sed 's/.*--//' | sort -u > "$scratch/help-options"
[ "$(wc -l < "$scratch/man-options")" -ge 30 ] || fail "the man page lists only $(wc -l < "$scratch/man-options") options"
missing="$(comm -23 "$scratch/man-options" "$scratch/help-options")"
[ -z "$missing" ] || fail "--help lacks options of the man page: $missing"
extra="$(comm -13 "$scratch/man-options" "$scratch/help-options" | grep -v '^\(help\|help-all\|version\)$' || true)"
[ -z "$extra" ] || fail "the man page lacks options of --help: $extra"
echo "OK: $(wc -l < "$scratch/man-options") options in --help and the man page"
