#!/usr/bin/env bash
# scripts/slurm/campelo-batch.sbatch builds the tasks' shell command from its arguments: a
# manifest path with spaces, a quote and $(…) must reach campelo as one word, and SHARDS must be
# a whole number (an injected '1;echo INJECTED' ran before). A stand-in sbatch on PATH records
# each --wrap command; /bin/sh then runs it with a stand-in campelo that prints its arguments.
# Needs no Slurm. Usage: sbatch_quoting_test.sh SOURCE_DIR
set -uo pipefail
script=$(realpath "$1")/scripts/slurm/campelo-batch.sbatch
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
failed=0
fail() { echo "FAIL: $*"; failed=1; }
mkdir -p "$work/bin" "$work/it's a \$(touch PWNED) dir"
cat >"$work/bin/sbatch" <<'SH'
#!/usr/bin/env bash
for a in "$@"; do case $a in --wrap=*) printf '%s\n' "${a#--wrap=}" >>"$SBATCH_LOG" ;; esac; done
echo 42
SH
cat >"$work/bin/fake-campelo" <<'SH'
#!/usr/bin/env bash
printf '[%s]' "$@" >>"$ARGS_LOG"; echo >>"$ARGS_LOG"
SH
chmod +x "$work/bin/sbatch" "$work/bin/fake-campelo"
manifest="$work/it's a \$(touch PWNED) dir/m.json"
echo '{}' >"$manifest"
export PATH="$work/bin:$PATH" SBATCH_LOG="$work/wraps" ARGS_LOG="$work/args" CAMPELO="$work/bin/fake-campelo"

out=$("$script" "$manifest" 3 2>&1) || fail "a path with a quote, spaces and \$(…) was refused: $out"
[[ $(wc -l <"$work/wraps") == 2 ]] || fail "expected two submissions, got: $(cat "$work/wraps")"
cd "$work"
while IFS= read -r wrap; do SLURM_ARRAY_TASK_ID=2 sh -c "$wrap"; done <"$work/wraps"
expected="[batch][$manifest][--shard][2/3][--resume][-q]
[batch][$manifest][--shard][1/3][--merge]"
[[ $(cat "$work/args") == "$expected" ]] || fail "campelo got $(cat "$work/args"), not $expected"
[[ ! -e "$work/PWNED" && ! -e "$work/it's a \$(touch PWNED) dir/PWNED" ]] || fail "the path's \$(…) ran"

: >"$work/wraps"
for shards in '1;echo INJECTED-$(id -un)' 0 -3 2.5 'x y'; do
  "$script" "$manifest" "$shards" >"$work/out" 2>&1
  rc=$?
  [[ $rc == 2 ]] || fail "SHARDS '$shards': exit $rc, not 2"
  grep -q "SHARDS must be a whole number" "$work/out" || fail "SHARDS '$shards': $(cat "$work/out")"
done
[[ ! -s "$work/wraps" ]] || fail "a bad SHARDS was submitted: $(cat "$work/wraps")"
"$script" "$work/absent.json" >"$work/out" 2>&1
[[ $? == 2 ]] && grep -q "no such manifest" "$work/out" || fail "an absent manifest: $(cat "$work/out")"
((failed == 0)) && echo "sbatch quoting: a path with ' \$(…) and spaces reaches campelo whole; 5 bad SHARDS refused"
exit $failed
