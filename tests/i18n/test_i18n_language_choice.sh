#!/bin/sh
# Which language vgr-operator speaks (its --help, which needs no display): the system's (LANG,
# LANGUAGE), a --language that overrides it, English without a translation, and the window's
# remembered choice (QSettings ui/language) between the two. A settings folder of its own.
# Usage: test_i18n_language_choice.sh VGR_OPERATOR
set -eu
exe="$1"
scratch="$(mktemp -d)"
trap 'rm -rf "$scratch"' EXIT
export XDG_CONFIG_HOME="$scratch/config"
fail() { echo "FAIL: $*"; exit 1; }
german='Ohne Fenster laufen'
chinese='不打开窗口运行'
english='Run without a window'
speaks() {  # speaks TEXT ENV... -- ARGS...: --help under ENV contains TEXT
  text="$1"; shift
  out="$(env "$@" --help)" || fail "$* --help exited with $?"
  echo "$out" | grep -q "$text" || { echo "$out" | head -12; fail "$* --help does not say '$text'"; }
  echo "ok: $* -> '$text'"
}
speaks "$english" LANG=C.UTF-8 LANGUAGE= LC_ALL= "$exe"
speaks "$german" LANG=de_DE.UTF-8 LANGUAGE= LC_ALL= "$exe"
speaks "$chinese" LANG=zh_CN.UTF-8 LANGUAGE= LC_ALL= "$exe"
speaks "$german" LANG=C.UTF-8 LANGUAGE=de LC_ALL= "$exe"
speaks "$english" LANG=fr_FR.UTF-8 LANGUAGE= LC_ALL= "$exe"
speaks "$chinese" LANG=de_DE.UTF-8 LANGUAGE= LC_ALL= "$exe" --language zh_CN
speaks "$english" LANG=de_DE.UTF-8 LANGUAGE= LC_ALL= "$exe" --language=en
# The window's remembered choice, as View → Language writes it.
mkdir -p "$XDG_CONFIG_HOME/vgr"
printf '[ui]\nlanguage=de\n' > "$XDG_CONFIG_HOME/vgr/vgr-operator.conf"
speaks "$german" LANG=C.UTF-8 LANGUAGE= LC_ALL= "$exe"
speaks "$english" LANG=C.UTF-8 LANGUAGE= LC_ALL= "$exe" --language en
echo "OK"
