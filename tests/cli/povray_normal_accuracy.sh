# shellcheck shell=bash source-path=SCRIPTDIR
# normal { ... accuracy F }: patterns without a normal of their own are
# sampled F apart for their slope, the strength kept (POV-Ray's Delta and
# its 0.02 / Delta gain); renders as POV-Ray 3.7's of the same files, made
# here, for a smooth pattern sampled finer and a stepped one coarser
# (without accuracy the two differ from these renders by mae 0.009 and
# 0.07).
. "$(dirname "$0")/povray_match_lib.sh"
have_povray || exit 77
head='#version 3.7;
global_settings { assumed_gamma 1 }
camera { location <0, 0, -4> look_at 0 angle 60 }
light_source { <-5, 10, -10> rgb 1 }
background { rgb 0.1 }'
i=0
for body in \
	'plane { z, 0 pigment { rgb 1 } normal { spiral2 4 0.8 scale 0.5 accuracy 0.1 } }' \
	'sphere { 0, 1.5 pigment { rgb 1 } normal { mandel 30 1 scale 0.7 accuracy 0.05 } }'; do
	i=$((i + 1))
	printf '%s\n%s\n' "$head" "$body" >"$TEST_TMP/a$i.pov"
	povray_match "a$i" 80 60 0.001
done
exit 0
