# A mesh2 of 2e5 faces written with #for loops is read as its sections
# emit their entries, so evaluating it fits in 48 MiB of address space
# (it needs about 28 MiB; when each section was a list of items read
# whole, it needed 64-96 MiB, about 440 bytes a face of resident memory).
# The counts are the grid's: 101 x 1001 vertices, 2 x 100 x 1000 faces,
# the last of which has its own texture.
. "$(dirname "$0")/lib.sh"
# the sanitizers reserve terabytes of address space
case $CSCENE in *build-asan/*) exit 77 ;; esac
cat >"$TEST_TMP/big.csc" <<'SCENE'
#declare W = 1000;
#declare R = 100;
mesh2 {
  vertex_vectors { (R + 1) * (W + 1),
    #for (I, 0, R) #for (J, 0, W) <I, 0.1 * sin(J), J>, #end #end
  }
  texture_list { 1, texture { pigment { rgb x } } }
  face_indices { 2 * R * W,
    #for (I, 0, R - 1) #for (J, 0, W - 1)
      #declare K = I * (W + 1) + J;
      <K, K + 1, K + W + 2>, <K, K + W + 2, K + W + 1>,
    #end #end
    0
  }
  inside_vector y
  pigment { rgb 1 }
}
SCENE
(
	ulimit -v 49152
	"$CSCENE" --dump-scene "$TEST_TMP/big.csc" >"$TEST_TMP/stdout" \
		2>"$TEST_TMP/stderr"
)
status=$?
expect_status 0
expect_stdout "vertices 101101 normals 0 faces 200000 textures 1"
expect_stdout "inside_vector <0, 1, 0>"
exit 0
