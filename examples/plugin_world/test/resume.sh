#!/bin/sh
# The corridor run interrupted (SIGINT once its first checkpoints are on disk), continued
# with --resume, ends with the files of an uninterrupted run, byte for byte.
# usage: resume.sh MINDGRAPH ARCH OUT
set -eu
mg=$1
arch=$2
out=$3
rm -rf "$out"
mkdir -p "$out"
flags="--episodes 100000 --max-steps 300 --checkpoint-every 20000"
"$mg" run "$arch" $flags --out "$out/whole"
"$mg" run "$arch" $flags --out "$out/cut" &
pid=$!
# Wait for a checkpoint past the first (the one at episode 0), then interrupt.
for _ in $(seq 1 600); do
  if [ -f "$out/cut/checkpoint.bin" ] && [ "$(stat -c %s "$out/cut/checkpoint.bin")" -gt 0 ] &&
     grep -aq '"episodes_done":[1-9]' "$out/cut/checkpoint.bin" 2>/dev/null; then
    break
  fi
  sleep 0.05
done
kill -INT "$pid" 2>/dev/null || true
wait "$pid" || true
grep -q '"completed": *false' "$out/cut/run.json" ||
  { echo "the run was not interrupted (it ended before the signal): nothing to resume"; exit 1; }
"$mg" run --resume "$out/cut"
for f in train.csv test.csv test_trace.csv weights_last.csv weights_best.csv; do
  cmp "$out/whole/$f" "$out/cut/$f" || { echo "$f differs after --resume"; exit 1; }
done
echo "resumed run identical to the uninterrupted one"
