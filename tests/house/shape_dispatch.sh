#!/bin/bash
# The shape dispatch is checked by the compiler: tests/house/shape_dispatch.cpp compiles as it is
# and fails to compile with any one shape kind left out of a kernel, a visitor or a switch.
# usage: shape_dispatch.sh CXX SOURCE_DIR
set -u
cxx=$1
src=$2
flags=(-std=c++20 -fsyntax-only -Wall -Werror=switch -I"$src/src")
file="$src/tests/house/shape_dispatch.cpp"
if ! "$cxx" "${flags[@]}" "$file"; then
    echo "shape_dispatch: the complete dispatch does not compile" >&2
    exit 1
fi
for drop in DROP_KERNEL_OVERLOAD DROP_VISITOR_CASE DROP_SWITCH_CASE; do
    if out=$("$cxx" "${flags[@]}" -D"$drop" "$file" 2>&1); then
        echo "shape_dispatch: $drop compiled: a kind left out goes unnoticed" >&2
        exit 1
    fi
    # It failed for the reason meant, not for another.
    case $drop in
        DROP_SWITCH_CASE) want="not handled in switch" ;;
        *) want="Csg" ;;
    esac
    if ! grep -q "$want" <<<"$out"; then
        echo "shape_dispatch: $drop failed, but not on the missing kind:" >&2
        echo "$out" | head -5 >&2
        exit 1
    fi
    echo "shape_dispatch: $drop refused, as it should be"
done
