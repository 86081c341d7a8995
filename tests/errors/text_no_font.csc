// a font file that is nowhere on the include path
text { ttf "no_such_font.ttf" "cscene" 1, 0 }
