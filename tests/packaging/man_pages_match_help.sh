#!/usr/bin/env bash
# SPDX-License-Identifier: MIT
# The man pages and docs/cli.md against the programs:
#  - `man -l` renders odomice.1.gz and odomice-gui.1.gz (the pages as
#    installed: version filled in, gzipped) without a warning, with the
#    project version in the footer;
#  - every subcommand of `odomice --help` has its section (odomice(1): "odomice
#    SUB" under SUBCOMMANDS; docs/cli.md: "## odomice SUB") and every option of
#    `odomice SUB --help` is described in that section: an item of its own
#    (a man tagged paragraph "-o, --output FILE", a cli.md table row
#    "| `-o`, `--output FILE` |"), not only named in the synopsis; -h/--help,
#    which every subcommand has, once under OPTIONS;
#  - every option of `odomice-gui --help` appears in odomice-gui(1).
# Usage: man_pages_match_help.sh VERSION ODOMICE MAN_DIR CLI_MD [ODOMICE_GUI]
set -euo pipefail
version=$1 odomice=$2 man_dir=$3 cli_md=$4 gui=${5:-}
failed=0
fail() { echo "FAIL: $*"; failed=1; }

# A page as text: ASCII (so \- is "-"), wide, no overstrike.
render() {
  local err
  err=$(LC_ALL=C MANWIDTH=120 man --warnings -l "$1" 2>&1 >/dev/null) || true
  [[ -z $err ]] || fail "man -l $1 warns: $err"
  LC_ALL=C MANWIDTH=120 man -l "$1" 2>/dev/null | col -bx
}

# The first word(s) of each line of a --help text that start with a dash:
# CLI11 "-o,--output TEXT", Qt "-v, --version".
options_of() {
  sed -n '/^Options:/,/^Subcommands:/p' | grep -E '^  +-' | sed -E 's/^ +//; s/ *(<[^>]*>)?( {2,}| [A-Z].*|$).*//' |
    tr ',' '\n' | tr -d ' ' | grep -E '^-' | sort -u
}

# The option items of a rendered man section / a cli.md section.
man_items() { grep -E '^       -' || true; }
md_items() { grep -E '^\| `-' || true; }

# Every word of $2 (options) found in the text $3 as a whole word; $1 names it.
all_in() {
  local name=$1 text=$3 opt
  for opt in $2; do
    grep -qE -- "(^|[^A-Za-z0-9-])${opt}([^A-Za-z0-9-]|$)" <<<"$text" || fail "$name lacks $opt"
  done
}

odomice_txt=$(render "$man_dir/odomice.1.gz")
grep -qE "^odomice $version +[0-9-]+ +ODOMICE\(1\)$" <<<"$odomice_txt" ||
  fail "odomice(1) footer lacks the version $version: $(tail -n1 <<<"$odomice_txt")"
md=$(cat "$cli_md")

top_help=$("$odomice" --help)
subs=$(sed -n '/^Subcommands:/,$p' <<<"$top_help" | sed -n 's/^  \([a-z][a-z-]*\) .*/\1/p')
[[ $(wc -l <<<"$subs") -ge 9 ]] || { echo "FAIL: no subcommand list in odomice --help"; exit 1; }
options=$(sed -n '/^OPTIONS$/,/^[A-Z]/p' <<<"$odomice_txt")
all_in "odomice(1) OPTIONS" "$(options_of <<<"$top_help")" "$(man_items <<<"$options")"

for sub in $subs; do
  opts=$(options_of < <("$odomice" "$sub" --help) | grep -vxE -- '-h|--help')
  [[ -n $opts ]] || { fail "no options in odomice $sub --help"; continue; }
  # odomice(1): from "   odomice SUB" to the next subsection or section.
  section=$(awk -v h="   odomice $sub" '$0 == h {on = 1; next} on && /^(   )?[A-Za-z]/ {exit} on' <<<"$odomice_txt")
  [[ -n $section ]] || { fail "odomice(1) has no section 'odomice $sub'"; continue; }
  all_in "odomice(1) section 'odomice $sub'" "$opts" "$(man_items <<<"$section")"
  section=$(awk -v h="## odomice $sub" '$0 == h {on = 1; next} on && /^## / {exit} on' <<<"$md")
  [[ -n $section ]] || { fail "$cli_md has no section '## odomice $sub'"; continue; }
  all_in "$cli_md section 'odomice $sub'" "$opts" "$(md_items <<<"$section")"
done

if [[ -n $gui ]]; then
  gui_txt=$(render "$man_dir/odomice-gui.1.gz")
  grep -qE "^odomice $version +[0-9-]+ +ODOMICE-GUI\(1\)$" <<<"$gui_txt" || fail "odomice-gui(1) footer lacks $version"
  gui_opts=$(env -u DISPLAY -u WAYLAND_DISPLAY -u QT_QPA_PLATFORM "$gui" --help | options_of)
  [[ $(wc -l <<<"$gui_opts") -ge 5 ]] || fail "odomice-gui --help lists no options"
  all_in "odomice-gui(1) OPTIONS" "$gui_opts" "$(sed -n '/^OPTIONS$/,/^[A-Z]/p' <<<"$gui_txt" | man_items)"
  section=$(awk '$0 == "## odomice-gui" {on = 1; next} on && /^## / {exit} on' <<<"$md")
  all_in "$cli_md section 'odomice-gui'" "$gui_opts" "$(md_items <<<"$section")"
fi
[[ $failed -eq 0 ]] && echo "odomice(1), odomice-gui(1) and $cli_md describe every subcommand and option"
exit $failed
