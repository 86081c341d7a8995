// val("inf") - val("inf") was NaN, silently; a camera there crashed the
// renderer as an infinite one did.
#declare N = val("inf") - val("inf");
camera { location <0, N, -5> look_at 0 }
sphere { 0, 1 }
