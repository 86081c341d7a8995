# Under mpirun (issue 17): two ranks write the same bytes as one process
# (stdlib scenes: the light pass's blocks and the eye pass's tiles
# shared), more frames than ranks go to the ranks
# in turn with the same files as one process writes, --stats says how the
# rays fell to the ranks, and a Ctrl-C to mpirun, or a stop of one rank
# alone, leaves no image.  Skipped
# when cscene was built without MPI or mpirun is missing (Debian:
# libopenmpi-dev, openmpi-bin).
. "$(dirname "$0")/lib.sh"
here=$(cd "$(dirname "$0")/../.." && pwd) || exit 1
command -v mpirun >/dev/null || { echo "no mpirun"; exit 77; }
ldd "$CSCENE" 2>/dev/null | grep -q libmpi || { echo "cscene built without MPI"; exit 77; }
cd "$TEST_TMP" || exit 1
# CI runs as root; Open MPI refuses root unless told.  Its own allocations
# at MPI_Finalize are not cscene's leaks.
export OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1
export ASAN_OPTIONS="${ASAN_OPTIONS:+$ASAN_OPTIONS:}detect_leaks=0"
# a waiting rank yields its core (the suite runs another test beside this)
export OMPI_MCA_mpi_yield_when_idle=1
mpi() { mpirun --oversubscribe -n 2 "$CSCENE" "$@"; }

# (pool and prism: a caster under a plane of water and a dispersive one;
# the diamond and crystal share their code paths and would double the time;
# the prism's --stats are read below, and it writes an EXR of every --aov
# layer, which come back from the ranks with the beauty's tiles; the
# sanitizer pass, tests/README, runs the prism alone: cli/mpi is the
# costliest test there)
stdlib_scenes="pool prism"
# (the sanitizer pass: the prism alone, at a tenth of its rays, the same
# code on less work)
sanitized && stdlib_scenes=prism
for s in $stdlib_scenes; do
	out=$s.png layers=() file=$here/stdlib/$s.csc
	[ $s = prism ] && out=$s.exr layers=(--aov direct,caustics,emission,background,Z,N,albedo,object_id)
	if sanitized; then
		sed 's/density 8e7 \*/density 8e6 */' "$file" >"$s.csc"
		grep -q 'density 8e6' "$s.csc" || die "$s.csc: its density line changed"
		file=$s.csc layers+=(-I "$here/stdlib")
	fi
	"$CSCENE" -q -j 1 -D quality=draft -W 64 -H 48 "${layers[@]}" -o "one.$out" \
		"$file" || die "$s: one process failed"
	mpi --stats -j 1 -D quality=draft -W 64 -H 48 "${layers[@]}" -o "two.$out" \
		"$file" >stdout 2>stderr || die "$s: mpirun failed"
	cmp -s "one.$out" "two.$out" || die "$s: two ranks wrote other bytes than one process"
done
mv stderr prism.stats

# fixed kernels: the whole pass is one batch; an EXR keeps every bit
sed 's/caustics {/caustics { fixed_kernel 0.02/' "$here/tests/analytic/caustics_lens.csc" >fixed.csc
"$CSCENE" -q -j 1 -D Spacing=0.02 -W 32 -H 32 -o one.exr fixed.csc || die "fixed: one process failed"
mpi -q -j 1 -D Spacing=0.02 -W 32 -H 32 -o two.exr fixed.csc >stdout 2>stderr ||
	die "fixed: mpirun failed"
cmp -s one.exr two.exr || die "fixed kernels: two ranks wrote other bytes than one process"

[ "$(grep -c '^ranks: 2 shared the eye pass; rays by rank: [0-9.]* % [0-9.]* %$' prism.stats)" = 1 ] ||
	die "--stats does not print the ranks' shares once"
[ "$(grep -c '^eye pass:' prism.stats)" = 1 ] || die "--stats printed by every rank"
# the light pass's blocks are shared too: each rank shot some of its rays
grep -q '^ranks: 2 shared the light pass; rays by rank: [1-9][0-9.]* % [1-9][0-9.]* %$' prism.stats ||
	die "--stats does not show both ranks tracing the light pass"
# ... and the maps: the splats went to their bands' ranks, which sent
# their finished bands on
grep -Eq "^  [0-9.]+ MiB of splats and beams sent to other ranks, ([1-9][0-9]*\.[0-9]|0\.[1-9]) MiB of maps to every rank$" prism.stats ||
	die "--stats does not show the ranks sharing the maps"

