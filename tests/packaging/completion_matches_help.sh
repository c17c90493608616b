#!/usr/bin/env bash
# SPDX-License-Identifier: MIT
# The bash completion (packaging/bash-completion/odomice) against the program:
#  - `odomice <TAB>` offers exactly the subcommands `odomice --help` lists;
#  - `odomice SUB -<TAB>` offers exactly the options `odomice SUB --help` lists;
#  - an option whose help names its values ({a,b} or a|b|c) completes to them.
# Usage: completion_matches_help.sh ODOMICE COMPLETION_SCRIPT
set -euo pipefail
odomice=$1
# shellcheck source=/dev/null
source "$2"
failed=0

# What the completion offers for the words "$@" (the last one is completed).
complete_words() {
  COMP_WORDS=(odomice "$@")
  COMP_CWORD=$#
  COMPREPLY=()
  _odomice
  printf '%s\n' "${COMPREPLY[@]}" | sort -u
}

same() {  # NAME EXPECTED ACTUAL
  if [[ "$2" != "$3" ]]; then
    echo "FAIL: $1"
    diff <(echo "$2") <(echo "$3") | sed 's/^</  help:/; s/^>/  completion:/' | grep -v '^[0-9]' || true
    failed=1
  fi
}

top_help=$("$odomice" --help)
subs=$(sed -n '/^Subcommands:/,$p' <<<"$top_help" | sed -n 's/^  \([a-z][a-z-]*\) .*/\1/p' | sort -u)
[[ $(wc -l <<<"$subs") -ge 9 ]] || { echo "FAIL: found no subcommand list in odomice --help:"; echo "$top_help"; exit 1; }
same "subcommands" "$subs" "$(complete_words '')"
# The options of a help text: the first word of each line of its Options
# section that starts with a dash ("-o,--output TEXT ...": -o and --output).
options_of() {
  sed -n '/^Options:/,/^Subcommands:/p' | grep -E '^  +-' | awk '{print $1}' | tr ',' '\n' | sort -u
}
top_opts=$(options_of <<<"$top_help")
same "odomice options" "$top_opts" "$(complete_words -)"

for sub in $subs; do
  help=$("$odomice" "$sub" --help)
  opts=$(options_of <<<"$help")
  [[ -n $opts ]] || { echo "FAIL: no options in odomice $sub --help"; failed=1; continue; }
  same "odomice $sub options" "$opts" "$(complete_words "$sub" -)"
  # Fixed value sets: CLI11 prints IsMember as TEXT:{a,b}; the scenario's
  # description lists a|b|c.
  while IFS= read -r line; do
    opt=$(grep -oE -- '--[a-z][a-z-]*' <<<"$line" | head -1)
    set_=$(grep -oE ':\{[^}]*\}' <<<"$line" | tr -d ':{} ' | tr ',' '\n' || true)
    [[ -n $set_ ]] || set_=$(grep -oE '[a-z-]+(\|[a-z-]+)+' <<<"$line" | head -1 | tr '|' '\n' || true)
    [[ -n $set_ ]] || continue
    same "odomice $sub $opt values" "$(sort -u <<<"$set_")" "$(complete_words "$sub" "$opt" '')"
  done < <(sed -n '/^Options:/,$p' <<<"$help" | grep -E '^  +-.*(:\{|[a-z]\|[a-z])')
done
[[ $failed -eq 0 ]] && echo "completion matches odomice --help for: $(echo $subs)"
exit $failed
