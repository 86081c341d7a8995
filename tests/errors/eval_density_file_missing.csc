// A density_file whose df3 file is not there.
sphere { 0, 1 hollow interior { media { density { density_file df3 "x.df3" } } } }
