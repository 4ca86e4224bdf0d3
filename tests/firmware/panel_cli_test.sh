#!/usr/bin/env bash
# fxr-panel as a user runs it, against the emulator and against a missing device: exit codes,
# messages, files written whole or not at all. Usage: panel_cli_test.sh PATH/TO/fxr-panel PATH/TO/fxr TEST_DATA_DIR
set -u
# shellcheck source=../support/cli_checks.sh
source "$(dirname "$0")/../support/cli_checks.sh"
start "$1" "$3"  # $fxr: fxr-panel, the binary run() starts
panel=$fxr
render=$(realpath "$2")
cd "$work" || exit 1

run 0 --help
check "--help lists the panel options" grep -q -- --full-refresh-every out
check "--help lists no option the program refuses" bash -c '! grep -Eq -- "--size|--output|--png" out'
run 0 --version
check "--version names the program, version and libgpiod API" grep -Eq '^fxr-panel [0-9]+\.[0-9]+\.[0-9]+ \(libgpiod [12]\.x\)$' out
run 0 -v
check "-v is --version" diff -q out <("$panel" --version)

# One frame on the emulated panel is the frame fxr render makes of the same scene, bit for bit.
run 0 --emulate shown.ppm --frames 1
fxr=$render
run 0 render -o rendered.ppm
fxr=$panel
check "emulated 240x240 ST7789 shows what fxr render writes" cmp -s shown.ppm rendered.ppm
rm -f shown.ppm rendered.ppm

# --opt=value as --opt value, settings and scene options alike.
run 0 "$data/models/fer/teddy.obj" --mode=flat --panel=ili9341 --rotation=1 --emulate=shown.ppm --frames=1
check "--opt=value: ILI9341 rotation 1 is 320x240" test "$(head -c 15 shown.ppm | tr '\n' ' ')" = "P6 320 240 255 "
mv shown.ppm equals.ppm

# Landscape ILI9341: a 320x240 picture, upright, equal to fxr render at 320x240.
run 0 "$data/models/fer/teddy.obj" --mode flat --panel ili9341 --rotation 1 --emulate shown.ppm --frames 1
check "ILI9341 rotation 1 is 320x240" test "$(head -c 15 shown.ppm | tr '\n' ' ')" = "P6 320 240 255 "
fxr=$render
run 0 render "$data/models/fer/teddy.obj" --mode flat --size 320x240 -o rendered.ppm
fxr=$panel
check "emulated ILI9341 in landscape shows what fxr render writes" cmp -s shown.ppm rendered.ppm
check "--opt=value shows what --opt value does" cmp -s equals.ppm shown.ppm
rm -f shown.ppm rendered.ppm equals.ppm

# The turning bunny with statistics; the config file gives the panel.
printf 'panel = st7789  # 240x240 module\nrotation = 2\nfull-refresh-every = 0\n' >panel.conf
run 0 "$data/models/real/bunny.obj" --config panel.conf --emulate bunny.ppm --frames 12 --stats
check "stats: the full frame" grep -q '^full frame: 115211 bytes, 1 window, 34 transfers$' out
check "stats: changed spans" grep -Eq '^changed spans, mean over frames 2..12: [0-9]+ bytes/frame' out
check "bunny.ppm written" test "$(stat -c %s bunny.ppm)" -eq $((15 + 240 * 240 * 3))
rm -f bunny.ppm

# Bad usage: exit 2, nothing written.
run 2 --emulate x.ppm --rotation 5
check "bad rotation named" grep -q "bad value for rotation: '5'" err
run 2 --emulate x.ppm --size 100x100
check "--size refused" grep -q "not for fxr-panel" err
run 2 --emulate x.ppm --size=100x100
check "--size=... refused" grep -q "option --size is not for fxr-panel" err
run 2 --emulate x.ppm --rotaton 1
check "a typo: the nearest option" grep -qxF "fxr-panel: unknown option --rotaton (did you mean --rotation?)" err
check "a typo: one line pointing to --help, no usage" test "$(tail -n +2 err)" = "Try 'fxr-panel --help' for more information."
run 2 --emulate x.ppm --mdoe flat
check "a scene option's typo: the nearest" grep -qF "unknown option --mdoe (did you mean --mode?)" err
run 2 --emulate x.png
check "--emulate writes PPM only" grep -q "bad value for --emulate: 'x.png' (a PPM file name, ending in .ppm)" err
printf 'panel = st7789\n' >conf.ppm
run 2 --config conf.ppm --emulate conf.ppm
check "--emulate over the config file refused" grep -q "refusing to write conf.ppm: it is the config file conf.ppm" err
check "the config file is left" test "$(cat conf.ppm)" = "panel = st7789"
rm -f conf.ppm
printf 'speed = fast\n' >bad.conf
run 2 --emulate x.ppm --config bad.conf
check "config error with file:line" grep -q "^fxr-panel: bad.conf:1: bad value for speed: 'fast'" err
check "nothing written after bad usage" no_files_but panel.conf bad.conf
rm -f bad.conf

# A missing device: a clear message, exit 1, nothing written.
run 1 --spidev /dev/spidev9.9 --frames 1
check "missing device named" grep -q '^fxr-panel: cannot open /dev/spidev9.9: No such file or directory' err
check "nothing written for a missing device" no_files_but panel.conf
# A missing model with --emulate: no image left behind.
run 1 missing.obj --emulate x.ppm --frames 1
check "missing model: nothing written" no_files_but panel.conf
# A glass that cannot be written: said before the first frame (no frame is rendered: the run of
# 100000 frames would take minutes), nothing written.
run 1 --emulate nodir/e.ppm --frames 100000
check "--emulate in a missing directory said at once" grep -qxF "fxr-panel: cannot write nodir/e.ppm: cannot create a file in nodir: No such file or directory" err
check "--emulate in a missing directory: no frame run" test ! -s out
check "--emulate in a missing directory: nothing written" no_files_but panel.conf

# Signals and a lost standard output stop the loop and switch the panel off. SIGHUP (a dropped SSH
# session) as SIGTERM: the glass written, exit 0.
"$panel" --emulate hup.ppm >out 2>err &
sleep 2
kill -HUP $!
wait $!
status=$?
check "SIGHUP stops the run, exit 0 (got $status)" test "$status" -eq 0
check "SIGHUP: stopped by signal" grep -q "stopped by signal" out
check "SIGHUP: the glass written" test -s hup.ppm
rm -f hup.ppm
# A closed pipe (SIGPIPE ignored): the failed write stops the run, exit 1, no glass.
"$panel" --emulate pipe.ppm --frames 100000 2>err | head -c1 >/dev/null
status=${PIPESTATUS[0]}
check "a closed standard output stops the run, exit 1 (got $status)" test "$status" -eq 1
check "a closed standard output is said" grep -q "cannot write to standard output (the panel is switched off, no glass written)" err
check "a closed standard output leaves no glass" test ! -e pipe.ppm
# A full standard output (the totals of --stats to write): the same, nothing left.
"$panel" --emulate full.ppm --frames 3 --stats >/dev/full 2>err
status=$?
check "a full standard output fails, exit 1 (got $status)" test "$status" -eq 1
check "a full standard output is said" grep -q "cannot write to standard output" err
check "a full standard output leaves no glass" test ! -e full.ppm

finish
