# An animation's light pass is the previous frame's where nothing it reads
# changed (render/lp_reuse.h), and traced again where anything did: a
# light moved (even by 1e-9), a caster's glass, media.  Where only the
# camera moved, the pass is made for the new view but splats again the
# blocks of rays the frame before traced (render/lp_keep.h): all of them
# where the light's grid stays (the ask clips at the density), some where
# the view regrades it, none with media.  Every frame is the same bytes as
# the frame rendered alone.
. "$(dirname "$0")/lib.sh"
cd "$TEST_TMP" || exit 1
# CHANGE is what the clock moves
scene() {
	cat <<SCENE
#declare Light = <2, 4, -3>;
#declare Eye = <0, 1, -4>;
#declare Ior = 1.5;
#declare Sky = 0.4;
#declare Density = 5e4;
#declare Dispersion = 1;
#declare Media = 0;
#declare Inside = 0;
$1
camera { location Eye look_at 0 }
light_source { Light color rgb 1 }
background { rgb Sky }
sphere { <0, 0.5, 0>, 0.5 pigment { rgbf 1 }
  interior { ior Ior
    #if (Dispersion != 1) dispersion Dispersion #end
    #if (Media > 0) media { scattering { 1, Media } } #end
  }
  #if (Media > 0) hollow #end
  #if (Inside > 0) interior_texture { pigment { rgb Inside } } #end
}
plane { y, 0 pigment { rgb 0.8 } }
global_settings { caustics { density Density } }
SCENE
}
# the same bytes as frame K rendered alone
alone() {
	run -W 32 -H 24 +KFI1 +KFF3 +SF"$2" +EF"$2" +O"$1-alone.png" "$1.pov"
	expect_status 0
	cmp -s "$1$2.png" "$1-alone$2.png" ||
		die "$1: frame $2 differs from the frame rendered alone"
}
# check NAME REUSED CHANGE: frames 1..3 reuse the light pass REUSED times,
# and frame 3 is the frame alone
check() {
	scene "$3" >"$1.pov"
	run --stats -W 32 -H 24 +KFI1 +KFF3 +O"$1.png" "$1.pov"
	expect_status 0
	n=$(grep -c "the previous frame's maps" "$TEST_TMP/stderr")
	[ "$n" -eq "$2" ] || die "$1: light pass reused $n times, expected $2"
	cp "$TEST_TMP/stderr" "$1.stats"
	alone "$1" 3
}
# moved NAME HOW CHANGE: the camera moves (CHANGE), so no frame reuses
# the maps, frames 2 and 3 splat again HOW (all, some or none) of the
# blocks their pass shoots, and frame 3 is the frame alone
moved() {
	check "$1" 0 "$3"
	blocks=$(sed -n 's/^  blocks \([0-9]*\), of them \([0-9]*\) .*/\1 \2/p' \
		"$1.stats" | tr '\n' ' ')
	case $2 in
	none) [ -z "$blocks" ] ;;
	all) echo "$blocks" | awk '{ exit !(NF == 6 && $2 == 0 &&
		$4 == $3 && $6 == $5 && $4 > 0) }' ;;
	some) echo "$blocks" | awk '{ exit !(NF == 6 && $2 == 0 && $4 > 0 &&
		$6 > 0 && ($4 < $3 || $6 < $5)) }' ;;
	esac || die "$1: blocks (of them splatted again) per frame: $blocks, expected $2"
}
check sky 2 '#declare Sky = 0.4 + 0.1 * clock;'
check light 0 '#declare Light = <2 + clock, 4, -3>;'
check nudge 0 '#declare Light = <2 + 1e-9 * clock, 4, -3>;'
check glass 0 '#declare Ior = 1.5 + 0.1 * clock;'
# the light pass reads no interior_texture: the eye pass alone sees it
check inside 2 '#declare Inside = 0.2 + 0.3 * clock;'
moved camera all '#declare Eye = <clock, 1, -4>;'
moved spectral all '#declare Eye = <clock, 1, -4>; #declare Dispersion = 1.1;
#declare Density = 2e4;'
# (the costliest case: not in the sanitizer pass)
sanitized || moved graded some '#declare Eye = <clock, 1, -4>; #declare Density = 5e5;'
# media (which the dump does not write) trace every frame
moved media none '#declare Eye = <clock, 1, -4>; #declare Media = 0.3 + 0.1 * clock;
#declare Density = 1e4;'
cmp -s sky1.png sky2.png && die "the sky did not change the image"
cmp -s inside1.png inside2.png && die "the interior_texture did not change the image"
exit 0
