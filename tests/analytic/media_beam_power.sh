# Issue 14: the power a beam of the light pass scatters in the atmosphere
# (media_beam_power.csc): the view integrates to sigma_s * power * length
# * exp(-0.05), to 1 %, and its middle column sees sigma_s * E * 0.2 *
# exp(-0.05), to 0.5 %.  The eye pass's direct in-scattering, the other
# way to light this beam (without the target), is no reference here: its
# samples along the view rays (method 3, 5 sub-intervals over 6 units)
# miss a beam 0.2 deep unless told of it, as POV-Ray's do.
. "$(dirname "$0")/common.bash"
pixdump=$(dirname "$IMGDIFF")/pixdump
render beam.exr "$here/media_beam_power.csc" -W 200 -H 200
"$pixdump" "$TEST_TMP/beam.exr" | awk '
	{ s += ($3 + $4 + $5) / 3 }
	$1 == 100 && $2 == 100 { m = ($3 + $4 + $5) / 3 }
	END {
		w = 0.01 * 0.2 * exp(-0.05); p = 0.01 * 0.04 * 2 * exp(-0.05)
		b = s * 1e-4
		printf "middle / closed form %.4f, integral / closed form %.4f\n", m / w, b / p
		exit !(m / w > 0.995 && m / w < 1.005 && b / p > 0.99 && b / p < 1.01)
	}'
