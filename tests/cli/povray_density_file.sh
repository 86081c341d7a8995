# shellcheck shell=bash source-path=SCRIPTDIR
# density_file df3: a df3 file of 16-bit voxels written here (4 x 3 x 2),
# seen on slices of the unit cube, nearest voxel and trilinear (which
# wraps round at the far faces, as POV-Ray's does), renders as POV-Ray
# 3.7's renders of the same files, made here; a file whose size is not its
# voxels' is an error.
. "$(dirname "$0")/povray_match_lib.sh"
have_povray || exit 77
# header: sizes 4, 3, 2; then 24 voxels, big-endian 16 bits
{
	printf '\000\004\000\003\000\002'
	for v in 0 40 80 120 160 200 240 255 10 90 170 250 250 170 90 10 0 255 0 255 128 64 32 16; do
		printf "\\$(printf %03o "$v")\\000"
	done
} >"$TEST_TMP/d.df3"
i=0
for pat in 'interpolate 0' 'interpolate 1' 'interpolate 1 translate <0, 0, -0.3>'; do
	i=$((i + 1))
	cat >"$TEST_TMP/d$i.pov" <<SCENE
#version 3.7;
global_settings { assumed_gamma 1 }
camera { orthographic location <0.5, 0.5, -5> look_at <0.5, 0.5, 0> right x*1.4 up y*1.05 }
background { rgb 0.2 }
plane { z, 0.5 pigment { density_file df3 "d.df3" $pat
	colour_map { [0 rgb 0] [0.5 rgb <1, 0, 0>] [1 rgb 1] } }
	finish { ambient 1 diffuse 0 } }
SCENE
	povray_match "d$i" 56 42 0.001
done
head -c 20 "$TEST_TMP/d.df3" >"$TEST_TMP/short.df3"
printf 'plane { z, 0 pigment { density_file df3 "short.df3" } }\n' >"$TEST_TMP/bad.pov"
(cd "$TEST_TMP" && "$CSCENE" --check bad.pov >stdout 2>stderr)
status=$?
expect_status 1
grep -q "short.df3': its size is not that of its voxels" "$TEST_TMP/stderr" ||
	die "no size error: $(cat "$TEST_TMP/stderr")"
exit 0
