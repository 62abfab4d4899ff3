#!/usr/bin/env bash
# `zermelo completion bash` is valid bash (bash -n) and, sourced, completes a subcommand and a
# subcommand's flag; `zermelo completion zsh` is a #compdef script naming the same words.
# Usage: completion_check.sh ZERMELO_BINARY
set -euo pipefail
zermelo=$1
script=$(mktemp)
trap 'rm -f "$script"' EXIT
"$zermelo" completion bash >"$script"
bash -n "$script"
# shellcheck source=/dev/null
source "$script"
complete_words() {  # complete_words WORD... : COMPREPLY for the last word
  COMP_WORDS=(zermelo "$@")
  COMP_CWORD=$#
  _zermelo
  echo "${COMPREPLY[*]}"
}
[[ $(complete_words pla) == "plan" ]] || { echo "FAIL: 'pla' -> $(complete_words pla)"; exit 1; }
[[ $(complete_words plan --fore) == "--forecast" ]] ||
  { echo "FAIL: 'plan --fore' -> $(complete_words plan --fore)"; exit 1; }
[[ $(complete_words --server h:1 departure --win) == "--window" ]] ||
  { echo "FAIL: 'departure --win'"; exit 1; }
[[ -z $(complete_words sample --window) ]] || { echo "FAIL: sample has no --window"; exit 1; }
zsh=$("$zermelo" completion zsh)
[[ $zsh == "#compdef zermelo"* && $zsh == *"plan) compadd -- "*"--forecast"* ]] ||
  { echo "FAIL: zsh script"; exit 1; }
if "$zermelo" completion fish 2>"$script"; then echo "FAIL: fish accepted"; exit 1; fi
grep -q "^zermelo: completion: SHELL 'fish' is not one of bash, zsh$" "$script" ||
  { echo "FAIL: fish error: $(cat "$script")"; exit 1; }
echo "ok: completion scripts"
