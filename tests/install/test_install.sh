#!/usr/bin/env bash
# `cmake --install` into a temporary prefix, then paprsek as a user of the installed copy runs it:
# it finds its scenes under PREFIX/share/paprsek (not in the source tree), renders from there,
# and its man page and bash completion are in place and work.
# test_install.sh BUILD_DIR
set -euo pipefail
build=$1
prefix=$(mktemp -d /tmp/paprsek-install.XXXXXX)
trap 'rm -rf "$prefix"' EXIT
cmake --install "$build" --prefix "$prefix" >/dev/null
exe=$prefix/bin/paprsek
fail() { echo "install test: $*" >&2; exit 1; }
for f in bin/paprsek share/paprsek/scenes/scene1.json share/paprsek/textures/bricks.png \
         share/paprsek/meshes/pyramid.obj share/bash-completion/completions/paprsek \
         share/man/man1/paprsek.1; do
    [ -e "$prefix/$f" ] || fail "$f was not installed"
done

# The assets are the installed ones, whatever the source tree holds.
env -u PAPRSEK_ASSETS "$exe" info | grep -qxF "assets: $prefix/share/paprsek" ||
    fail "the installed paprsek does not find its assets under $prefix/share/paprsek"
env -u PAPRSEK_ASSETS "$exe" render "$prefix/share/paprsek/scenes/scene2.json" --size 64x48 -q \
    -o "$prefix/out.png"
[ -s "$prefix/out.png" ] || fail "no image rendered from the installed scene"
# bench's default scenes are the installed thesis scenes and a generated terrain.
out=$(env -u PAPRSEK_ASSETS "$exe" bench --size 32x24 --seconds 0 --warmup 0 --lights none \
      --only trace --gl osmesa)
for n in 1 2 3; do
    grep -q "| scene$n | trace |" <<<"$out" || fail "bench did not run the installed scene$n"
done
grep -q "| terrain1000000 | trace |" <<<"$out" || fail "bench did not run its generated terrain"

# The man page names every subcommand; the completion completes them, their options and words.
for sub in render view sweep bench report info generate; do
    grep -q "^\.SS $sub" "$prefix/share/man/man1/paprsek.1" || fail "man page lacks $sub"
done
# And the sections a user looks for: the viewer's keys (one of them), exit codes, files, examples.
for section in "VIEWER KEYS" "EXIT STATUS" "ENVIRONMENT" "FILES" "EXAMPLES"; do
    grep -q "^\.SH \"\?$section" "$prefix/share/man/man1/paprsek.1" || fail "man page lacks $section"
done
grep -q "textures on/off" "$prefix/share/man/man1/paprsek.1" || fail "man page lacks the viewer's T key"
source "$prefix/share/bash-completion/completions/paprsek"
complete_words() {  # the words of a command line, the last one being completed
    COMP_WORDS=("$@")
    COMP_CWORD=$((${#COMP_WORDS[@]} - 1))
    COMPREPLY=()
    _paprsek
    echo "${COMPREPLY[*]}"
}
[ "$(complete_words paprsek re)" = "render report" ] || fail "subcommands: $(complete_words paprsek re)"
[[ " $(complete_words paprsek render --prim) " == *" --primary "* ]] || fail "options of render"
[ "$(complete_words paprsek render --primary id-e)" = "id-exact" ] || fail "--primary's words"
[ "$(complete_words paprsek generate s)" = "spheres" ] || fail "generate's subcommands"
[[ " $(complete_words paprsek generate spheres --c) " == *" --count "* ]] || fail "nested options"
echo "install test: installed under $prefix and ran from there"
