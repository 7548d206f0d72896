#!/bin/sh
# The command line of a bench or validation program, as snowdem's own:
# --help exits 0 and lists each option given with its default (or as
# required), and each flag given after "--"; an unknown option exits 2 with
# the usage line on stderr.
#   cli_check.sh PROGRAM [--option ...] [-- --flag ...]
program=$1
shift
help=$("$program" --help) || { echo "FAIL: $program --help exited $?"; exit 1; }
fail=0
flags=false
for option in "$@"; do
    if [ "$option" = "--" ]; then flags=true; continue; fi
    line=$(printf '%s\n' "$help" | grep -E "^ +(-[a-z],)?$option( |$)")
    if [ -z "$line" ]; then
        echo "FAIL: $option is not in the help"; fail=1
    elif ! $flags && ! printf '%s\n' "$line" | grep -qE 'default: |required'; then
        echo "FAIL: $option states no default: $line"; fail=1
    fi
done
stderr=$(mktemp)
"$program" --no-such-option >/dev/null 2>"$stderr"
code=$?
if [ $code -ne 2 ]; then echo "FAIL: an unknown option exited $code, not 2"; fail=1; fi
if ! grep -q "^Usage: " "$stderr"; then echo "FAIL: no usage line on stderr:"; cat "$stderr"; fail=1; fi
rm -f "$stderr"
[ $fail -eq 0 ] && echo "ok: $program"
exit $fail
