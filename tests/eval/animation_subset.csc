// args: +KFI0 +KFF10 +SF9
// A subset of the frames: the clock runs over the whole range.
// Checked against POV-Ray 3.7 (povray +W16 +H12 +KFI0 +KFF10 +SF9): the
// same values.
#debug concat("clock=", str(clock, 0, 4), " frame=", str(frame_number, 0, 0), " ic=", str(initial_clock, 0, 3), " fc=", str(final_clock, 0, 3), " if=", str(initial_frame, 0, 0), " ff=", str(final_frame, 0, 0), " cd=", str(clock_delta, 0, 4), " on=", str(clock_on, 0, 0), "\n")
