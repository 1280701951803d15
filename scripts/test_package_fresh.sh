#!/usr/bin/env bash
# Installs the Debian package (scripts/package.sh builds it) into a fresh, minimal Debian 12 made
# with debootstrap, with nothing but what apt pulls in for it from Debian's archive, and runs the
# installed programs there: the command line (validate, a walk of a robot by name, a tiny evolve,
# an export), the window's --version and a screenshot of the window under a virtual X server.
# Not part of CI (it downloads about 300 MB); run it by hand, as root:
#   scripts/test_package_fresh.sh [CHROOT_DIR]    (default build/fresh-debian; kept for reruns)
set -euo pipefail
cd "$(dirname "$0")/.."
root=${1:-build/fresh-debian}
deb=$(ls build/release/leggen_*_amd64.deb 2> /dev/null | head -1)
[ -n "$deb" ] || { echo "no package: run scripts/package.sh first" >&2; exit 2; }
command -v debootstrap > /dev/null || apt-get install -y -qq debootstrap > /dev/null
mirror=$(sed -n 's/^URIs: *//p' /etc/apt/sources.list.d/debian.sources 2> /dev/null | head -1)
[ -f "$root/etc/debian_version" ] ||
  debootstrap --variant=minbase bookworm "$root" "${mirror:-http://deb.debian.org/debian}" > /dev/null
cp "$deb" "$root/tmp/leggen.deb"
mountpoint -q "$root/proc" || mount -t proc proc "$root/proc"
trap 'umount "$root/proc" 2> /dev/null || true' EXIT
inside() { chroot "$root" /usr/bin/env -i PATH=/usr/sbin:/usr/bin:/sbin:/bin HOME=/root "$@"; }
inside apt-get update -qq
inside apt-get install -y -qq /tmp/leggen.deb > /dev/null
echo "== installed in a fresh Debian $(cat "$root/etc/debian_version"): $(inside dpkg-query -W -f '${Version}' leggen)"
echo "packages in the system: $(inside dpkg-query -W | wc -l)"
inside leggen-cli --version
inside leggen-cli validate tetra_l3j
inside sh -c 'cd / && leggen-cli simulate --robot hexa_l2j --random-genome --seed 3 --walk-time 2 | head -3'
inside leggen-cli evolve --robot tetra_l2j --out /tmp/run --workers 2 --set ga.population=4 \
  --set ga.generations=1 --set walk.time=1 > /dev/null
inside test -f /tmp/run/champion.json && echo "evolve: /tmp/run/champion.json written"
inside leggen-cli export --robot hexa_l3j --format mjcf --out /tmp/hexa_l3j.xml
inside env QT_QPA_PLATFORM=offscreen leggen --version
inside grep -H "^Exec\|^Name=" /usr/share/applications/io.github.leggen.Workbench.desktop
# The window itself, as a user opens it from the menu: on a virtual X server (installed here only
# for the test), captured after a few seconds.
inside apt-get install -y -qq xvfb xauth x11-apps netpbm > /dev/null
inside sh -c 'xvfb-run -a -s "-screen 0 1280x800x24" sh -c "leggen & sleep 8; xwd -root -silent | xwdtopnm 2>/dev/null | pnmtopng > /tmp/window.png; kill \$!"' || true
cp "$root/tmp/window.png" build/fresh-debian-window.png && echo "window: build/fresh-debian-window.png"
