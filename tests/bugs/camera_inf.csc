// 1e308 * 10 was infinity, silently; a camera there crashed the renderer.
#declare N = 1e308 * 10;
camera { location <0, N, -5> look_at 0 }
sphere { 0, 1 }