# beams (volumetric caustics) travel with their media named by number:
# a glass ball in haze, its beams traced by both ranks
cat >haze.csc <<'SCENE'
global_settings { assumed_gamma 1 photons { spacing 0.025 } caustics { max_depth 2 } }
camera { location <0, -1.5, -5> look_at <0, -1.5, 0> }
light_source { <0, 10, 0> color rgb 1 parallel point_at <0, 0, 0> }
sphere { 0, 1 pigment { rgbf 1 } finish { ambient 0 diffuse 0 } interior { ior 1.5 } }
box { <-3, -3.1, -3>, <3, -3, 3> pigment { rgb 1 } }
media { scattering { 1, 0.01 } }
SCENE
"$CSCENE" -q -j 1 -W 24 -H 18 -o one.exr haze.csc || die "haze: one process failed"
mpi --stats -q -j 1 -W 24 -H 18 -o two.exr haze.csc >stdout 2>stderr ||
	die "haze: mpirun failed"
grep -q '^ranks: 2 shared the light pass; rays by rank: [1-9][0-9.]* % [1-9][0-9.]* %$' stderr ||
	die "haze: both ranks did not trace the light pass"
cmp -s one.exr two.exr || die "haze: two ranks wrote other bytes than one process"

cat >anim.pov <<'SCENE'
camera { location <0, 1, -4> look_at 0 }
light_source { <2, 4, -3> color rgb 1 }
sphere { <clock * 2 - 1, 0, 0>, 0.5 pigment { rgb <1, 0.5, 0.2> } }
plane { y, -0.5 pigment { checker } }
SCENE
mkdir one two
(cd one && "$CSCENE" -q +W40 +H30 +KFI1 +KFF3 +Oanim.png ../anim.pov) || die "animation failed"
(cd two && mpi -q +W40 +H30 +KFI1 +KFF3 +Oanim.png ../anim.pov) >stdout 2>stderr ||
	die "mpirun animation failed"
for f in anim1.png anim2.png anim3.png; do
	cmp -s one/$f two/$f || die "$f: not the same file from two ranks"
done

# A stop: mpirun passes TERM on, every rank stops, rank 0 writes nothing.
# (TERM, not INT: a script's background job ignores SIGINT, and mpirun
# keeps that; by hand, Ctrl-C does the same.)
cat >slow.csc <<'SCENE'
camera { location <0, 1, -4> look_at 0 }
light_source { <2, 4, -3> color rgb 1 area_light x, z, 8, 8 jitter }
#for (I, 0, 40) sphere { <mod(I, 7) - 3, 0, div(I, 7)>, 0.4 pigment { rgb 1 } finish { reflection 0.5 } } #end
plane { y, -0.5 pigment { checker } }
SCENE
mpirun --oversubscribe -n 2 "$CSCENE" -W 800 -H 600 --samples 16 -o slow.png \
	slow.csc >stdout 2>stderr &
pid=$!
sleep 4
kill -TERM $pid
wait $pid
status=$?
[ $status -ne 0 ] || die "mpirun exited 0 after TERM"
[ ! -e slow.png ] || die "an image was written after TERM"
ls -a | grep -q '^\.slow\.png\.' && die "a temporary was left"

# ... and a stop seen by one rank alone (a time limit on one node; mpirun
# passes a signal on to each rank at its own moment) stops every rank at
# the same collective, wherever it falls.  Here in the light pass, which
# the ranks share batch by batch: before, one rank could leave it after a
# batch's maps while the other went on into the next batch, and both hung;
# or both left it, and the rank not stopped drew the whole image without
# its caustics and wrote it.  Rank 1 stops itself a second after its
# cscene catches SIGUSR1 (bit 0x200 of /proc's SigCgt mask; before, the
# signal would kill it).
timeout 60 mpirun --oversubscribe -n 2 sh -c '
	if [ "$OMPI_COMM_WORLD_RANK" = 1 ]; then
		(until m=$(awk "/^SigCgt/ { print \$2 }" /proc/$$/status) &&
		       [ $((0x${m#????????????} & 0x200)) -ne 0 ]; do sleep 0.05; done
		 sleep 1; kill -USR1 $$) &
	fi
	exec "$0" "$@"' "$CSCENE" -q -j 1 -D Spacing=0.0005 -D Max_Rays=1e9 -W 64 -H 64 \
	-o lens.png "$here/tests/analytic/caustics_lens.csc" >stdout 2>stderr
status=$?
[ $status -ne 124 ] || die "a stop on one rank hung the other"
[ $status -ne 0 ] || die "mpirun exited 0 after one rank's stop"
[ ! -e lens.png ] || die "an image was written after one rank's stop"
grep -q "interrupted" stderr || die "no rank said it was interrupted"
exit 0
