#fopen F "tests/eval/file_io.data" read
#write (F, "x")
