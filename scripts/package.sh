#!/usr/bin/env bash
# Builds the Debian package (build/release/leggen_<version>_amd64.deb: packaging/CMakeLists.txt)
# and checks it with the real tools: desktop-file-validate, appstreamcli, man, lintian. With
# --install-test it also installs the package on this machine (dpkg -i; root), runs the installed
# programs from /usr/bin (validate, a walk of a robot by name, a tiny evolve, a URDF export read by
# check_urdf, the window's --version under offscreen, a video through the Qt part), removes the package and checks that it left nothing behind.
# The packaging tools it needs are in scripts/packages-packaging.txt (installed when missing).
set -euo pipefail
cd "$(dirname "$0")/.."
install_test=0
[ "${1:-}" = --install-test ] && install_test=1

scripts/install_packages.sh scripts/packages-packaging.txt

scripts/setup.sh > /dev/null
cmake build/release > /dev/null  # (finds help2man and rsvg-convert if they came just now)
cmake --build build/release -j "$(nproc)"
rm -f build/release/leggen_*_amd64.deb
(cd build/release && cpack -G DEB > /dev/null)
deb=$(ls build/release/leggen_*_amd64.deb)
echo "== $deb"
dpkg-deb --field "$deb" Depends

echo "== desktop-file-validate, appstreamcli, man"
desktop-file-validate resources/linux/io.github.leggen.Workbench.desktop
appstreamcli validate --no-net resources/linux/io.github.leggen.Workbench.metainfo.xml
for page in build/release/packaging/man/*.1.gz; do
  man -l "$page" > /dev/null && echo "$page: reads"
done
echo "== lintian"
# Clean but for the overrides packaging/lintian-overrides explains: any error or warning fails.
# (The overrides are listed first, for the record; with --show-overrides lintian would count them.)
lintian --tag-display-limit 0 --show-overrides "$deb" | grep '^O:' || true
lintian --tag-display-limit 0 --fail-on error,warning "$deb"

[ $install_test = 1 ] || exit 0
echo "== installed from $deb"
before=$(mktemp) after=$(mktemp) scratch=$(mktemp -d)
trap 'rm -rf "$before" "$after" "$scratch"' EXIT
find /usr /etc -xdev 2>/dev/null | sort > "$before"
dpkg -i "$deb" > /dev/null || { apt-get install -y -qq -f > /dev/null; dpkg -i "$deb" > /dev/null; }
/usr/bin/leggen-cli --version
/usr/bin/leggen-cli validate /usr/share/leggen/robots/tetra_l3j.json
(cd / && /usr/bin/leggen-cli simulate --robot hexa_l3j --random-genome --seed 1 --walk-time 1 | head -1)
/usr/bin/leggen-cli evolve --robot /usr/share/leggen/robots/tetra_l2j.json --out "$scratch/run" --workers 2 \
  --set ga.population=4 --set ga.generations=1 --set walk.time=1 > /dev/null
test -f "$scratch/run/champion.json" && echo "evolve: $scratch/run/champion.json written"
(cd "$scratch" && /usr/bin/leggen-cli export --robot tetra_l3j --format urdf --out tetra_l3j.urdf)
if command -v check_urdf > /dev/null; then check_urdf "$scratch/tetra_l3j.urdf" | grep "Successfully Parsed"; fi
QT_QPA_PLATFORM=offscreen /usr/bin/leggen --version
# The Qt part, found in /usr/libexec/leggen: a short video of the champion (PNG frames).
LEGGEN_FFMPEG= /usr/bin/leggen-cli replay "$scratch/run/champion.json" --video "$scratch/video" --size 64x64 --fps 5 |
  tail -1
test -f "$scratch/video/frame_00000.png"
dpkg -r leggen > /dev/null
find /usr /etc -xdev 2>/dev/null | sort > "$after"
if ! diff -q "$before" "$after" > /dev/null; then
  echo "left behind after dpkg -r:"; diff "$before" "$after" || true; exit 1
fi
echo "removed: nothing left behind"
