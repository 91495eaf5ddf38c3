#!/usr/bin/env bash
# Runs one case of the bad-input corpus (tests/bad_input/<area>_<what>.pov) and checks it.
# Usage, from the repo root: tests/bad_input/run_case.sh PSSRAY_BINARY tests/bad_input/<case>.pov
#
# The case file's leading comment lines say what must happen:
#   // expect: TEXT    one or more; each TEXT must appear verbatim in pssray's stderr
#   // exit: N         the exit code (default 1)
#   // args: ...       extra pssray arguments (split on blanks, no quoting)
#   // seconds: N      time bound (default 30)
# pssray runs as `pssray <case> -o <fresh tmpdir>/out.png -q <args>`; afterwards the tmpdir must
# be empty: a failed run leaves no image and no temporary file.
set -uo pipefail

if [ $# -ne 2 ]; then
  echo "usage: $0 PSSRAY_BINARY tests/bad_input/<case>.pov" >&2
  exit 2
fi
binary=$1
case_file=$2
fail() {
  echo "bad_input $case_file: FAILED: $1" >&2
  exit 1
}
[ -x "$binary" ] || fail "pssray binary '$binary' is not executable"
[ -f "$case_file" ] || fail "no case file '$case_file' (run from the repo root)"

# The header: every '// key: value' line, wherever it is in the leading comment block.
expects=()
exit_code=1
args=""
seconds=30
while IFS= read -r line; do
  case "$line" in
    "// expect: "*) expects+=("${line#// expect: }") ;;
    "// exit: "*) exit_code=${line#// exit: } ;;
    "// args: "*) args=${line#// args: } ;;
    "// seconds: "*) seconds=${line#// seconds: } ;;
    //*) ;;
    *) break ;;
  esac
done <"$case_file"
[ ${#expects[@]} -gt 0 ] || fail "the case has no '// expect:' line (every case must name the message it expects)"
[[ "$exit_code" =~ ^[0-9]+$ ]] || fail "'// exit: $exit_code' is not a number"
[[ "$seconds" =~ ^[0-9]+$ ]] || fail "'// seconds: $seconds' is not a number"

out_dir=$(mktemp -d "${TMPDIR:-/tmp}/pssray_bad_input.XXXXXX") || fail "cannot create a temporary folder"
stderr_file=$(mktemp "${TMPDIR:-/tmp}/pssray_bad_input_err.XXXXXX") || fail "cannot create a temporary file"
trap 'rm -rf "$out_dir" "$stderr_file"' EXIT

start_ms=$(($(date +%s%N) / 1000000))
# shellcheck disable=SC2086  # args is split on blanks on purpose
timeout --kill-after=5 "$seconds" "$binary" "$case_file" -o "$out_dir/out.png" -q $args \
  >/dev/null 2>"$stderr_file"
actual_exit=$?
elapsed_ms=$(($(date +%s%N) / 1000000 - start_ms))

show_stderr() {
  echo "--- pssray stderr ---" >&2
  cat "$stderr_file" >&2
  echo "--- end of stderr ---" >&2
}

problems=0
if [ "$actual_exit" -eq 124 ] || [ "$actual_exit" -eq 137 ]; then
  echo "bad_input $case_file: FAILED: not finished within $seconds s (timeout, exit $actual_exit)" >&2
  problems=1
elif [ "$actual_exit" -ne "$exit_code" ]; then
  echo "bad_input $case_file: FAILED: exit code $actual_exit, expected $exit_code" >&2
  problems=1
fi
for text in "${expects[@]}"; do
  if ! grep -qF -- "$text" "$stderr_file"; then
    echo "bad_input $case_file: FAILED: stderr lacks the expected text: $text" >&2
    problems=1
  fi
done
left=$(ls -A "$out_dir")
if [ -n "$left" ]; then
  echo "bad_input $case_file: FAILED: files left in the output folder: $left" >&2
  problems=1
fi
if [ "$problems" -ne 0 ]; then
  show_stderr
  exit 1
fi
echo "bad_input $case_file: ok (exit $actual_exit, $elapsed_ms ms)"
