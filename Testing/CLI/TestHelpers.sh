# Shared by the command-line test scripts (sourced; they set $work first): a failure counter,
# fail MESSAGE, and expect_status STATUS DESCRIPTION COMMAND... (stdout and stderr of COMMAND in
# $work/stdout and $work/stderr).
failures=0
fail() {
  echo "FAIL: $*"
  failures=$((failures + 1))
}
expect_status() { # expected-status description command...
  local expected="$1" description="$2"
  shift 2
  "$@" >"$work/stdout" 2>"$work/stderr"
  local status=$?
  [ "$status" -eq "$expected" ] || fail "$description: exit status $status, expected $expected ($(head -c 300 "$work/stderr"))"
}
