// the value of "#declare M = #include ..." (pov_tokens.csc)
sphere { 0, 2 }
