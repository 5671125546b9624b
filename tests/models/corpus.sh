#!/usr/bin/env bash
# Every model file of a corpus (by default Debian's assimp-testmodels, /usr/share/assimp/models)
# through `paprsek render`, as a user would give it: each file assimp claims by extension must
# render (exit 0, something in view) or be refused in one line that says why (exit 1); a crash,
# a hang (over 60 s), a run over 2 GB, a multi-line refusal, a refusal that leaves an image, or
# an empty image fails the run. Report columns: verdict, exit code, time, peak memory, file, the
# first line of stderr that is no note or warning.
# Usage: corpus.sh PAPRSEK [MODELS_DIR] [REPORT.tsv]. Exit 77 (skipped) without the corpus.
set -uo pipefail
paprsek=$1
dir=${2:-/usr/share/assimp/models}
report=${3:-/dev/null}
[ -d "$dir" ] || { echo "corpus: no $dir (apt-get install assimp-testmodels)"; exit 77; }
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT

# assimp's own extension list (the one paprsek dispatches by), lower case.
exts=$("$paprsek" info --model-formats)
one() {  # FILE -> a report line: verdict, exit code, seconds, peak MB, file, message
    local f=$1 out err rc start secs mb verdict msg lines
    out="$work/$(echo "$f" | md5sum | cut -c1-12)"
    start=$(date +%s%N)
    # The peak memory through GNU time where it is installed (Debian's `time`), else unmeasured.
    local measure=()
    [ -x /usr/bin/time ] && measure=(/usr/bin/time -f "%M" -o "$out.mem")
    "${measure[@]}" timeout -s KILL 60 \
        "$paprsek" render "$f" --size 160x120 -o "$out.png" -q \
        >"$out.out" 2>"$out.err"
    rc=$?
    secs=$(( ($(date +%s%N) - start) / 1000000 ))
    mb=$(( $(tail -n1 "$out.mem" 2>/dev/null | grep -E '^[0-9]+$' || echo 0) / 1024 ))
    lines=$(grep -vc '^\(note\|warning\): ' "$out.err")
    msg=$(grep -v '^\(note\|warning\): ' "$out.err" | head -n1 | cut -c1-300)
    verdict=ok
    if [ "$rc" -eq 0 ]; then
        if grep -q 'nothing in view' "$out.err"; then verdict="FAIL(empty image)"; fi
        [ -s "$out.png" ] || verdict="FAIL(no image)"
    elif [ "$rc" -eq 1 ]; then
        [ "$lines" -eq 1 ] || verdict="FAIL(refusal of $lines lines)"
        [ -e "$out.png" ] && verdict="FAIL(half-written image)"
    else
        verdict="FAIL(exit $rc)"
    fi
    [ "$mb" -le 2048 ] || verdict="FAIL(${mb} MB)"
    printf '%s\t%s\t%s ms\t%s MB\t%s\t%s\n' "$verdict" "$rc" "$secs" "$mb" "${f#"$dir"/}" "$msg"
}
export -f one
export paprsek dir work
find "$dir" -type f | LC_ALL=C sort | while IFS= read -r f; do
    name=$(basename "$f" | tr 'A-Z' 'a-z')
    for e in $exts; do
        case "$name" in *."$e") printf '%s\0' "$f"; break ;; esac
    done
done | xargs -0 -P "$(nproc)" -I{} bash -c 'one "$1"' _ {} | LC_ALL=C sort -t$'\t' -k5 >"$work/report"
cp "$work/report" "$report" 2>/dev/null || true
total=$(wc -l <"$work/report")
rendered=$(awk -F'\t' '$1 == "ok" && $2 == 0' "$work/report" | wc -l)
refused=$(awk -F'\t' '$1 == "ok" && $2 == 1' "$work/report" | wc -l)
failed=$(grep -c '^FAIL' "$work/report")
grep '^FAIL' "$work/report"
echo "corpus: $total model files: $rendered rendered, $refused refused in one line, $failed failed"
[ "$total" -gt 0 ] && [ "$failed" -eq 0 ]
