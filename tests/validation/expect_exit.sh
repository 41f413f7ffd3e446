#!/bin/sh
# expect_exit.sh CODE REGEX COMMAND [ARGS...]: runs the command and passes when it exits with
# CODE and its output (stdout and stderr) matches the extended regular expression REGEX.
code=$1
regex=$2
shift 2
output=$("$@" 2>&1)
status=$?
printf '%s\n' "$output"
if [ "$status" -ne "$code" ]; then
  echo "expect_exit.sh: exit status $status, expected $code" >&2
  exit 1
fi
if ! printf '%s\n' "$output" | grep -Eq -- "$regex"; then
  echo "expect_exit.sh: the output does not match '$regex'" >&2
  exit 1
fi
exit 0
