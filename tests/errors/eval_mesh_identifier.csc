// Only a mesh may be copied by mesh { }.
#declare S = sphere { 0, 1 }
mesh { S }
