#!/usr/bin/env bash
# tests/tools/digest.sh [CSCENE]: one line per output of the scenes the test
# suite renders, dumps and exports, as "sha256  what".  A refactoring that
# must not change behaviour is checked by comparing two runs:
#
#   tests/tools/digest.sh >before.txt; (change, make); tests/tools/digest.sh >after.txt
#   diff before.txt after.txt
#
# Images are float EXR, one thread and four, so a change of even one bit in
# one pixel, or a dependence on the thread count, shows.
set -u
cd "$(dirname "$0")/../.." || exit 2
cscene=${1:-$PWD/build/cscene}
tmp=$(mktemp -d) || exit 2
trap 'rm -rf "$tmp"' EXIT
export CSCENE_PATH=

digest() { sha256sum "$1" | sed "s|  .*|  $2|"; }

# render WHAT SCENE [options]: the image's digest at -j 1 and -j 4
render() {
	local what=$1 scene=$2 j
	shift 2
	for j in 1 4; do
		if "$cscene" -q -j $j --exr-float -o "$tmp/out.exr" "$@" "$scene" 2>"$tmp/err"; then
			digest "$tmp/out.exr" "$what -j $j"
		else
			echo "failed  $what -j $j: $(head -1 "$tmp/err")"
		fi
		rm -f "$tmp/out.exr"
	done
}

for f in tests/render/*.csc tests/analytic/*.csc tests/stress/*.csc; do
	[ -e "$f" ] || continue
	args=$(sed -n '1s|^// args:||p' "$f")
	# shellcheck disable=SC2086
	render "$f" "$f" $args
done
for s in prism pool diamond crystal; do
	render "stdlib/$s.csc draft" "stdlib/$s.csc" -W 96 -H 72 -D quality=draft
	"$cscene" --export-pov "$tmp/out.pov" -D quality=draft "stdlib/$s.csc" 2>/dev/null &&
		digest "$tmp/out.pov" "stdlib/$s.csc --export-pov"
	"$cscene" --dump-scene -D quality=draft "stdlib/$s.csc" >"$tmp/out.txt" 2>/dev/null
	digest "$tmp/out.txt" "stdlib/$s.csc --dump-scene"
done
# (from a folder of their own: some #write files into the current one)
mkdir "$tmp/cwd" || exit 2
for f in tests/eval/*.csc tests/parse/*.csc; do
	args=$(sed -n '1s|^// args:||p' "$f")
	# shellcheck disable=SC2086
	(cd "$tmp/cwd" && "$cscene" --dump-scene $args "$OLDPWD/$f") >"$tmp/out.txt" 2>&1
	digest "$tmp/out.txt" "$f --dump-scene"
done
