# Issue 16: the caustic of a lens on a tessellated sphere with smooth
# normals must be the analytic sphere's (caustics_mesh.csc), pixel by
# pixel inside 80 % of the caustic's radius (its rim is a step the
# faces' sagitta shifts): 95 % of the pixels within 2 % and 99 % within
# 6 %.  When each triangle was its own chart the splats stopped at its
# edges and the shadow wavefront did not cancel the direct light there:
# p95 25 %, p99 37 %, worst -52 %.  With the mesh's atlas
# (render/mesh_atlas.c): p95 1.5 %, p99 4.3 % (0.004 spacing at 200 x
# 200: p95 1.4 %, p99 1.9 %, worst 2.5 %).
. "$(dirname "$0")/common.bash"
pixdump=$(dirname "$IMGDIFF")/pixdump
for m in 0 1; do
	render "mesh$m.exr" "$here/caustics_mesh.csc" -W 100 -H 100 -j 2 -D Mesh=$m
	"$pixdump" "$TEST_TMP/mesh$m.exr" >"$TEST_TMP/mesh$m.txt"
done
"$IMGDIFF" --check-finite "$TEST_TMP/mesh1.exr" >/dev/null || exit 1
paste "$TEST_TMP/mesh0.txt" "$TEST_TMP/mesh1.txt" | awk '
	{ dx = $1 - 49.5; dy = $2 - 49.5
	  if (dx * dx + dy * dy >= 24 * 24) next
	  if ($4 <= 1) { print "no caustic at " $1 "," $2 ": " $4; bad = 1; exit 1 }
	  e = ($9 - $4) / $4; e = e < 0 ? -e : e; err[n++] = e }
	END { if (bad) exit 1
	  # insertion sort: n is about 1800
	  for (i = 1; i < n; i++) { v = err[i]
	    for (j = i - 1; j >= 0 && err[j] > v; j--) err[j + 1] = err[j]
	    err[j + 1] = v }
	  p95 = err[int(0.95 * n)]; p99 = err[int(0.99 * n)]
	  printf "%d pixels: |error| p95 %.2f %%, p99 %.2f %%, worst %.2f %%\n",
		n, 100 * p95, 100 * p99, 100 * err[n - 1]
	  if (p95 > 0.02 || p99 > 0.06) { print "mesh and sphere differ"; exit 1 } }'
