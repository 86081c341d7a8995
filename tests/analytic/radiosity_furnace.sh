# Radiosity's energy balance in a closed diffuse sphere
# (radiosity_furnace.csc): e / (1 - a) for albedos 0.5 and 0.9 to 1e-5
# with 20 and 200 bounces' worth (the 0.9 furnace by the series' sum
# truncated at recursion_limit 20: e (1 - a^21) / (1 - a)), and the series
# cut by adc_bailout where the gathered light's weight falls below it.
# ambient plays no part under radiosity (POV-Ray 3.7).
. "$(dirname "$0")/common.bash"
check() {	# check NAME WANT TOL OPTIONS...
	local name=$1 want=$2 tol=$3
	shift 3
	render "$name.exr" "$here/radiosity_furnace.csc" -W 4 -H 4 "$@"
	flat "$name.want.exr" "$want" "$want" "$want" -W 4 -H 4
	same "$name.exr" "$name.want.exr" maxabs "$tol"
}
e() { awk "BEGIN { printf \"%.9g\", $1 }"; }
check half "$(e '0.25 / (1 - 0.5)')" 1e-5
check ninety "$(e '0.25 * (1 - 0.9 ^ 21) / (1 - 0.9)')" 1e-4 -D Albedo=0.9
# POV-Ray's default adc_bailout 1/255 stops after 0.5^7: 0.25 (2 - 0.5^7)
check bailout "$(e '0.25 * (2 - 0.5 ^ 7)')" 1e-5 -D Bailout=0.00392156862745098
check limit "$(e '0.25 * (1 + 0.5 + 0.25)')" 1e-5 -D Limit=2
