# A mesh of 2e5 triangles written in the language is built as its body
# emits the triangles, so evaluating it fits in 128 MiB of address space
# (it needs about 20 MiB; before the triangles streamed, the body was one
# list of items first: about 1.7 KB a triangle, 370 MB here).  The counts
# are the grid's: 317 x 317 shared corners, 2 x 316 x 316 triangles and
# one textured triangle more, which reuses three corners.
. "$(dirname "$0")/lib.sh"
# the sanitizers reserve terabytes of address space
case $CSCENE in *build-asan/*) exit 77 ;; esac
cat >"$TEST_TMP/big.csc" <<'SCENE'
#declare Cells = 316;
#macro P(I, J) <I / Cells, 0.1 * sin(I * 0.7) * cos(J * 0.5), J / Cells> #end
#macro Quad(I, J)
  triangle { P(I, J), P(I + 1, J), P(I + 1, J + 1) }
  triangle { P(I, J), P(I + 1, J + 1), P(I, J + 1) }
#end
mesh {
  #for (I, 0, Cells - 1)
    #for (J, 0, Cells - 1)
      Quad(I, J)
    #end
    #if (I = 100) inside_vector y #end
    #if (I = 200)
      triangle { P(I, 0), P(I, 1), P(I + 1, 0) texture { pigment { rgb x } } }
    #end
  #end
  pigment { rgb 1 }
}
SCENE
(
	ulimit -v 131072
	"$CSCENE" --dump-scene "$TEST_TMP/big.csc" >"$TEST_TMP/stdout" \
		2>"$TEST_TMP/stderr"
)
status=$?
expect_status 0
expect_stdout "vertices 100489 normals 0 faces 199713 textures 1"
expect_stdout "inside_vector <0, 1, 0>"
exit 0
