#!/bin/sh
# The installed vgr-operator must never load Qt5 (Debian's VTK Qt module and opencv_highgui pull
# it in). Usage: test_app_loads_no_qt5.sh BUILD_DIR XVFB_RUN
#  1. install into a fresh prefix; ldd must show libQt6Core and no libQt5;
#  2. run the window for 1 s with LD_DEBUG=libs: no libQt5 may be loaded at run time either
#     (platform and image plugins are loaded with dlopen, which ldd cannot see).
set -eu
build="$1"
xvfb="$2"
prefix="$(mktemp -d)"
# Xvfb (started by xvfb-run, and writing LD_DEBUG files too) may still be exiting when this
# script ends: removing the folder is retried once, and never decides the test's outcome.
trap 'rm -rf "$prefix" 2>/dev/null || { sleep 1; rm -rf "$prefix"; } || true' EXIT

cmake --install "$build" --prefix "$prefix" > "$prefix/install.log" 2>&1 ||
  { cat "$prefix/install.log"; echo "FAIL: cmake --install $build failed"; exit 1; }
exe="$prefix/bin/vgr-operator"
[ -x "$exe" ] || { echo "FAIL: $exe was not installed"; exit 1; }

ldd "$exe" > "$prefix/ldd.txt"
if ! grep -q 'libQt6Core' "$prefix/ldd.txt"; then
  echo "FAIL: ldd $exe shows no libQt6Core: the check would pass vacuously"; exit 1
fi
if grep 'libQt5' "$prefix/ldd.txt"; then
  echo "FAIL: ldd $exe lists the Qt5 libraries above"; exit 1
fi

# A private settings directory, so no remembered cell or window state is involved.
export XDG_CONFIG_HOME="$prefix/config"
# Under the asan preset the window runs with Mesa's DRI driver preloaded, as the GUI tests do
# (VGR_GUI_TEST_PRELOAD, tests/CMakeLists.txt); the window's process only, not Xvfb's.
set --
if [ -n "${VGR_GUI_TEST_PRELOAD:-}" ]; then set -- env "LD_PRELOAD=$VGR_GUI_TEST_PRELOAD"; fi
LD_DEBUG=libs LD_DEBUG_OUTPUT="$prefix/ld" \
  "$xvfb" -a -s "-screen 0 1600x1000x24" "$@" "$exe" --scenario paper-tracking --quit-after 1 \
  > "$prefix/run.log" 2>&1 ||
  { cat "$prefix/run.log"; echo "FAIL: the window did not run for 1 s"; exit 1; }
# LD_DEBUG_OUTPUT writes one file per process (xvfb-run's helpers too): look at all of them.
if ! cat "$prefix"/ld.* | grep -q 'calling init: .*libQt6Widgets'; then
  echo "FAIL: the run loaded no libQt6Widgets: the check would pass vacuously"; exit 1
fi
if cat "$prefix"/ld.* | grep 'calling init: .*libQt5'; then
  echo "FAIL: the running window loaded the Qt5 libraries above"; exit 1
fi
echo "OK: $(grep -c 'libQt6' "$prefix/ldd.txt") Qt6 libraries linked, no Qt5 linked or loaded"
