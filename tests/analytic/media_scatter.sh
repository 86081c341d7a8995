# In-scattered light of a slab under a parallel light against its closed
# form (media_scatter.csc), isotropic and Henyey-Greenstein, to 1e-4;
# and isotropic with media_attenuation off, the rays ending on a wall.
. "$(dirname "$0")/common.bash"
check() {	# check PHASE FACTOR WALL
	local v
	v=$(awk "BEGIN { printf \"%.9g\", $2 * 0.3 * exp(-0.35) * \
		(1 - exp(-0.7)) / 0.35 }")
	render "s$1$3.exr" "$here/media_scatter.csc" -W 4 -H 4 -D Phase="$1" \
		-D Wall="$3"
	flat "w$1$3.exr" "$v" "$v" "$v" -W 4 -H 4
	same "s$1$3.exr" "w$1$3.exr" maxabs 1e-4
}
check 1 1 0
check 5 "(1 - 0.16) / (1 + 0.16) ^ 1.5" 0
check 1 1 1
