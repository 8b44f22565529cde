#!/usr/bin/env bash
# Installs the Debian 12 packages vgr-operator builds, tests and runs with.
# Idempotent: it asks apt only for what is missing, so a ready machine pays nothing.
#   --fuzz   also clang and libFuzzer, for the `fuzz` preset (the release build stays on GCC)
set -euo pipefail

packages=(
  build-essential cmake ninja-build ccache pkg-config clang-format git
  qt6-base-dev qt6-charts-dev qt6-tools-dev qt6-tools-dev-tools qt6-l10n-tools
  libgl-dev libglx-mesa0 libgl1-mesa-dri
  # Qt's SVG icon engine: the tool bar and transport icons are SVG.
  libqt6svg6
  # Qt6Charts' CMake config needs Qt6OpenGL's, which qt6-charts-dev does not pull in.
  libqt6opengl6-dev
  libvtk9-dev libopencv-dev libeigen3-dev nlohmann-json3-dev
  # PCL: only for the PCD interoperability test and vgr-bench (the app does not link it).
  libpcl-dev
  # Calibration: ChArUco boards, and the real stereo pairs its test calibrates.
  libopencv-contrib-dev opencv-doc
  # ABB EGM: the protocol's protobuf messages.
  libprotobuf-dev protobuf-compiler
  xvfb xauth xdotool
  # The Debian package: cpack's dpkg-shlibdeps, and the checks of its desktop entry and metainfo.
  dpkg-dev appstream desktop-file-utils
  # The window in Simplified Chinese (test_app_languages): a CJK font; Qt's own translations.
  fonts-wqy-microhei qt6-translations-l10n
)
for arg in "$@"; do
  case "$arg" in
    --fuzz) packages+=(clang libclang-rt-14-dev) ;;
    *) echo "install-deps.sh: unknown option '$arg' (expected --fuzz)" >&2; exit 2 ;;
  esac
done

missing=()
for p in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
[ ${#missing[@]} -eq 0 ] && exit 0

echo "Installing missing packages: ${missing[*]}"
sudo_cmd=()
[ "$(id -u)" -ne 0 ] && sudo_cmd=(sudo)
export DEBIAN_FRONTEND=noninteractive
"${sudo_cmd[@]}" apt-get update -qq
"${sudo_cmd[@]}" apt-get install -y -qq --no-install-recommends "${missing[@]}"
