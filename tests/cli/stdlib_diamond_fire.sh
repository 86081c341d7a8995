# stdlib diamond.csc is lit for fire (issue 16): at least 3 % of the
# picture is clearly coloured as the eye sees it (tests/tools/colourful:
# HSV saturation over 0.3, value over 0.25).  At draft with anti-aliasing
# the share is 3.6 to 3.8 % at any size from 120x90 to 240x180, so 160x120
# is enough (about 3 s); at high, 800x600, it is 4.2 %.  Before the stone
# was lit for fire: 0.3 % here, 1.4 % at high.
. "$(dirname "$0")/stdlib_lib.bash"
run -q -D quality=draft -W 160 -H 120 -o fire.png diamond.csc
expect_status 0
check_colourful fire.png 3
exit 0
