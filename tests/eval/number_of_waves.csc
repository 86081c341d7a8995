// global_settings { number_of_waves N }: the waves and ripples made after
// it use POV-Ray's first N wave sources (the renders agree exactly:
// tests/cli/povray_waves.sh); more than 10 uses 10, with a warning.
plane { y, 0 pigment { waves } }
global_settings { number_of_waves 3 }
plane { y, 0 pigment { ripples } }
plane { y, 0 normal { waves 0.5 } }
global_settings { number_of_waves 20 }
plane { y, 0 pigment { waves } }
