// matrix <1e39, ...> was "the matrix is singular" (issue 18)
sphere { 0, 1 matrix <1e39, 0, 0, 0, 1, 0, 0, 0, 1, 0, 0, 0> }
