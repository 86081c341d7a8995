// datetime(DAYS [, FORMAT]) and now count days from 2000-01-01 00:00 UTC;
// #render and #statistics write to #debug's stream with a warning.
// Checked against POV-Ray 3.7 (povray -D +W1 +H1): the same text.
#debug concat(datetime(0), "|", datetime(0, "%Y-%m-%d %H:%M"), "|", datetime(1.5, "%Y-%m-%d %H:%M:%S"), "\n")
#debug concat(datetime(-0.25), "|", datetime(366.75, "%j %a %b"), "|", str((now > 9000), 0, 0), "\n")
#render "render text\n"
#statistics concat("stats ", "text\n")
