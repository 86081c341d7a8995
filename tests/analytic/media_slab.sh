# Media against closed forms (media_slab.csc says each mode's answer): a
# constant medium is integrated exactly, a linear density to float
# precision by method 3's trapezoids.
. "$(dirname "$0")/common.bash"
check() {	# check MODE R G B TOL
	render "m$1.exr" "$here/media_slab.csc" -W 4 -H 4 -D Mode="$1"
	flat "w$1.exr" "$2" "$3" "$4" -W 4 -H 4
	same "m$1.exr" "w$1.exr" maxabs "$5"
}
e() { awk "BEGIN { printf \"%.9g\", $1 }"; }
check 1 "$(e 'exp(-1)')" "$(e 'exp(-2)')" "$(e 'exp(-4)')" 1e-6
check 2 "$(e 'exp(-0.25)')" "$(e 'exp(-0.5)')" "$(e 'exp(-1)')" 1e-4
check 3 "$(e '0.2 * (1 - exp(-1)) / 0.5')" "$(e '0.4 * (1 - exp(-1)) / 0.5')" \
	"$(e '0.8 * (1 - exp(-1)) / 0.5')" 1e-6
check 4 "$(e 'exp(-0.5)')" "$(e 'exp(-1)')" "$(e 'exp(-2)')" 1e-6
check 5 0.2 0.4 0.6 1e-6
